#!/usr/bin/env python3
"""Moved-grain count and largest displacement against time, full computation next to the
shortcuts, for the beds of bench/shortcuts/run.sh (reads WORK/<variant>_<slope>_<rise>_seed<k>/moved.csv).

    bench/shortcuts/plot.py [WORK=out/shortcuts/work] [OUT=docs/shortcut_histories.png]
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

work = sys.argv[1] if len(sys.argv) > 1 else "out/shortcuts/work"
out = sys.argv[2] if len(sys.argv) > 2 else "docs/shortcut_histories.png"
cases = [("38", "1.5", "2", "38 + 1.5 deg, bed 2"), ("38", "1.5", "1", "38 + 1.5 deg, bed 1"), ("30", "1.5", "1", "30 + 1.5 deg, bed 1")]
styles = {"full": ("k", "-", "full computation"), "skip": ("tab:red", "--", "quiescent skip 1e-3"),
          "skip_fine": ("tab:blue", ":", "quiescent skip 1e-4")}
fig, axes = plt.subplots(2, len(cases), figsize=(4.2 * len(cases), 6), sharex=True)
for c, (slope, rise, seed, title) in enumerate(cases):
    for v, (col, ls, label) in styles.items():
        path = os.path.join(work, f"{v}_{slope}_{rise}_seed{seed}", "moved.csv")
        if not os.path.exists(path):
            continue
        rows = list(csv.DictReader(open(path)))
        t = [(float(r["t_s"]) - 10800) / 3600 for r in rows]  # h from the peak of the slope rise
        axes[0][c].plot(t, [int(r["moved_count"]) for r in rows], color=col, ls=ls, label=label)
        axes[1][c].semilogy(t, [max(float(r["max_displacement_m"]), 1e-9) for r in rows], color=col, ls=ls)
    axes[0][c].set_title(title)
    axes[1][c].set_xlabel("time from the slope's peak (h)")
axes[0][0].set_ylabel("grains moved > 0.5 R")
axes[1][0].set_ylabel("largest displacement (m)")
axes[0][0].legend(fontsize=8)
fig.suptitle("DEM shortcuts: 300-grain patch, slope raised by 1.5 deg (Gaussian, sigma 30 min)")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
