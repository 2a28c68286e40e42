#!/usr/bin/env python3
"""scripts/plots/publish_table_figures.sh on a synthetic study run: it copies the eight figures
under their stable names, writes the provenance README from response.json and patches.csv (an
interim table says so), and refuses a run without a finished table or with a figure missing,
naming the file. Run by ctest as publish_table_figures."""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
tool = os.path.join(root, "scripts", "plots", "publish_table_figures.sh")
sources = ["response/bins.png", "response/motion_times.png", "x/resurfacing_map.png", "y/resurfacing_map.png",
           "z/resurfacing_map.png", "orientations.png", "resurfacing_probability.png", "resurfacing_mean.png"]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


with tempfile.TemporaryDirectory() as d:
    run, dest = os.path.join(d, "run"), os.path.join(d, "figs")
    r = subprocess.run(["bash", tool, run, dest], capture_output=True, text=True)
    check(r.returncode == 2 and "response.json not found" in r.stderr, f"no table: {r.returncode} {r.stderr}")
    for s in sources:
        os.makedirs(os.path.dirname(os.path.join(run, s)), exist_ok=True)
        open(os.path.join(run, s), "w").write(s)  # the content names its source
    json.dump({"interim": True, "dem_digest": "abc123", "engine": "0.1.0 (git t)", "date_utc": "2026-12-21T00:00:00Z",
               "command_line": "tidesurf run t.yaml"}, open(os.path.join(run, "response", "response.json"), "w"))
    open(os.path.join(run, "response", "patches.csv"), "w").write(
        "orientation,facet,moved_count,resurfaced_pct\nx,1,0,0\nx,2,3,0.2\ny,5,0,0\n")
    os.remove(os.path.join(run, "resurfacing_mean.png"))
    r = subprocess.run(["bash", tool, run, dest], capture_output=True, text=True)
    check(r.returncode == 2 and "resurfacing_mean.png not found" in r.stderr, f"a missing figure: {r.stderr}")
    check(not os.path.exists(dest), "a refused run copied something")
    open(os.path.join(run, "resurfacing_mean.png"), "w").write("resurfacing_mean.png")
    r = subprocess.run(["bash", tool, run, dest], capture_output=True, text=True)
    check(r.returncode == 0, f"exit {r.returncode}: {r.stderr}")
    check(open(os.path.join(dest, "map_y.png")).read() == "y/resurfacing_map.png", "map_y.png is not y's map")
    check(open(os.path.join(dest, "mean_over_orientations.png")).read() == "resurfacing_mean.png", "the mean map")
    readme = open(os.path.join(dest, "README.md")).read() if os.path.exists(os.path.join(dest, "README.md")) else ""
    check("patches: 3 (1 of them moved grains)" in readme, f"patch count: {readme}")
    check("interim: yes" in readme and "abc123" in readme and "tidesurf run t.yaml" in readme, f"provenance: {readme}")

if failures:
    print("publish_table_figures: FAILED\n  " + "\n  ".join(failures))
    sys.exit(1)
print("publish_table_figures: ok")
