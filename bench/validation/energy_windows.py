#!/usr/bin/env python3
"""Windowed energy account of a failure_angle trace (trace=<csv>): over each window of W s,
dE - dW = (KE + elastic) change minus the external work done (the never-restarted work total)
plus the kinetic energy the active set zeroed at sleeps, so traces with and without the active
set compare on the same footing. Contacts only
dissipate, so dE - dW > 0 beyond the integrator's fluctuation is energy from nowhere.
  energy_windows.py TRACE.csv [window_s=1] [from_deg=0]"""
import csv
import sys

path = sys.argv[1]
window = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
from_deg = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
rows = [r for r in csv.DictReader(open(path)) if float(r["deg"]) >= from_deg]
if len(rows) < 2:
    sys.exit(f"{path}: fewer than two trace rows at or above {from_deg:g} deg (a failure_angle trace=<csv>?)")
work_key = "work_total_J" if "work_total_J" in rows[0] else "work_J"
pos, worst, n, gain = 0, None, 0, 0.0
last = rows[0]
for r in rows[1:]:
    if float(r["t_s"]) - float(last["t_s"]) < window - 1e-6:
        continue
    e0 = float(last["kinetic_J"]) + float(last["elastic_J"])
    e1 = float(r["kinetic_J"]) + float(r["elastic_J"])
    d = (e1 - e0) - (float(r[work_key]) - float(last[work_key]))
    if "slept_KE_J" in r:
        d += float(r["slept_KE_J"]) - float(last["slept_KE_J"])
    rel = d / max(e0, e1)
    n += 1
    if d > 0:
        pos += 1
        gain += d
    if worst is None or rel > worst[0]:
        worst = (rel, d, last["t_s"], r["t_s"], r["deg"], e0, e1)
    last = r
print(f"{path}: {n} windows of {window:g} s from {from_deg:g} deg; {pos} with dE - dW > 0, "
      f"summing {gain:.3e} J")
rel, d, t0, t1, deg, e0, e1 = worst
print(f"largest: {d:.3e} J = {rel:.3%} of E, over t = {t0}-{t1} s ({deg} deg), E {e0:.3e} -> {e1:.3e} J")
