#!/usr/bin/env python3
"""The failure-angle table of docs/dem.md from bench/failure_angle/results.csv: one row per
configuration (contact law, contact, box, grains, floor, preparation, start slope), mean +- std over seeds of
the tilt at which more than 2 %, 10 % and 50 % of the grains had moved more than R/2.
    bench/failure_angle/summarize.py [results.csv]
A level never crossed before the run's end (max tilt) counts as missing, and the row says so."""
import csv
import math
import sys
from collections import OrderedDict

path = sys.argv[1] if len(sys.argv) > 1 else "bench/failure_angle/results.csv"
groups = OrderedDict()
with open(path) as f:
    for r in csv.DictReader(f):
        key = (r.get("law") or "1", r["contact"], r["box_m"], r["grains"], r["floor"], r.get("prep") or "poured", r.get("start_deg") or "0",
               r.get("sleep") or "off",
               (f'{r.get("pile_grains") or 11000}-grain pile at {r.get("pile_g_scale") or 1} G' if (r.get("prep") == "carved") else ""))
        groups.setdefault(key, []).append(r)


def stat(rows, col):
    v = [float(r[col]) for r in rows if r[col] not in ("", "nan", "-nan")]
    v = [x for x in v if math.isfinite(x)]
    if not v:
        return "-"
    m = sum(v) / len(v)
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    miss = len(rows) - len(v)
    txt = f"{m:.1f} +- {s:.1f}" if len(v) > 1 else f"{m:.1f}"
    return txt + (f" ({miss} not reached)" if miss else "")


print("| law | contact | box (m) | grains | depth (m) | floor | preparation | active set | porosity | coordination | seeds | 2 % moved (deg) | 10 % (deg) | 50 % (deg) | wall (s, mean) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for (law, c, box, n, floor, prep, start, sleep, pile), rows in groups.items():
    mean = lambda col: sum(float(r[col]) for r in rows) / len(rows)
    seeds = ",".join(r["seed"] for r in rows)
    print(f"| {law} | {c} | {box} | {n} | {mean('depth_m'):.2f} | {floor} | {prep}{f' ({pile})' if pile else ''}{'' if start in ('0', '') else f' (fast to {start} deg)'} | "
          f"{sleep} | {mean('porosity'):.3f} | {mean('coordination'):.2f} | {seeds} | {stat(rows, 'deg_2pct')} | "
          f"{stat(rows, 'deg_10pct')} | {stat(rows, 'deg_50pct')} | {mean('wall_s'):.0f} |")
