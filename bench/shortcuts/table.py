#!/usr/bin/env python3
"""Markdown table of bench/shortcuts/run.sh results: each shortcut next to the full computation
of the same bed (seed) and drive, with the encounter's integrated steps.

    bench/shortcuts/table.py [out/shortcuts/synthetic.csv]
"""
import csv
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "out/shortcuts/synthetic.csv"
rows = list(csv.DictReader(open(path)))
full = {(r["seed"], r["initial_slope_deg"]): r for r in rows if r["variant"] == "full"}
order = ["full", "skip", "skip_fine", "skip_all", "skip_coarse", "freeze", "tilt_reuse", "slab", "direct"]
rows.sort(key=lambda r: (float(r["initial_slope_deg"]), int(r["seed"]),
                         order.index(r["variant"]) if r["variant"] in order else 99))
print("| slope (deg) | seed | variant | moved | max displacement (m) | skipped (h) | frozen | wall (s) | moved in full |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for r in rows:
    ref = full.get((r["seed"], r["initial_slope_deg"]))
    print(f"| {r['initial_slope_deg']} + {r['slope_rise_deg']} | {r['seed']} | {r['variant']} | {r['moved']} | "
          f"{float(r['max_displacement_m']):.3g} | {float(r['skipped_s']) / 3600:.2f} | {r['frozen']} | {r['wall_s']} | "
          f"{ref['moved'] if ref else '-'} |")
