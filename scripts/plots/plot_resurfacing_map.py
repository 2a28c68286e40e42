#!/usr/bin/env python3
"""Map of the expected resurfacing per facet, both hemispheres.

    python3 scripts/plots/plot_resurfacing_map.py FACETS_CSV OUT_PNG [--axis x] [--column NAME]
                                                   [--title TEXT]

FACETS_CSV is a tidesurf facets.csv: it needs the columns cx_m, cy_m, cz_m (facet centroid,
body frame, m) and expected_resurfacing_pct (or the column named by --column); area_m2, if
present, scales the markers; other columns are ignored. Empty cells or "nan" (lofting facets)
are drawn as grey crosses.

Panels: the hemisphere facing +AXIS and the one facing -AXIS (orthographic views of the facet
centroids, nearer ones drawn last; a centroid belongs to the hemisphere whose side of the
plane through the centre of mass it lies on, which is exact for a star-shaped body), and a
longitude-latitude map (equirectangular, longitude from +x toward +y, latitude from the
x-y plane) of every facet. Colour: expected resurfaced area (%), 0 to the largest value.
Needs python3, numpy and matplotlib (Debian: python3-matplotlib); nothing else.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

AXES = {"x": 0, "y": 1, "z": 2}


def read_columns(path, needed):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"plot_resurfacing_map: {path}: empty file")
    header, body = rows[0], [r for r in rows[1:] if r]
    missing = [c for c in needed if c not in header]
    if missing:
        sys.exit(f"plot_resurfacing_map: {path}: missing column(s) {', '.join(missing)} "
                 f"(has {', '.join(header)})")
    cols = {}
    for j, name in enumerate(header):
        vals = []
        for k, r in enumerate(body, start=2):
            x = r[j] if j < len(r) else ""
            try:
                vals.append(float(x) if x != "" else math.nan)
            except ValueError:
                if name in needed:
                    sys.exit(f"plot_resurfacing_map: {path}:{k}: column {name}: '{x}' is not a number")
                vals.append(math.nan)
        cols[name] = np.array(vals)
    return cols


def view_basis(axis, sign):
    """Unit vector toward the viewer and a right-handed screen basis (u right, v up)."""
    d = np.zeros(3)
    d[AXES[axis]] = sign
    up = np.array([0.0, 0.0, 1.0]) if axis != "z" else np.array([0.0, 1.0, 0.0])
    u = np.cross(up, d)
    u /= np.linalg.norm(u)
    return d, u, np.cross(d, u)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("facets_csv")
    ap.add_argument("out_png")
    ap.add_argument("--axis", choices=sorted(AXES), default="x",
                    help="hemispheres facing +AXIS and -AXIS (default x)")
    ap.add_argument("--column", default="expected_resurfacing_pct")
    ap.add_argument("--title", default="Expected resurfacing")
    ap.add_argument("--label", default="expected resurfaced area (%)", help="the colour bar's label")
    a = ap.parse_args()

    cols = read_columns(a.facets_csv, ["cx_m", "cy_m", "cz_m", a.column])
    c = np.column_stack([cols["cx_m"], cols["cy_m"], cols["cz_m"]])
    val = cols[a.column]
    area = cols.get("area_m2")
    if area is None or not np.all(np.isfinite(area)) or area.max() <= 0:
        size = np.full(len(val), 12.0)
    else:
        size = 12.0 * area / np.median(area)
    finite = val[np.isfinite(val)]
    # An all-zero map keeps a readable scale (0-1) instead of a 1e-9 colour bar; the title says so.
    all_zero = not (finite.size and finite.max() > 0)
    vmax = 1.0 if all_zero else float(finite.max())
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=vmax)
    cmap = plt.get_cmap("inferno")
    _, u0, v0 = view_basis(a.axis, 1.0)  # both views share the screen extent
    scale = float(max(np.abs(c @ u0).max(), np.abs(c @ v0).max())) if c.size else 1.0
    scale = scale if scale > 0 else 1.0

    fig = plt.figure(figsize=(13, 5.2), constrained_layout=True)
    gs = fig.add_gridspec(1, 3, width_ratios=[1, 1, 1.6])
    for k, sign in enumerate((1.0, -1.0)):
        ax = fig.add_subplot(gs[0, k])
        d, u, v = view_basis(a.axis, sign)
        depth = c @ d
        vis = np.where(depth >= 0)[0]
        vis = vis[np.argsort(depth[vis])]  # far first, near last
        ok = vis[np.isfinite(val[vis])]
        bad = vis[~np.isfinite(val[vis])]
        ax.scatter(c[ok] @ u, c[ok] @ v, c=val[ok], s=size[ok], cmap=cmap, norm=norm,
                   edgecolors="none")
        if bad.size:
            ax.scatter(c[bad] @ u, c[bad] @ v, s=size[bad], c="0.6", marker="x", linewidths=0.6)
        ax.set_aspect("equal")
        ax.set_xlim(-1.05 * scale, 1.05 * scale)
        ax.set_ylim(-1.05 * scale, 1.05 * scale)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"hemisphere facing {'+' if sign > 0 else '-'}{a.axis}")
    ax = fig.add_subplot(gs[0, 2])
    r = np.linalg.norm(c, axis=1)
    lon = np.degrees(np.arctan2(c[:, 1], c[:, 0]))
    lat = np.degrees(np.arcsin(np.clip(c[:, 2] / np.where(r > 0, r, 1.0), -1.0, 1.0)))
    ok = np.isfinite(val)
    sc = ax.scatter(lon[ok], lat[ok], c=val[ok], s=size[ok], cmap=cmap, norm=norm, edgecolors="none")
    if (~ok).any():
        ax.scatter(lon[~ok], lat[~ok], s=size[~ok], c="0.6", marker="x", linewidths=0.6,
                   label="lofting / no value")
        ax.legend(loc="lower left", fontsize=8)
    ax.set_xlim(-180, 180)
    ax.set_ylim(-90, 90)
    ax.set_xticks(range(-180, 181, 60))
    ax.set_yticks(range(-90, 91, 30))
    ax.set_xlabel("longitude (deg, from +x toward +y)")
    ax.set_ylabel("latitude (deg)")
    ax.grid(alpha=0.3)
    fig.colorbar(sc, ax=ax, label=a.label)
    w = area if area is not None and np.all(np.isfinite(area)) else np.ones(len(val))
    mean = float(np.sum(w[ok] * val[ok]) / np.sum(w[ok])) if ok.any() and np.sum(w[ok]) > 0 else math.nan
    zero_note = ", zero on every facet" if all_zero else ""
    fig.suptitle(f"{a.title} ({len(val)} facets, area-weighted mean {mean:.3g} %{zero_note})")
    fig.savefig(a.out_png, dpi=120)
    if all_zero:
        print(f"plot_resurfacing_map: column {a.column} is 0 on every facet; drawn on a 0-1 scale")
    print(f"plot_resurfacing_map: wrote {a.out_png}")


if __name__ == "__main__":
    main()
