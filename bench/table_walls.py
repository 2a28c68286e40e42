#!/usr/bin/env python3
"""Wall time per patch of a response-table patch store, by slope class (issue 20 item 4).

    python3 bench/table_walls.py [STORE] [--budget N --cores K]

STORE defaults to data/response/apophis_2029 (the committed Apophis table). Reads every
<orientation>/patch_<facet>/result.json and prints, per initial-slope class, the number of
patches, how many moved grains, and their wall time on one core (mean, min, max), then
patches per core-hour. With --budget and --cores it projects a study of N such patches on K
cores from the store's mean wall (the store's slope mix, not the new study's: say so when you
quote it). The walls are as measured, under whatever else ran on the machine: result.json
records the wall, not the load; data/response/apophis_2029/README.md says what ran beside.
Python 3 standard library only.
"""
import glob
import json
import os
import statistics
import sys

CLASSES = [("low (< 15 deg)", 0.0, 15.0), ("mid (15-25 deg)", 15.0, 25.0), ("mid (25-30 deg)", 25.0, 30.0),
           ("high (>= 30 deg)", 30.0, 90.0)]


def option(argv, name):
    if name in argv:
        i = argv.index(name)
        if i + 1 >= len(argv):
            sys.exit(f"table_walls: {name} needs a value")
        return argv[i + 1]
    return None


def main(argv):
    budget, cores = option(argv, "--budget"), option(argv, "--cores")
    args = [a for a in argv if not a.startswith("--") and a not in (budget, cores)]
    store = args[0] if args else "data/response/apophis_2029"
    files = sorted(glob.glob(os.path.join(store, "*", "patch_*", "result.json")))
    if not files:
        sys.exit(f"table_walls: no <orientation>/patch_<facet>/result.json under {store}")
    rows = []
    for f in files:
        try:
            r = json.load(open(f))
            rows.append((float(r["initial_slope_deg"]), float(r["wall_time_s"]), int(r["moved_count"])))
        except (KeyError, ValueError, json.JSONDecodeError) as e:
            sys.exit(f"table_walls: {f}: {e}")
    print(f"{len(rows)} patches in {store}")
    print("| initial slope | patches | moved grains | wall per patch, one core: mean (min-max) | patches per core-hour |")
    print("| --- | --- | --- | --- | --- |")
    for name, lo, hi in CLASSES + [("all", 0.0, 90.0)]:
        sel = [r for r in rows if lo <= r[0] < hi]
        if not sel:
            continue
        w = [r[1] for r in sel]
        m = statistics.mean(w)
        print(f"| {name} | {len(sel)} | {sum(1 for r in sel if r[2] > 0)} | {m:.0f} s ({min(w):.0f}-{max(w):.0f}) | "
              f"{3600 / m:.1f} |")
    if budget or cores:
        try:
            n, k = int(budget), int(cores)
            assert n > 0 and k > 0
        except (TypeError, ValueError, AssertionError):
            sys.exit("table_walls: --budget and --cores take positive integers, both")
        m = statistics.mean(r[1] for r in rows)
        rounds = -(-n // k)
        print(f"projected: {n} patches on {k} cores = {rounds} rounds x {m:.0f} s = {rounds * m / 3600:.2f} h of wall, "
              f"{n * m / 3600:.1f} core-hours (the store's mean wall; DEM only)")


if __name__ == "__main__":
    main(sys.argv[1:])
