#!/usr/bin/env python3
"""Markdown tables of bench/shortcuts/stiffness.sh: the moved count and largest displacement of
each bed and drive at every contact stiffness (expected_speed), then what each run cost.

    bench/shortcuts/stiffness_table.py [out/stiffness/stiffness.csv]

Rows of variants other than skip_fine (the full-encounter checks) are listed under their own
variant name; a run stopped early (ENCOUNTER_HOURS, case name ending _stop<h>) says so and is
set against the skip_fine run of the same case at the same time, read from that run's
per-minute history (OUT_DIR/work/<case>/moved.csv). Missing runs show as '-'.
"""
import csv
import os
import re
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "out/stiffness/stiffness.csv"
work = os.path.join(os.path.dirname(os.path.abspath(path)), "work")
rows = list(csv.DictReader(open(path)))
speeds = sorted({float(r["expected_speed_m_s"]) for r in rows})


def stop_of(r):
    m = re.search(r"_stop([0-9.]+)$", r["case"])
    return float(m.group(1)) if m else 6.0


def label(variant, stop):
    if variant == "skip_fine":
        return "skip_fine"
    return f"{variant} (no skip)" + (f", stopped {stop:g} h in" if stop < 6 else "")


by = {}
for r in rows:
    by[(label(r["variant"], stop_of(r)), float(r["initial_slope_deg"]), int(r["seed"]), float(r["expected_speed_m_s"]))] = r
cases = sorted({(k[0] != "skip_fine", k[1], k[2], k[0]) for k in by})


def cell(r, f):
    return f(r) if r else "-"


def g3(x):
    return f"{float(x):.3g}"


head = " / ".join(f"{v:g}" for v in speeds)
print(f"| slope (deg) | seed | encounter | moved at {head} m/s | max displacement (m) at {head} m/s |")
print("| --- | --- | --- | --- | --- |")
for _, slope, seed, variant in cases:
    rs = [by.get((variant, slope, seed, v)) for v in speeds]
    enc = variant
    moved = " / ".join(cell(r, lambda r: r["moved"]) for r in rs)
    dmax = " / ".join(cell(r, lambda r: g3(r["max_displacement_m"])) for r in rs)
    print(f"| {slope:g} + {rs[0]['slope_rise_deg'] if rs[0] else next(r for r in rs if r)['slope_rise_deg']} | {seed} | {enc} | {moved} | {dmax} |")

print()
print("| slope (deg) | seed | encounter | v (m/s) | k_n (N/m) | dt (s) | steps (tilt+settle+encounter) | encounter steps | skipped (h) | preparation wall (s) | wall (s) | wall / soft wall |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for _, slope, seed, variant in cases:
    soft = by.get((variant, slope, seed, speeds[0]))
    for v in speeds:
        r = by.get((variant, slope, seed, v))
        if not r:
            continue
        steps = int(r["steps"]) - int(r["bed_steps"])
        ratio = f"{float(r['wall_s']) / float(soft['wall_s']):.1f}" if soft else "-"
        print(f"| {slope:g} | {seed} | {variant} | {v:g} | {g3(r['k_n'])} | {g3(r['dt_s'])} | {steps:,} | "
              f"{int(r['encounter_steps']):,} | {float(r['skipped_s']) / 3600:.2f} | {float(r['prep_wall_s']):.0f} | "
              f"{float(r['wall_s']):.0f} | {ratio} |")
stopped = [r for r in rows if stop_of(r) < 6]
if stopped:
    print()
    print("| stopped check | v (m/s) | moved / max displacement (m) at the stop | skip_fine at the same time |")
    print("| --- | --- | --- | --- |")
    for r in stopped:
        t = stop_of(r) * 3600
        ref = r["case"].replace(r["variant"] + "_", "skip_fine_", 1)[: -len(f"_stop{stop_of(r):g}")]
        hist = os.path.join(work, ref, "moved.csv")
        at = "-"
        if os.path.exists(hist):
            h = [x for x in csv.DictReader(open(hist)) if float(x["t_s"]) <= t + 1e-3]
            if h:
                at = f"{h[-1]['moved_count']} / {float(h[-1]['max_displacement_m']):.4g} (t = {float(h[-1]['t_s']) / 3600:.2f} h)"
        print(f"| {r['case']} | {float(r['expected_speed_m_s']):g} | {r['moved']} / {float(r['max_displacement_m']):.4g} | {at} |")
total = sum(float(r["wall_s"]) for r in rows)
print()
print(f"Total wall time of the {len(rows)} runs: {total:.0f} s ({total / 60:.1f} min, one core).")
