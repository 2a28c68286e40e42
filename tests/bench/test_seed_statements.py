#!/usr/bin/env python3
"""scripts/plots/seed_statements.py on a synthetic study run folder whose verdicts are known:
the global fraction against 1 %, the timing share with its Wilson interval, the high class in
every orientation, the mid-slope and negative-variation comparisons, the 30-orientation class
shares, a run that named a committed table, an interim table (zero-filled class area makes the verdicts such zeros could produce undecided),
--doc writing between its markers, and clear refusals (no run folder, no markers).
Run by ctest as seed_statements."""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
tool = os.path.join(root, "scripts", "plots", "seed_statements.py")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def write_run(d):
    os.makedirs(os.path.join(d, "response"))
    rows = ["orientation,facet,initial_slope_deg,slope_variation_deg,a0_mps2,moved_count,resurfaced_pct,"
            "first_motion_s,most_moving_s,wall_s,unit_key"]
    # Mid slopes rising > 0.5 deg resurface (3-5 %) at -20 min; the others hardly (0-0.2 %, one
    # grain at +33 min on 5 of 6); steep ones at -20 min (inside the half hour before perigee) on
    # 13 of 15 patches, so 19 of the 26 that moved are inside it.
    for k in range(6):
        rows.append(f"x,{k},20,{0.6 + 0.1 * k},1e-4,5,{3 + 0.4 * k},-1500,-1200,10,u{k}")
    for k in range(6):
        t = "nan" if k == 0 else 2000
        rows.append(f"x,{10 + k},20,{-1 + 0.1 * k},1e-4,{min(k, 1)},{0.04 * k},{t},{t},10,v{k}")
    for k in range(15):
        t = -1200 if k < 13 else 3000
        rows.append(f"y,{20 + k},33,{0.2 + 0.1 * k},1e-4,8,{4 + 0.1 * k},{t},{t},10,w{k}")
    open(os.path.join(d, "response", "patches.csv"), "w").write("\n".join(rows) + "\n")
    for case, g, lo, hi, hlo in (("x", 0.9, 0.7, 1.1, 0.5), ("y", 0.5, 0.4, 0.6, 0.2), ("random_0", 0.6, 0.5, 0.7, 0.0)):
        os.makedirs(os.path.join(d, case))
        s = {"global_expected_resurfacing_pct": g, "global_expected_resurfacing_pct_95": [lo, hi],
             "classes": {"high": {"facets": 10, "mean_pct": hlo + 1, "mean_pct_95": [hlo, hlo + 2]}}}
        json.dump(s, open(os.path.join(d, case, "summary.json"), "w"))
    orient = ["orientation,class,mean_pct,std_pct,frac_ge3", "x,high,1,0.1,0.9"]
    for k, (h, m) in enumerate(((0.2, 0.05), (0.5, 0.08), (0.9, 0.3))):
        orient += [f"random_{k},high,1,0.1,{h}", f"random_{k},mid,1,0.1,{m}"]
    open(os.path.join(d, "orientations.csv"), "w").write("\n".join(orient) + "\n")


def line(text, start):
    found = [l for l in text.splitlines() if l.startswith("| " + start)]
    return found[0] if len(found) == 1 else f"<{len(found)} lines starting '{start}'>"


