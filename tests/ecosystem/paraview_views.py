"""The ParaView views of examples/paraview find their data: a tiny swept study with a slope
series and particle snapshots is run, tidesurf_views.find_views lists its standard views, and
each is opened with VTK's own Python reader (python3-vtk9; pvpython is not installable beside
libvtk9-dev): the file reads, the array is there with the right association and finite values,
the colour-bar title carries the unit, a series has increasing time steps. Every .vtp of the
run stores its arrays inline: Debian's ParaView 5.11 (VTK 9.2) cannot read an <AppendedData>
section with bookworm's expat 2.5.0-1+deb12u2. inline_vtp.py, which
rewrites older files, is checked on a file VTK writes in the appended layout: same values.

    python3 tests/ecosystem/paraview_views.py SOURCE_DIR TIDESURF_BINARY WORK_DIR
Exit 77 (skipped) without VTK's Python module.
"""
import math
import os
import shutil
import subprocess
import sys

try:
    import vtk
except ImportError:
    print("SKIP: VTK's Python module is missing (Debian: python3-vtk9, installed by scripts/setup)")
    sys.exit(77)

src, binary, work = sys.argv[1:4]
sys.path.insert(0, os.path.join(src, "examples", "paraview"))
import tidesurf_views  # noqa: E402

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenario = os.path.join(work, "tiny.yaml")
with open(os.path.join(src, "tests", "ecosystem", "tiny_study.yaml")) as f:
    text = f.read().replace("@SRC@", src).replace("@WORK@", work)
with open(scenario, "w") as f:
    f.write(text)
# The views need particle snapshots and the surface map with its slope series.
sets = ["components.study.snapshot_interval=120 s", "components.study.unit_threads=1",
        "components.map.type=output.vtk_surface", "components.map.series=true", "outputs=[study, map]"]
run_dir = os.path.join(work, "run")
done = subprocess.run([binary, "run", scenario, "--out", run_dir, "--quiet"] + [a for v in sets for a in ("--set", v)],
                      capture_output=True, text=True)
if done.returncode != 0:
    print(done.stdout + done.stderr)
    sys.exit("FAIL: the tiny study did not run (exit %d)" % done.returncode)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
    print(("ok   " if ok else "FAIL ") + what)


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


views = tidesurf_views.find_views(run_dir)
names = [v.name for v in views]
print("views: " + "; ".join(repr(v) for v in views))
for wanted in ("probability of >= 3 % resurfacing over orientations", "slope change", "expected resurfacing",
               "slope variation over time", "a patch's grains over time"):
    check(wanted in names, "the run folder gives the view '%s'" % wanted)

for view in views:
    check("(" in view.title and view.title.endswith(")"), "%s: colour-bar title '%s' has a unit" % (view.name, view.title))
    files = [(0.0, view.path)]
    if view.series:
        files = tidesurf_views.pvd_steps(view.path)
        times = [t for t, _ in files]
        check(len(files) >= 2 and all(b > a for a, b in zip(times, times[1:])),
              "%s: %d time steps, increasing (%s .. %s s)" % (view.name, len(files), times[0], times[-1]))
    for t, path in ([files[0], files[-1]] if view.series else files):
        data = read_vtp(path)
        fields = data.GetCellData() if view.association == "CELLS" else data.GetPointData()
        array = fields.GetArray(view.array)
        check(array is not None, "%s: %s in %s" % (view.name, view.array, os.path.relpath(path, run_dir)))
        if array is None:
            continue
        values = [array.GetValue(i) for i in range(array.GetNumberOfTuples() * array.GetNumberOfComponents())]
        check(len(values) > 0 and all(math.isfinite(x) for x in values),
              "%s: %d finite values at t = %g s" % (view.name, len(values), t))

# The slope-change map has signed, non-constant values (a view of zeros would say nothing).
change = [v for v in views if v.name == "slope change"]
if change:
    a = read_vtp(change[0].path).GetCellData().GetArray("max_slope_change_deg")
    lo, hi = a.GetRange()
    check(lo < 0 < hi, "slope change spans %.3g .. %.3g deg (both signs)" % (lo, hi))
# The inline layout (examples/README.md, ParaView): no .vtp of the run has an appended section.
vtps = [os.path.join(d, f) for d, _, fs in os.walk(run_dir) for f in fs if f.endswith(".vtp")]
appended = [p for p in vtps if "<AppendedData" in open(p, encoding="ascii", errors="replace").read()]
check(len(vtps) > 0 and not appended, "%d .vtp files, none with an <AppendedData> section%s" %
      (len(vtps), "" if not appended else " (these have one: %s)" % ", ".join(appended[:3])))

# inline_vtp.py on a file in the old layout (VTK's appended, base64, zlib): the same values back.
import inline_vtp  # noqa: E402
old = os.path.join(work, "appended.vtp")
writer = vtk.vtkXMLPolyDataWriter()
writer.SetInputData(read_vtp(change[0].path) if change else read_vtp(vtps[0]))
writer.SetFileName(old)
writer.SetDataModeToAppended()
writer.SetCompressorTypeToZLib()
writer.Write()
with open(old, encoding="ascii") as f:
    text = f.read()
new = os.path.join(work, "inline.vtp")
with open(new, "w", encoding="ascii") as f:
    f.write(inline_vtp.inline(text))
a, b = read_vtp(old), read_vtp(new)


def values(data, name):
    array = data.GetCellData().GetArray(name)
    return None if array is None else [array.GetValue(i) for i in
                                       range(array.GetNumberOfTuples() * array.GetNumberOfComponents())]


same = "<AppendedData" in text and b.GetNumberOfCells() == a.GetNumberOfCells() > 0
same = same and a.GetPoints().GetNumberOfPoints() == b.GetPoints().GetNumberOfPoints()
same = same and all(a.GetPoints().GetPoint(i) == b.GetPoints().GetPoint(i) for i in range(a.GetNumberOfPoints()))
names = [a.GetCellData().GetArrayName(i) for i in range(a.GetCellData().GetNumberOfArrays())]
for name in names:  # NaN (a facet without an estimate) compares by repr
    same = same and [repr(x) for x in values(a, name)] == [repr(x) for x in (values(b, name) or [])]
check(same and "<AppendedData" not in open(new, encoding="ascii").read(),
      "inline_vtp.py: %d cells, %d cell arrays, points identical after moving the appended data inline" %
      (a.GetNumberOfCells(), len(names)))
check(inline_vtp.inline(inline_vtp.inline(text)) is None, "inline_vtp.py leaves an inline file alone")

check(tidesurf_views.title("max_slope_change_deg") == "max slope change (deg)", "title() of max_slope_change_deg")
check(tidesurf_views.title("potential_m2ps2") == "potential (m^2/s^2)", "title() picks the longest unit suffix")

if failures:
    sys.exit("FAIL: %d of the checks above" % len(failures))
print("PASS: %d standard views, each read with VTK's reader" % len(views))
