#!/usr/bin/env python3
"""The patches of a response-table store that moved grains, beside their facet's drive.

    python3 bench/table_motion.py RUN_DIR [STORE]

For every <orientation>/patch_<facet>/result.json of STORE (default data/response/apophis_2029)
with moved grains, prints one Markdown row: initial slope, maximum slope change and its time,
the slope's range over the window (from RUN_DIR/<orientation>/facets.csv, the dynamics of a run
of the table scenario), moved grains, resurfaced %, the first-motion time and the time of most
grains moving (min from perigee), and the bed. It then counts the first motions by where they
fall: in [-30, 0] min (the seed's "half hour before perigee"), within 10 min of perigee, before
-30 min, and after perigee. Whether a motion far from the largest slope change is the tide's or
the bed's own is what the constant-drive controls of docs/results-apophis.md test. Python 3
standard library only.
"""
import csv
import glob
import json
import os
import sys

KEYS = ("facet", "initial_slope_deg", "max_slope_change_deg", "resurfaced_pct", "first_motion_s", "most_moving_s",
        "bed_seed")


def main(argv):
    if not argv or len(argv) > 2:
        sys.exit("usage: table_motion.py RUN_DIR [STORE]")
    run = argv[0]
    store = argv[1] if len(argv) > 1 else "data/response/apophis_2029"
    files = sorted(glob.glob(os.path.join(store, "*", "patch_*", "result.json")))
    if not files:
        sys.exit(f"table_motion: no <orientation>/patch_<facet>/result.json under {store}")
    facets = {}
    rows = []
    for f in files:
        try:
            r = json.load(open(f))
            if int(r["moved_count"]) == 0:
                continue
        except (KeyError, ValueError, json.JSONDecodeError) as e:
            sys.exit(f"table_motion: {f}: {e!r}")
        missing = [k for k in KEYS if k not in r]
        if missing:
            sys.exit(f"table_motion: {f}: no {', '.join(missing)} (a result.json of an older engine?)")
        o = os.path.basename(os.path.dirname(os.path.dirname(f)))
        if o not in facets:
            path = os.path.join(run, o, "facets.csv")
            if not os.path.isfile(path):
                sys.exit(f"table_motion: {path} not found: RUN_DIR must be a run of the table's scenario")
            facets[o] = {int(d["facet"]): d for d in csv.DictReader(open(path))}
        d = facets[o].get(int(r["facet"]))
        if d is None:
            sys.exit(f"table_motion: facet {r['facet']} not in {run}/{o}/facets.csv")
        rows.append((o, r, d))
    rows.sort(key=lambda x: x[1]["initial_slope_deg"])
    print(f"{len(rows)} of {len(files)} patches in {store} moved grains")
    print("| patch | initial slope | max change (at) | slope range | moved | resurfaced | first motion | most moving | bed |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for o, r, d in rows:
        print(f"| {o}/{r['facet']} | {r['initial_slope_deg']:.1f} deg | {r['max_slope_change_deg']:+.2f} deg "
              f"({float(d['time_of_max_change_s']) / 60:+.0f} min) | {float(d['min_slope_deg']):.2f}-"
              f"{float(d['max_slope_deg']):.2f} deg | {r['moved_count']} | {r['resurfaced_pct']:.3f} % | "
              f"{r['first_motion_s'] / 60:+.0f} min | {r['most_moving_s'] / 60:+.0f} min | {r['bed_seed']} |")
    first = [r["first_motion_s"] / 60 for _, r, _ in rows]
    n = len(first)
    if n:
        half = sum(1 for t in first if -30 <= t <= 0)
        near = sum(1 for t in first if abs(t) <= 10)
        early = sum(1 for t in first if t < -30)
        print(f"first motion: {half} of {n} in [-30, 0] min, {near} within 10 min of perigee, "
              f"{early} before -30 min, {n - half - early} after perigee")


if __name__ == "__main__":
    main(sys.argv[1:])
