#!/usr/bin/env python3
"""bench/table_walls.py and bench/table_motion.py on a synthetic patch store whose answers are
known: the walls per slope class and the projection (rounds of the mean wall), the movers'
rows beside their facet's drive and where their first motions fall, and the refusals of a store
without patches, a run without facets.csv and a result.json without a key, each naming the file.
Run by ctest as table_tools."""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
walls_tool = os.path.join(root, "bench", "table_walls.py")
motion_tool = os.path.join(root, "bench", "table_motion.py")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(tool, *args):
    return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)


def patch(store, orientation, facet, slope, wall, moved, first=None):
    d = os.path.join(store, orientation, f"patch_{facet}")
    os.makedirs(d)
    json.dump({"facet": facet, "initial_slope_deg": slope, "max_slope_change_deg": 1.0, "resurfaced_pct": 0.1 * moved,
               "moved_count": moved, "first_motion_s": first, "most_moving_s": first, "bed_seed": 2,
               "wall_time_s": wall}, open(os.path.join(d, "result.json"), "w"))


with tempfile.TemporaryDirectory() as d:
    store, rundir = os.path.join(d, "store"), os.path.join(d, "run")
    r = run(walls_tool, store)
    check(r.returncode != 0 and "no <orientation>/patch_<facet>/result.json" in r.stderr, f"empty store: {r.stderr}")
    patch(store, "x", 1, 10.0, 100.0, 0)
    patch(store, "x", 2, 12.0, 300.0, 1, first=-600.0)     # low class: mean 200 s; within 10 min of perigee
    patch(store, "y", 3, 32.0, 400.0, 2, first=-3000.0)    # high class; before -30 min
    r = run(walls_tool, store, "--budget", "5", "--cores", "2")
    check(r.returncode == 0, f"table_walls exit {r.returncode}: {r.stderr}")
    check("| low (< 15 deg) | 2 | 1 | 200 s (100-300) | 18.0 |" in r.stdout, f"low class: {r.stdout}")
    check("| high (>= 30 deg) | 1 | 1 | 400 s (400-400) | 9.0 |" in r.stdout, f"high class: {r.stdout}")
    check("5 patches on 2 cores = 3 rounds x 267 s = 0.22 h" in r.stdout, f"projection: {r.stdout}")
    r = run(walls_tool, store, "--budget", "5")
    check(r.returncode != 0 and "both" in r.stderr, f"--budget alone: {r.stderr}")

    r = run(motion_tool, rundir, store)
    check(r.returncode != 0 and "facets.csv not found" in r.stderr, f"no run: {r.stderr}")
    for o, rows in (("x", "2,11.9,13.1,240"), ("y", "3,31.8,33.2,-60")):
        os.makedirs(os.path.join(rundir, o))
        open(os.path.join(rundir, o, "facets.csv"), "w").write(
            "facet,min_slope_deg,max_slope_deg,time_of_max_change_s\n" + rows + "\n")
    r = run(motion_tool, rundir, store)
    check(r.returncode == 0, f"table_motion exit {r.returncode}: {r.stderr}")
    check("2 of 3 patches" in r.stdout, f"movers counted: {r.stdout}")
    check("| x/2 | 12.0 deg | +1.00 deg (+4 min) | 11.90-13.10 deg | 1 |" in r.stdout, f"x/2's row: {r.stdout}")
    check("1 of 2 in [-30, 0] min, 1 within 10 min of perigee, 1 before -30 min, 0 after perigee" in r.stdout,
          f"first-motion counts: {r.stdout}")
    bad = os.path.join(store, "y", "patch_3", "result.json")
    j = json.load(open(bad))
    del j["bed_seed"]
    json.dump(j, open(bad, "w"))
    r = run(motion_tool, rundir, store)
    check(r.returncode != 0 and "patch_3/result.json: no bed_seed" in r.stderr, f"a missing key: {r.stderr}")

if failures:
    print("table_tools: FAILED\n  " + "\n  ".join(failures))
    sys.exit(1)
print("table_tools: ok")
