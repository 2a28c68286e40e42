#!/usr/bin/env python3
"""When grains move, relative to perigee: the first-motion time and the time of most grains
moving over the response table's patches that moved (the seed's claim: "active grain motion
most commonly occurs in the half hour before perigee", Kim et al. 2023 Sec. 5).

    python3 scripts/plots/plot_motion_times.py PATCHES_CSV OUT_PNG [--title TEXT] [--bin 10]

PATCHES_CSV is a response table's patches.csv (written by tidesurf's study, patches_csv), with
at least the columns moved_count, first_motion_s and most_moving_s (seconds from perigee; "nan"
for a patch where nothing moved). Two histograms (bins of --bin minutes) with perigee and the
half hour before it marked. Prints one line per quantity: patches counted, median (min), and
the fraction in [-30, 0] min, so a log holds the numbers the figure shows.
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

NEEDED = ["moved_count", "first_motion_s", "most_moving_s"]
QUANTITIES = [("first_motion_s", "first grain moved"), ("most_moving_s", "most grains moving")]


def read_times(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or any(c not in rows[0] for c in NEEDED):
        sys.exit(f"plot_motion_times: {path}: header must hold the columns {', '.join(NEEDED)}")
    col = {name: rows[0].index(name) for name in NEEDED}
    times = {q: [] for q, _ in QUANTITIES}
    patches = 0
    for k, r in enumerate(rows[1:], start=2):
        if not r:
            continue
        if len(r) != len(rows[0]):
            sys.exit(f"plot_motion_times: {path}:{k}: {len(r)} fields, expected {len(rows[0])}")
        patches += 1
        try:
            moved = float(r[col["moved_count"]])
            vals = {q: float(r[col[q]]) for q, _ in QUANTITIES}
        except ValueError:
            sys.exit(f"plot_motion_times: {path}:{k}: not a number in {[r[col[c]] for c in NEEDED]}")
        if moved > 0:
            for q, v in vals.items():
                if math.isfinite(v):
                    times[q].append(v / 60.0)
    return patches, times


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("patches_csv")
    ap.add_argument("out_png")
    ap.add_argument("--title", default="")
    ap.add_argument("--bin", type=float, default=10.0, help="histogram bin width (min)")
    a = ap.parse_args()
    if not a.bin > 0:
        sys.exit(f"plot_motion_times: --bin {a.bin}: give a positive width in minutes")
    patches, times = read_times(a.patches_csv)
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    edges = np.arange(-180.0, 180.0 + a.bin, a.bin)
    for ax, (q, label) in zip(axes, QUANTITIES):
        t = np.array(times[q])
        ax.axvspan(-30, 0, color="0.9", label="the half hour before perigee")
        ax.axvline(0, color="k", lw=1, ls=":", label="perigee")
        if t.size:
            ax.hist(np.clip(t, edges[0], edges[-1]), bins=edges, color="tab:green", edgecolor="k", lw=0.5)
            inside = float(np.mean((t >= -30) & (t <= 0)))
            text = f"{t.size} of {patches} patches; median {np.median(t):+.0f} min; {100 * inside:.0f} % in [-30, 0] min"
        else:
            text = f"no patch of {patches} moved a grain"
        print(f"{label}: {text}")
        ax.set_title(f"{label}: {text}", fontsize=9)
        ax.set_ylabel("patches")
        ax.legend(fontsize=8, loc="upper left")
    axes[-1].set_xlabel("time from perigee (min)")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out_png, dpi=120)


if __name__ == "__main__":
    main()
