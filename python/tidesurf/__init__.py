"""tidesurf from Python: run scenarios, read their tables, look up parameters, evaluate gravity.

    import tidesurf
    r = tidesurf.run("scenarios/apophis_2029_trajectory.yaml", out="out/traj")
    d = r.trajectory["distance_m"]          # numpy array, one value per sync time
    tidesurf.describe("ephemeris.hyperbola")      # [{"key": "perigee_radius", "unit": "km", ...}, ...]
    f = tidesurf.field("scenarios/apophis_static_slopes.yaml", points)   # points: (N, 3) metres

Everything runs in this process through the same code as the command line (`tidesurf run`,
`describe`, `field`: apps/cli.hpp); the C++ part is tidesurf._core. Bad input raises
InputError (a ValueError) with the command line's message and its place as .file, .line,
.column, .key; a failure while running raises RunError (a RuntimeError).
"""
from ._core import InputError, RunError  # noqa: F401
from . import _core
from .results import Result, read_table  # noqa: F401

__all__ = ["run", "describe", "component", "field", "version", "plots_dir", "Result", "read_table", "InputError", "RunError"]


def _overrides(set):
    """{"components.spin.period": "2.3 h"} (or a list of "key=value") -> ["key=value", ...]."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={v}" for k, v in set.items()]
    return [str(s) for s in set]


def run(scenario, out=None, set=None, fresh=False, quiet=True):
    """Run a scenario file as `tidesurf run SCENARIO [--out OUT] [--set k=v]... [--fresh]` does.

    set: {"key.path": value} overrides (values as a scenario writes them, e.g. "2.3 h").
    quiet: no progress lines on stderr (False: the command line's).
    Returns a Result: the run folder's tables as numpy arrays (r.trajectory, r.facets, r.spin,
    r.bins, r.patches, ...), its JSON files as dicts (r.summary, r.manifest), a sweep's cases
    (r.cases), the terminal summary (r.summary_lines) and the summary values (r.values).
    """
    info = _core.run(str(scenario), None if out is None else str(out), _overrides(set), fresh, quiet)
    return Result(info["out_dir"], sweep=info["sweep"], summary_lines=info["summary_lines"],
                  values=info["values"], wall_s=info["wall_s"])


def describe(type=None):
    """A component type's parameter declarations as data, from the declarations that
    `tidesurf describe TYPE` prints: a list of dicts with key, type, unit, default (as a scenario
    writes it; None when required or optional), range (text, as printed), min/max (numbers in
    the unit; None when unbounded), choices, required, optional, text.
    With no type: {type: summary} of every registered component type."""
    if type is None:
        return _core.types()
    return _core.component(type)["parameters"]


def component(type):
    """Everything declared about a component type: type, summary, description, parameters
    (as describe(type)), inputs and outputs (channel, type, unit, text, optional)."""
    return _core.component(type)


def field(scenario, points, frame="body", set=None):
    """The scenario's gravity field at points, as `tidesurf field SCENARIO --points P.csv
    [--frame body|input]`: points an (N, 3) array in metres (body frame, or the mesh's input
    frame). Returns {"potential": (N,) m^2/s^2 (U > 0), "acceleration": (N, 3) m/s^2 (a = grad U,
    in the points' frame), "laplacian": (N,) 1/s^2 (NaN where the model gives none), "model": str}.
    """
    import numpy as np

    p = np.asarray(points, dtype=float)
    if p.ndim == 1:
        p = p.reshape(1, -1)  # one point
    return _core.field(str(scenario), p, frame, _overrides(set))


def plots_dir():
    """The folder of the figure scripts the components run (scripts/plots of the sources, or
    PREFIX/share/tidesurf/scripts/plots of an installed tree; $TIDESURF_PLOTS_DIR if set)."""
    return _core.plots_dir()


def version():
    """'0.1.0 (git abc1234)', as `tidesurf version` prints."""
    return _core.version()
