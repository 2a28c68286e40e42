"""The standard views of a tidesurf run folder, without ParaView: which file, which array, what
colour-bar title (with the unit) and colour map each view uses. open_run.py builds them in
pvpython; tests/ecosystem/paraview_views.py checks with VTK's own Python reader that every view
finds its data.

Array names carry their unit as a suffix (docs/scenario-reference.md): max_slope_change_deg,
expected_resurfacing_pct, time_of_max_change_s, ...; title() turns that into the colour-bar
title "max slope change (deg)".
"""
import os
import xml.etree.ElementTree as ET

# Longest suffix first: "_m2ps2" before "_m2" before "_m".
UNITS = [("_m2ps2", "m^2/s^2"), ("_mps2", "m/s^2"), ("_kgpm3", "kg/m^3"), ("_deg", "deg"), ("_pct", "%"),
         ("_m2", "m^2"), ("_mps", "m/s"), ("_s", "s"), ("_m", "m")]


def title(array):
    """Colour-bar title with the unit from the array name's suffix: 'max slope change (deg)'."""
    for suffix, unit in UNITS:
        if array.endswith(suffix):
            return array[: -len(suffix)].replace("_", " ") + " (" + unit + ")"
    return array.replace("_", " ")


class View:
    """One standard view: `path` (a .vtp, or a .pvd time series), a cell or point `array`."""

    def __init__(self, name, path, array, association, diverging=False, bar_title=None, fixed_range=None):
        self.name, self.path, self.array, self.association = name, path, array, association
        self.diverging = diverging  # signed quantity: a map centred on zero
        self.title = bar_title or title(array)
        self.fixed_range = fixed_range  # (lo, hi) whatever the data: a probability's 0 .. 100 %
        self.series = path.endswith(".pvd")

    def __repr__(self):
        return "View(%s: %s of %s)" % (self.name, self.array, self.path)


def pvd_steps(path):
    """(time, file) of every data set of a .pvd collection, files made absolute."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file"))) for d in root.iter("DataSet")]


def _first(run_dir, name, below=None):
    """The first file called `name` under run_dir (sorted walk; `below` restricts to a sub-folder)."""
    top = os.path.join(run_dir, below) if below else run_dir
    for folder, dirs, files in sorted(os.walk(top)):
        dirs.sort()
        if name in files:
            return os.path.join(folder, name)
    return None


def find_views(run_dir):
    """The standard views the run folder has data for, in the order open_run.py shows them.

    A single run or one orientation (a sweep case folder): surface.vtp (slope-change and, after a
    study, expected-resurfacing maps), slopes.pvd (the slope series). A sweep's top folder: the
    probability over orientations (its surface.vtp) and the first case's maps. Any run with
    particle snapshots: the first patch's particles.pvd (grains coloured by displacement).
    """
    if not os.path.isdir(run_dir):
        raise SystemExit("not a run folder: %s" % run_dir)
    views = []
    top_surface = os.path.join(run_dir, "surface.vtp")
    case_surface = top_surface
    across = os.path.isfile(os.path.join(run_dir, "orientations.csv"))
    if across:  # a sweep: the maps of its first case, the probability from the top folder
        case_surface = None
        for entry in sorted(os.listdir(run_dir)):
            candidate = os.path.join(run_dir, entry, "surface.vtp")
            if os.path.isfile(candidate):
                case_surface = candidate
                break
        views.append(View("probability of >= 3 % resurfacing over orientations", top_surface,
                          "probability_ge3_pct", "CELLS", bar_title="probability of >= 3 % resurfacing (%)",
                          fixed_range=(0.0, 100.0)))
    if case_surface and os.path.isfile(case_surface):
        views.append(View("slope change", case_surface, "max_slope_change_deg", "CELLS", diverging=True))
        views.append(View("expected resurfacing", case_surface, "expected_resurfacing_pct", "CELLS"))
        series = os.path.join(os.path.dirname(case_surface), "slopes.pvd")
        if os.path.isfile(series):
            views.append(View("slope variation over time", series, "slope_variation_deg", "CELLS", diverging=True))
    particles = _first(run_dir, "particles.pvd")
    if particles:
        views.append(View("a patch's grains over time", particles, "displacement_m", "POINTS"))
    return views
