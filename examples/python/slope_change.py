#!/usr/bin/env python3
# %% [markdown]
# # The slope-change figure from Python
#
# Runs the dynamics stage of the 2029 flyby (Earth on the body's +x axis at perigee,
# `scenarios/apophis_2029_x.yaml`) in this process with `tidesurf.run`, takes the facet table
# it returns as a numpy array and draws the figure `output.figures` makes
# (`max_slope_change_map.png`): the signed maximum slope change per facet seen from body +x
# and -x, and on an equal-area longitude-latitude map, colours symmetric about 0 (red: the
# slope rises, blue: it falls). The views here are facet centroids, not filled polygons.
#
#     PYTHONPATH=build/release/python python3 examples/python/slope_change.py [--quick] [--out DIR]
#
# `--quick` runs a +-1 h window at 5 min syncs instead of the scenario's +-3 h at 1 min (the
# largest changes come within the hour of perigee); ctest runs it so (python_slope_change_example).
# Each `# %%` cell runs on its own in an editor that knows them (VS Code, Spyder, Jupytext).

# %%
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import tidesurf  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description="The slope-change figure (max_slope_change_map.png) from Python")
parser.add_argument("--quick", action="store_true", help="+-1 h at 5 min syncs (about a minute of CPU)")
parser.add_argument("--out", default="out/python_slope_change", help="run folder (the figure goes there too)")
parser.add_argument("--scenario", default=os.path.join(here, "..", "..", "scenarios", "apophis_2029_x.yaml"))
args = parser.parse_args()

# %% [markdown]
# ## Run the scenario
# Only the facet table is asked for (`outputs`); `set` takes what `--set` takes.

# %%
overrides = {"outputs": "[facets]"}
if args.quick:
    overrides.update({"time.start": "-1 h", "time.stop": "1 h", "time.sync": "5 min"})
run = tidesurf.run(args.scenario, out=args.out, set=overrides)
facets = run.facets  # numpy structured array, one row per facet: facets.csv
print(run)
print("columns:", ", ".join(facets.dtype.names))

# %% [markdown]
# ## The figure

# %%
# The colours, the map panel and the title are those of scripts/plots/slope_figures.py (the
# script behind output.figures), found where tidesurf finds it (source tree or installed tree).
sys.path.insert(0, tidesurf.plots_dir())
import slope_figures  # noqa: E402

change = facets["max_slope_change_deg"]
centroid = np.stack([facets["cx_m"], facets["cy_m"], facets["cz_m"]], axis=1)
normal = np.stack([facets["nx"], facets["ny"], facets["nz"]], axis=1)
lofting = facets["lofting"] > 0.5
norm, cmap = slope_figures.change_colours(change)

fig = plt.figure(figsize=(4.2 * 2 + 6.5, 4.6))
for k, sign in enumerate([1.0, -1.0]):  # seen from body +x, then -x: y to the right (+x) or left
    ax = fig.add_subplot(1, 4, k + 1)
    toward = normal[:, 0] * sign > 0  # facets facing the viewer
    order = np.argsort(centroid[toward, 0] * sign)  # far first, near on top
    ax.scatter(centroid[toward][order, 1] * sign / 1e3, centroid[toward][order, 2] / 1e3,
               c=np.nan_to_num(change[toward][order]), s=9, cmap=cmap, norm=norm, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("km")
    ax.set_title("seen from body %sx" % ("+" if sign > 0 else "-"))
ax = fig.add_subplot(1, 4, (3, 4), projection="mollweide")
r = np.linalg.norm(centroid, axis=1)
lon, lat = np.arctan2(centroid[:, 1], centroid[:, 0]), np.arcsin(centroid[:, 2] / r)
slope_figures.lonlat_panel(fig, ax, lon, lat, change, lofting, norm, cmap)
png = os.path.join(run.out_dir, "max_slope_change_map_python.png")
fig.savefig(png, dpi=130)
beyond = np.mean(np.abs(change[np.isfinite(change)]) > 0.5) * 100
print("maximum slope change %.3f .. %.3f deg over %d facets, %.1f %% beyond 0.5 deg; wrote %s"
      % (np.nanmin(change), np.nanmax(change), len(change), beyond, png))
