#!/usr/bin/env python3
"""Figures of a tidesurf dynamics run (called by the output.figures component, or by hand).

    python3 scripts/plots/slope_figures.py RUN_DIR [--views=+x,-x]

Reads RUN_DIR/slope_change_map.csv and RUN_DIR/slope_history.csv (written by output.figures)
and writes
  RUN_DIR/max_slope_change_map.png  maximum slope change per facet (signed, largest magnitude):
                                    orthographic views of the shape from the given body axes
                                    and an equal-area (Mollweide) longitude-latitude map of the
                                    facet centroids; diverging colours symmetric about 0
                                    (red: slope rises, blue: slope falls); lofting facets hatched grey;
  RUN_DIR/slope_history.png         slope and slope variation against time of the facets with
                                    the largest positive and negative maximum change.
Needs python3, numpy and matplotlib (Debian: python3-matplotlib); nothing else.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = {}
    for j, name in enumerate(header):
        cols[name] = np.array([float(r[j]) if r[j] != "" else np.nan for r in body])
    return header, cols


AXES = {"x": 0, "y": 1, "z": 2}


def view_basis(view):
    """Unit vector toward the viewer and a right-handed screen basis (u right, v up)."""
    sign = -1.0 if view.startswith("-") else 1.0
    d = np.zeros(3)
    d[AXES[view[-1]]] = sign
    up = np.array([0.0, 0.0, 1.0]) if view[-1] != "z" else np.array([0.0, 1.0, 0.0])
    u = np.cross(up, d)
    u /= np.linalg.norm(u)
    v = np.cross(d, u)
    return d, u, v


def draw_view(ax, tri, values, lofting, norm, cmap, view):
    d, u, v = view_basis(view)
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    visible = n @ d > 0  # back faces culled; painter's order handles concave overlaps
    depth = tri.mean(axis=1) @ d
    order = np.argsort(depth[visible])
    idx = np.nonzero(visible)[0][order]
    polys = np.stack([tri[idx] @ u, tri[idx] @ v], axis=-1) / 1000.0  # km
    colours = cmap(norm(np.nan_to_num(values[idx])))
    colours[lofting[idx]] = (0.6, 0.6, 0.6, 1.0)
    ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="none"))
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("km")
    ax.set_title("seen from body %s" % view)


def change_colours(change):
    """Diverging colours symmetric about 0 up to the largest |change| (red: slope rises)."""
    lim = np.nanmax(np.abs(change)) if np.any(np.isfinite(change)) else 1.0
    lim = lim if lim > 0 else 1.0
    return TwoSlopeNorm(vmin=-lim, vcenter=0.0, vmax=lim), plt.get_cmap("RdBu_r")


def lonlat_panel(fig, ax, lon, lat, change, lofting, norm, cmap):
    """The equal-area map of the facet centroids (lon, lat in rad), its colour bar for every
    axis of the figure, and the figure's title with the range of the change."""
    sc = ax.scatter(lon, lat, c=np.nan_to_num(change), s=6, cmap=cmap, norm=norm, linewidths=0)
    if lofting.any():
        ax.scatter(lon[lofting], lat[lofting], s=6, c="0.6", linewidths=0)
    ax.grid(True, alpha=0.4)
    ax.set_title("facet centroids, body longitude-latitude (equal area)")
    cb = fig.colorbar(sc, ax=fig.axes, shrink=0.85, pad=0.02)
    cb.set_label("maximum slope change (deg)")
    big = np.mean(np.abs(change[np.isfinite(change)]) > 0.5) * 100 if np.any(np.isfinite(change)) else 0
    fig.suptitle(
        "Maximum slope change: range %.3f .. %.3f deg, %.1f %% of facets beyond 0.5 deg%s"
        % (np.nanmin(change), np.nanmax(change), big, ", %d lofting (grey)" % lofting.sum() if lofting.any() else "")
    )


def map_figure(run_dir, views):
    _, c = read_csv(os.path.join(run_dir, "slope_change_map.csv"))
    tri = np.stack(
        [np.stack([c["v%d%s_m" % (k, a)] for a in "xyz"], axis=-1) for k in range(3)], axis=1
    )
    change = c["max_slope_change_deg"]
    lofting = c["lofting"] > 0.5
    norm, cmap = change_colours(change)
    nv = len(views)
    fig = plt.figure(figsize=(4.2 * nv + 6.5, 4.6))
    for k, view in enumerate(views):
        draw_view(fig.add_subplot(1, nv + 2, k + 1), tri, change, lofting, norm, cmap, view)
    ax = fig.add_subplot(1, nv + 2, (nv + 1, nv + 2), projection="mollweide")
    lonlat_panel(fig, ax, np.radians(c["lon_deg"]), np.radians(c["lat_deg"]), change, lofting, norm, cmap)
    out = os.path.join(run_dir, "max_slope_change_map.png")
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out, c


def history_figure(run_dir, c):
    header, h = read_csv(os.path.join(run_dir, "slope_history.csv"))
    t_h = h["t_s"] / 3600.0
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for name in header[1:]:
        facet = int(name.split("_")[1])
        s = h[name]
        first = s[np.isfinite(s)][0] if np.any(np.isfinite(s)) else np.nan
        change = c["max_slope_change_deg"][facet]
        style = "-" if change > 0 else "--"
        label = "facet %d (initial %.1f deg, max change %+.3f deg)" % (facet, first, change)
        a1.plot(t_h, s, style, label=label)
        a2.plot(t_h, s - first, style, label=label)
    a1.set_ylabel("slope (deg)")
    a2.set_ylabel("slope variation from start (deg)")
    a2.set_xlabel("time from perigee (h)")
    for a in (a1, a2):
        a.axvline(0.0, color="0.5", lw=0.8)
        a.grid(True, alpha=0.3)
    a1.legend(fontsize=7)
    a1.set_title("Facets with the largest positive (solid) and negative (dashed) maximum slope change")
    out = os.path.join(run_dir, "slope_history.png")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--views", default="+x,-x", help="comma-separated body axes to look from (--views=+x,-x)")
    args = ap.parse_args()
    views = [v if v[0] in "+-" else "+" + v for v in args.views.split(",") if v]
    for v in views:
        if len(v) != 2 or v[1] not in AXES:
            sys.exit("slope_figures.py: view %r is not a body axis (+x, -x, +y, -y, +z, -z)" % v)
    out, c = map_figure(args.run_dir, views)
    print("wrote", out)
    print("wrote", history_figure(args.run_dir, c))


if __name__ == "__main__":
    main()
