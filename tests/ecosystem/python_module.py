#!/usr/bin/env python3
"""ctest python_module: `import tidesurf` (build/python) against the tidesurf binary.

    python3 python_module.py SOURCE_DIR TIDESURF_BINARY WORK_DIR

- run: scenarios/apophis_2029_trajectory.yaml from Python; the perigee distance (the minimum of
  distance_m) is JPL's q = 38,011.5 km within its printed precision 0.05 km
  (docs/ephemeris.md), at t = 0; the trajectory.csv written is byte for byte the binary's;
  set= overrides reach the run, and a sweep over perigee_radius gives one Result per case.
- describe: every declaration of ephemeris.hyperbola is what `tidesurf describe` prints
  (key, unit, default, range, text); an unknown type raises InputError with the CLI's message.
- field: at points around Apophis, the same numbers as `tidesurf field` (both print or
  return doubles; compared to 1e-15 relative), and 1000 km away the polyhedron is the point
  mass GM/r^2 to 1e-6 (the quadrupole term there is ~(0.3 km / 1000 km)^2 ~ 1e-7).
- errors: a bad --set value raises InputError with the CLI's message and its file/line/key.
Exit 77 (skipped) when numpy is missing (ctest registers no run of this when the module is not built).
"""
import os
import shutil
import subprocess
import sys

source, binary, work = sys.argv[1:4]
try:
    import numpy as np
except ImportError as e:
    print(f"SKIP: {e} (python3-numpy; scripts/setup installs it)")
    sys.exit(77)
import tidesurf  # noqa: E402  (built, so it must import: a failure here is a failure)

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def cli(*args, expect=0):
    p = subprocess.run([binary, *args], capture_output=True, text=True)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
    check(p.returncode == expect, f"tidesurf {' '.join(args[:2])} exits {expect} (got {p.returncode})")
    return p


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scen = os.path.join(source, "scenarios")
print("tidesurf", tidesurf.version())

# ---- run: the trajectory and its perigee ----
traj = os.path.join(scen, "apophis_2029_trajectory.yaml")
r = tidesurf.run(traj, out=os.path.join(work, "py_traj"))
d = r.trajectory["distance_m"]
t = r.trajectory["t_s"]
q = d.min()
print(f"perigee distance from Python: {q / 1e3:.4f} km at t = {t[d.argmin()]:.1f} s; {len(d)} rows")
check(abs(q - 38011.5e3) <= 0.05e3, "perigee distance 38011.5 km +- 0.05 km")
check(t[d.argmin()] == 0.0, "perigee at t = 0 (the scenario's epoch)")
check(r.manifest["status"] == "ok", "manifest status ok")
cli("run", traj, "--out", os.path.join(work, "cli_traj"), "--quiet")
with open(os.path.join(work, "py_traj", "trajectory.csv"), "rb") as a, \
        open(os.path.join(work, "cli_traj", "trajectory.csv"), "rb") as b:
    check(a.read() == b.read(), "trajectory.csv from Python == from the binary (bytes)")
# set= reaches the scenario: a wider perigee
r2 = tidesurf.run(traj, out=os.path.join(work, "py_traj_far"), set={"components.earth.perigee_radius": "40000 km"})
check(abs(r2.trajectory["distance_m"].min() - 40000e3) < 1e-3, "set={perigee_radius: 40000 km} is applied")
# a sweep: r.cases, one Result per case folder, in cases.csv's order
sw = tidesurf.run(traj, out=os.path.join(work, "py_sweep"),
                  set={"sweep.key": "components.earth.perigee_radius", "sweep.values": "[38011.5 km, 40000 km]"})
mins = [c.trajectory["distance_m"].min() for c in sw.cases.values()]
print("sweep:", list(sw.cases), [f"{m / 1e3:.4f} km" for m in mins])
check(sw.sweep and len(mins) == 2 and abs(mins[0] - 38011.5e3) < 1e-3 and abs(mins[1] - 40000e3) < 1e-3,
      "a sweep's cases, each with its perigee")

# ---- describe ----
decl = tidesurf.describe("ephemeris.hyperbola")
text = cli("describe", "ephemeris.hyperbola").stdout
keys = [p["key"] for p in decl]
check("perigee_radius" in keys and "v_inf" in keys, f"describe lists perigee_radius, v_inf ({len(keys)} keys)")
pr = next(p for p in decl if p["key"] == "perigee_radius")
print("perigee_radius:", pr)
check(pr["unit"] == "km" and pr["default"] == "38011.5 km" and pr["min"] == 0 and pr["min_exclusive"],
      "perigee_radius: km, default 38011.5 km, > 0")
lines = text.splitlines()
for p in decl:
    # `describe` prints "  key  default  [type, unit]  range ..." and the text on the next line.
    k = next((i for i, ln in enumerate(lines) if ln.split()[:1] == [p["key"]]), None)
    row, below = (lines[k], lines[k + 1].strip()) if k is not None and k + 1 < len(lines) else ("", "")
    check(all(s in row for s in (p["default"] or "", f"[{p['type']}", p["unit"], p["range"])) and below == p["text"],
          f"describe {p['key']}: default, type, unit, range and text as `tidesurf describe` prints them")
