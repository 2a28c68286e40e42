#!/usr/bin/env python3
"""bench/validation/summarize.py on a synthetic results.csv whose answers are known: the
verdicts (within / outside the spread), the paired t, the half_box rows taken from the full runs
of half the box, the moved < 10 flag, and --doc writing between its markers (and refusing a file
without them), and the mean wall counting only whole walls. Run by ctest as validation_summary."""
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
tool = os.path.join(root, "bench", "validation", "summarize.py")
header = ("variant,contact,prep,box_m,grains,seed,slope_deg,rise_deg,g,moved,counted,resurfaced_pct,"
          "peak_moving,skipped_s,steps,wall_s,porosity,depth_m,status,engine,law")


def row(variant, box, grains, seed, moved, pct, status="ok", law=2, wall="100"):
    return f"{variant},seed_table,poured,{box},{grains},{seed},34.5,3,2.5e-05,{moved},{moved},{pct},1,0,6e6,{wall},0.46,0.6,{status},x,{law}"


rows = [header]
full8 = {1: 2.0, 2: 4.0, 3: 6.0}  # sd 2.0
for s, p in full8.items():
    rows.append(row("full", 8, 7141, s, 40, p))
    rows.append(row("full", 4, 1785, s, 12 if s > 1 else 5, p + 0.1))  # the 8 m box's half_box
    rows.append(row("skip_fine", 8, 7141, s, 40, p + 5.0,              # outside: +5 > 2 sd
                    wall="" if s == 3 else "100"))                     # seed 3 resumed: no whole wall
rows.append(row("short_prep", 8, 7141, 1, 40, 9.9, status="stopped: energy"))  # not ok: ignored
rows.append(row("full", 8, 7141, 4, 40, 99.0, law=1))                  # other law: filtered

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


with tempfile.TemporaryDirectory() as d:
    csv = os.path.join(d, "results.csv")
    open(csv, "w").write("\n".join(rows) + "\n")
    out = subprocess.run([sys.executable, tool, csv, "--law", "2"], capture_output=True, text=True)
    check(out.returncode == 0, f"exit {out.returncode}: {out.stderr}")
    text = out.stdout
    lines = {l.split("|")[1].strip(): l for l in text.splitlines() if l.startswith("| ") and "---" not in l}
    check("99" not in text, "a law-1 row leaked into the law-2 table")
    check("short_prep" not in text, "a stopped row was counted")
    hb = [l for l in text.splitlines() if l.startswith("| half_box")]
    check(len(hb) == 1 and "+0.10 (means of 3 and 3 beds, unpaired; Welch t +0.1; sd 2.00 against 2.00)" in hb[0]
          and "within the spread (2.00)" in hb[0],
          f"half_box from the 4 m full rows: {hb}")
    check(len(hb) == 1 and "provisional: 3 of the 5 seeds asked" in hb[0], f"fewer than 5 seeds is provisional: {hb}")
    sk = [l for l in text.splitlines() if l.startswith("| skip_fine")]
    check(len(sk) == 1 and "+5.00 +- 0.00 (3 seeds" in sk[0] and "outside the spread (2.00)" in sk[0],
          f"skip_fine verdict: {sk}")
    check(len(sk) == 1 and "| 100 (2 of 3 seeds) |" in sk[0], f"a resumed run's empty wall is not counted: {sk}")
    f4 = [l for l in text.splitlines() if l.startswith("| full") and "5 (5)" in l]
    check(len(f4) == 1 and "moved < 10 on seed 1" in f4[0], f"the 4 m full rows' flag: {f4}")
    doc = os.path.join(d, "doc.md")
    open(doc, "w").write("before\n<!-- validation table, law 2: bench/validation/summarize.py --law 2 -->\nOLD\n"
                         "<!-- end of the law-2 validation table -->\nafter\n")
    w = subprocess.run([sys.executable, tool, csv, "--law", "2", "--doc", doc], capture_output=True, text=True)
    body = open(doc).read()
    check(w.returncode == 0 and "OLD" not in body and "| skip_fine" in body and body.endswith("after\n")
          and body.startswith("before\n"), f"--doc: {w.stderr} {body[:200]}")
    bad = os.path.join(d, "bad.md")
    open(bad, "w").write("no markers\n")
    b = subprocess.run([sys.executable, tool, csv, "--law", "2", "--doc", bad], capture_output=True, text=True)
    check(b.returncode != 0 and "no markers" in b.stderr + b.stdout and open(bad).read() == "no markers\n",
          f"--doc without markers: rc {b.returncode} {b.stderr}")

for f in failures:
    print("FAILED:", f)
print("validation_summary:", "ok" if not failures else f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
