#!/usr/bin/env python3
"""Heat map of the resurfacing statistics per (initial slope, slope variation) bin.

    python3 scripts/plots/plot_bins.py BINS_CSV OUT_PNG [--title TEXT]

BINS_CSV is a tidesurf bins.csv with the header
    slope_lo_deg,slope_hi_deg,dslope_lo_deg,dslope_hi_deg,count,mean_pct,std_pct,se_pct
(one row per bin; empty bins have count 0 and mean/std "nan"). The figure follows the seed
paper's statistical figure (Kim et al. 2023): x = initial slope (deg), y = slope variation
(deg), colour = mean resurfaced area of the patches in the bin (%), each bin annotated with
its mean, its standard error (two patches or more) and its patch count; empty bins are
hatched grey.
Needs python3, numpy and matplotlib (Debian: python3-matplotlib); nothing else.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HEADER = ["slope_lo_deg", "slope_hi_deg", "dslope_lo_deg", "dslope_hi_deg", "count", "mean_pct", "std_pct", "se_pct"]


def read_bins(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0] != HEADER:
        sys.exit(f"plot_bins: {path}: header must be {','.join(HEADER)}")
    data = []
    for k, r in enumerate(rows[1:], start=2):
        if not r:
            continue
        try:
            data.append([float(x) for x in r])
        except ValueError:
            sys.exit(f"plot_bins: {path}:{k}: not a number in {r}")
    if not data:
        sys.exit(f"plot_bins: {path}: no bins")
    return np.array(data)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bins_csv")
    ap.add_argument("out_png")
    ap.add_argument("--title", default="Mean resurfaced area per bin")
    a = ap.parse_args()

    d = read_bins(a.bins_csv)
    xe = np.unique(np.concatenate([d[:, 0], d[:, 1]]))
    ye = np.unique(np.concatenate([d[:, 2], d[:, 3]]))
    mean = np.full((len(ye) - 1, len(xe) - 1), np.nan)
    count = np.zeros_like(mean)
    se = np.full_like(mean, np.nan)
    for lo, hi, dlo, dhi, n, m, _sd, s in d:
        i = int(np.searchsorted(xe, lo))
        j = int(np.searchsorted(ye, dlo))
        count[j, i] = n
        mean[j, i] = m if n > 0 else np.nan
        se[j, i] = s

    fig, ax = plt.subplots(figsize=(8, 6), constrained_layout=True)
    # Empty bins: a hatched grey background shows through the masked cells.
    ax.add_patch(plt.Rectangle((xe[0], ye[0]), xe[-1] - xe[0], ye[-1] - ye[0], facecolor="0.9",
                               hatch="//", edgecolor="0.7", linewidth=0, zorder=0))
    finite = mean[np.isfinite(mean)]
    vmax = max(float(finite.max()) if finite.size else 0.0, 1e-9)
    mesh = ax.pcolormesh(xe, ye, np.ma.masked_invalid(mean), cmap="YlOrRd", vmin=0.0, vmax=vmax,
                         edgecolors="0.5", linewidth=0.5, zorder=1)
    fig.colorbar(mesh, ax=ax, label="mean resurfaced area (%)")
    for j in range(mean.shape[0]):
        for i in range(mean.shape[1]):
            xc, yc = 0.5 * (xe[i] + xe[i + 1]), 0.5 * (ye[j] + ye[j + 1])
            n = int(count[j, i])
            if n == 0:
                ax.text(xc, yc, "n=0", ha="center", va="center", fontsize=7, color="0.5", zorder=2)
                continue
            m = mean[j, i]
            dark = m > 0.6 * vmax
            # The standard error needs two patches; one patch shows its value alone.
            err = f" ± {se[j, i]:.2g}" if n >= 2 and np.isfinite(se[j, i]) else ""
            ax.text(xc, yc, f"{m:.2g}{err}\nn={n}", ha="center", va="center", fontsize=7,
                    color="white" if dark else "black", zorder=2)
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax.set_xticks(xe)
    ax.set_yticks(ye)
    ax.set_xlabel("initial slope (deg)")
    ax.set_ylabel("slope variation (deg)")
    total = int(count.sum())
    # A table still being computed (study.resurfacing finished_only) says so in its picture too.
    response = os.path.join(os.path.dirname(os.path.abspath(a.bins_csv)), "response.json")
    interim = os.path.isfile(response) and json.load(open(response)).get("interim", False)
    ax.set_title(f"{a.title} ({total} patches{', an interim table' if interim else ''})")
    fig.savefig(a.out_png, dpi=120)
    print(f"plot_bins: wrote {a.out_png}")


if __name__ == "__main__":
    main()