check("gravity.polyhedron" in tidesurf.describe(), "describe() lists the registered types")
try:
    tidesurf.describe("gravity.polyhedrom")
    check(False, "unknown type raises InputError")
except tidesurf.InputError as e:
    err = cli("describe", "gravity.polyhedrom", expect=2).stderr.strip()
    check(err == f"tidesurf: error: {e}", f"unknown type: same message as the CLI ({e})")
    check("did you mean 'gravity.polyhedron'" in str(e), "unknown type: the hint")

# ---- field ----
static = os.path.join(scen, "apophis_static_slopes.yaml")
pts = np.array([[300.0, 0, 0], [0, 250.0, 0], [0, 0, 200.0], [1000.0, -800.0, 500.0], [-2e3, 1e3, 3e3]])
f = tidesurf.field(static, pts)
pfile = os.path.join(work, "points.csv")
with open(pfile, "w") as fh:
    fh.write("x_m,y_m,z_m\n" + "".join(f"{x!r},{y!r},{z!r}\n" for x, y, z in pts))
out = os.path.join(work, "field.csv")
cli("field", static, "--points", pfile, "--out", out)
ref = tidesurf.read_table(out)
a_ref = np.stack([ref["ax_mps2"], ref["ay_mps2"], ref["az_mps2"]], axis=1)
da = np.abs(f["acceleration"] - a_ref).max() / np.abs(a_ref).max()
du = np.abs(f["potential"] - ref["U_m2ps2"]).max() / np.abs(ref["U_m2ps2"]).max()
print(f"field vs `tidesurf field`: max relative difference U {du:.1e}, a {da:.1e} ({f['model']})")
check(da <= 1e-15 and du <= 1e-15 and f["acceleration"].shape == (5, 3), "field == tidesurf field at 5 points")
fi = tidesurf.field(static, pts, frame="input")
cli("field", static, "--points", pfile, "--out", out, "--frame", "input")
ref = tidesurf.read_table(out)
check(np.abs(fi["acceleration"][:, 0] - ref["ax_mps2"]).max() <= 1e-15 * np.abs(ref["ax_mps2"]).max(),
      "field frame=input == tidesurf field --frame input")
far = np.array([[1e6, 0, 0], [0, -1e6, 0], [0, 0, 1e6], [6e5, 6e5, 5e5]])
poly = tidesurf.field(static, far)
pm = tidesurf.field(static, far, set={"components.gravity.type": "gravity.point_mass"})
rel = np.abs(np.linalg.norm(poly["acceleration"], axis=1) / np.linalg.norm(pm["acceleration"], axis=1) - 1).max()
r_far = np.linalg.norm(far, axis=1)
gm = pm["potential"] * r_far
print(f"1000 km away: |a_polyhedron| / |a_point_mass| - 1 <= {rel:.1e} (GM = {gm[0]:.6e} m^3/s^2)")
check(pm["model"] == "point_mass" and rel < 1e-6, "polyhedron -> point mass 1000 km away (1e-6)")
check(np.allclose(np.linalg.norm(pm["acceleration"], axis=1) * r_far**2, gm, rtol=1e-14), "point mass: |a| r^2 = U r = GM")

# ---- errors carry the CLI's message and place ----
bad = ["--set", "components.earth.perigee_radius=-5 km"]
try:
    tidesurf.run(traj, out=os.path.join(work, "bad"), set={"components.earth.perigee_radius": "-5 km"})
    check(False, "a negative perigee radius raises InputError")
except tidesurf.InputError as e:
    err = cli("run", traj, *bad, "--out", os.path.join(work, "bad"), expect=2).stderr.strip().splitlines()[-1]
    print("InputError:", e, "| file", e.file, "line", e.line, "key", e.key)
    check(err == f"tidesurf: error: {e}", "bad --set: same message as the CLI")
    check(e.key == "components.earth.perigee_radius" and e.file == "--set", "bad --set: .key and .file")
    check(isinstance(e, ValueError), "InputError is a ValueError")
badfile = os.path.join(work, "bad.yaml")
with open(traj) as src, open(badfile, "w") as dst:
    dst.write(src.read().replace("v_inf: 5.8414 km/s", "v_inf: 5.8414 km"))
try:
    tidesurf.run(badfile, out=os.path.join(work, "bad2"))
    check(False, "a length for v_inf raises InputError")
except tidesurf.InputError as e:
    err = cli("run", badfile, "--out", os.path.join(work, "bad2"), expect=2).stderr.strip().splitlines()[-1]
    print("InputError:", e)
    check(err == f"tidesurf: error: {e}", "wrong unit in the file: same message as the CLI")
    with open(badfile) as fh:
        line = next(i for i, ln in enumerate(fh, 1) if "v_inf:" in ln)
    check(e.file == badfile and e.line == line and e.key == "components.earth.v_inf",
          f"wrong unit: .file, .line {line}, .key")

print("FAILED: " + "; ".join(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