with tempfile.TemporaryDirectory() as d:
    run = os.path.join(d, "run")
    write_run(run)
    out = subprocess.run([sys.executable, tool, run], capture_output=True, text=True)
    check(out.returncode == 0, f"exit {out.returncode}: {out.stderr}")
    t = out.stdout
    check("27 patches (26 moved grains), 3 orientations" in t, "the header counts")
    g = line(t, "about 1 %")
    check("agrees" in g and "[0.40, 1.10] %" in g and "median 0.60 %" in g, f"global: {g}")
    m = line(t, "grain motion")
    # 19 of 26 patches that moved are at -20 min: 73.1 %, Wilson [53.9, 86.3] % -> agrees (the
    # interval's definition solved independently: the roots in p of (19/26 - p)^2 = z^2 p (1 - p) / 26
    # are 0.53917 and 0.86296).
    check("73.1 % in the half hour" in m and "Wilson [53.9, 86.3] %" in m and "| agrees" in m, f"timing: {m}")
    h = line(t, "slopes above 30")
    check("2 of 3 orientations" in h and "disagrees: 1 orientation without" in h, f"high slopes: {h}")
    mid = line(t, "mid slopes")
    check("(6 patches)" in mid and "| agrees" in mid, f"mid slopes: {mid}")
    n = line(t, "negative")
    check("(6 patches, 5 moved grains)" in n and "| agrees" in n, f"negative: {n}")
    s32 = line(t, "32-80 %")
    check("range 20.0 .. 90.0 %" in s32 and "agrees" in s32, f"high share: {s32}")
    s10 = line(t, "about 10 %")
    check("range 5.0 .. 30.0 %" in s10 and "agrees" in s10, f"mid share: {s10}")

    # One orientation without an interval: the span is unknown, whichever order the cases come in.
    import shutil
    gap = os.path.join(d, "gap")
    shutil.copytree(run, gap)
    os.makedirs(os.path.join(gap, "w"))
    json.dump({"global_expected_resurfacing_pct": 0.7, "classes": {}}, open(os.path.join(gap, "w", "summary.json"), "w"))
    g2 = line(subprocess.run([sys.executable, tool, gap], capture_output=True, text=True).stdout, "about 1 %")
    check("undecided: no interval" in g2, f"an orientation without an interval: {g2}")

    # An interim table: the mid class's slope rows hold no patch in random_0 (its zeros are no
    # measurement), so the verdicts that such zeros could have produced become undecided; the
    # high class, measured everywhere, keeps its verdict.
    zf = os.path.join(d, "interim")
    shutil.copytree(run, zf)
    path = os.path.join(zf, "random_0", "summary.json")
    s0 = json.load(open(path))
    s0["classes"]["mid"] = {"facets": 30, "area_m2": 300.0, "mean_pct": 0.0, "mean_pct_95": [0, 0],
                            "frac_area_zero_filled": 0.5}
    s0["classes"]["high"]["area_m2"] = 100.0
    s0["frac_area_zero_filled"] = 150.0 / 400.0  # the whole surface's share, as extrapolate writes it
    json.dump(s0, open(path, "w"))
    orient_path = os.path.join(zf, "orientations.csv")
    text = open(orient_path).read()
    open(orient_path, "w").write(text.replace("random_1,mid,1,0.1,0.08", "random_1,mid,1,0.1,0.0")
                                 .replace("random_2,mid,1,0.1,0.3", "random_2,mid,1,0.1,0.0"))
    json.dump({"interim": True}, open(os.path.join(zf, "response", "response.json"), "w"))
    tz = subprocess.run([sys.executable, tool, zf], capture_output=True, text=True).stdout
    check("**An interim table**" in tz.splitlines()[0], f"interim header: {tz.splitlines()[0]}")
    check("interim" not in t.splitlines()[0], "a run without response.json is not called interim")
    gz = line(tz, "about 1 %")
    # random_0: 150 of its 400 m^2 zero-filled: 38 %
    check("undecided: 38 % of the surface" in gz, f"interim global: {gz}")
    mz = line(tz, "about 10 %")
    check("undecided: 50 % of the mid class's area" in mz and "range 0.0 .. 5.0 %" in mz, f"interim mid share: {mz}")
    hz = line(tz, "32-80 %")
    check("| agrees" in hz, f"interim high share (measured): {hz}")

    # A run that named a committed table (study.resurfacing response_table): no response/ of its
    # own, the table found through the folder its summaries name, and that table's interim mark.
    named = os.path.join(d, "named")
    shutil.copytree(zf, named)
    committed = os.path.join(d, "committed_table")
    shutil.move(os.path.join(named, "response"), committed)
    for path in __import__("glob").glob(os.path.join(named, "*", "summary.json")):
        s = json.load(open(path))
        s["response_table"] = {"folder": committed}
        json.dump(s, open(path, "w"))
    tn = subprocess.run([sys.executable, tool, named], capture_output=True, text=True)
    check(tn.returncode == 0, f"named table: exit {tn.returncode}: {tn.stderr}")
    head = tn.stdout.splitlines()[0] if tn.stdout else ""
    check(f"(the table of `{committed}`)" in head and "27 patches" in head and "**An interim table**" in head,
          f"named table header: {head}")
    check(line(tn.stdout, "about 1 %") == gz, "a named table gives the verdicts of the same table in the run folder")

    doc = os.path.join(d, "doc.md")
    open(doc, "w").write("before\n<!-- seed statements: scripts/plots/seed_statements.py -->\nOLD\n"
                         "<!-- end of the seed statements -->\nafter\n")
    w = subprocess.run([sys.executable, tool, run, "--doc", doc], capture_output=True, text=True)
    body = open(doc).read()
    check(w.returncode == 0 and "OLD" not in body and "| about 1 %" in body and body.endswith("after\n"),
          f"--doc: exit {w.returncode} {w.stderr}")
    md = os.path.join(d, "statements.md")
    w = subprocess.run([sys.executable, tool, run, "--out", md], capture_output=True, text=True)
    check(w.returncode == 0 and open(md).read() == t, f"--out: exit {w.returncode} {w.stderr}")
    open(doc, "w").write("no markers\n")
    w = subprocess.run([sys.executable, tool, run, "--doc", doc], capture_output=True, text=True)
    check(w.returncode != 0 and "needs the lines" in w.stderr, f"--doc without markers: {w.stderr}")
    w = subprocess.run([sys.executable, tool, os.path.join(d, "nothing")], capture_output=True, text=True)
    check(w.returncode != 0 and "no such folder" in w.stderr and "Traceback" not in w.stderr,
          f"missing run folder: {w.stderr}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("seed_statements: all checks passed")
