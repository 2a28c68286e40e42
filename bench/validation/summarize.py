#!/usr/bin/env python3
"""The validation table of docs/accuracy-vs-speed.md "Near failure" from
bench/validation/results.csv: for each drive (contact law, contact, preparation, reference box,
slope, rise), one row per variant with the moved grains and resurfaced % of every seed, their
mean +- std, and each variant's per-seed difference from the full run beside the full runs'
bed-to-bed spread.
    bench/validation/summarize.py [results.csv] [--law N] [--doc FILE]
--doc writes the table into FILE between the lines "<!-- validation table, law N: ... -->" and
"<!-- end of the law-N validation table -->" (docs/accuracy-vs-speed.md) instead of printing it.
Only rows with status ok count. half_box rows (box/2, count/4) are grouped under the full box
they stand in for, and so is a full run of half the box and a quarter of the grains (the same
bed size; another pour, so not paired with it: the difference of the means, Welch's t and the
two spreads, within when the means differ by at most the full box's sd). The verdict column
applies the rule of docs/accuracy-vs-speed.md: a shortcut
is "within the spread" when the mean of its per-seed differences in resurfaced % lies inside
one standard deviation of the full runs across seeds and no seed differs by more than two; a
comparison needs at least 2 common seeds (below the 5 the issue asks it is marked provisional), and seeds whose full run moved fewer than 10 grains
are named (they compare little). Beside it, the paired t statistic of the per-seed differences
(mean over its standard error): a shift the same on every seed shows there even when the
beds' spread is wider than it."""
import csv
import io
import math
import sys
from collections import OrderedDict


def option(name):
    if name not in sys.argv:
        return None
    k = sys.argv.index(name)
    if k + 1 >= len(sys.argv):
        sys.exit(f"summarize.py: {name} needs a value")
    return sys.argv[k + 1]


law_filter, doc = option("--law"), option("--doc")
args = [a for a in sys.argv[1:] if not a.startswith("--") and a not in (law_filter, doc)]
path = args[0] if args else "bench/validation/results.csv"
out = io.StringIO() if doc else sys.stdout

drives = OrderedDict()
halves = OrderedDict()
with open(path) as f:
    for r in csv.DictReader(f):
        if r["status"] != "ok":
            continue
        law = r.get("law") or "1"
        if law_filter and law != law_filter:
            continue
        box = float(r["box_m"]) * (2 if r["variant"] == "half_box" else 1)
        key = (law, r["contact"], r["prep"], f"{box:g}", r["slope_deg"], r["rise_deg"])
        # The last ok row of a (variant, seed) wins: a rerun supersedes.
        drives.setdefault(key, OrderedDict()).setdefault(r["variant"], OrderedDict())[r["seed"]] = r
        if r["variant"] == "full":
            # A full run is also the half_box run of the box twice its size (same seed, box/2,
            # count/4: the same bed), used there when that box has full runs of its own.
            twice = (law, r["contact"], r["prep"], f"{2 * box:g}", r["slope_deg"], r["rise_deg"])
            halves.setdefault(twice, OrderedDict())[r["seed"]] = r


for key, rows in halves.items():
    if key in drives and "full" in drives[key]:
        hb = drives[key].setdefault("half_box", OrderedDict())
        for seed, r in rows.items():
            hb.setdefault(seed, r)


def mean_sd(v):
    if not v:
        return float("nan"), float("nan")
    m = sum(v) / len(v)
    s = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    return m, s


def provisional(n):
    """A verdict on fewer than the 5 seeds issue 15 asks for is said to be provisional."""
    return f"; provisional: {n} of the 5 seeds asked" if n < 5 else ""


def fmt(m, s, digits=2, sign=""):
    if math.isnan(m):
        return "-"
    return f"{m:{sign}.{digits}f}" + ("" if math.isnan(s) else f" +- {s:.{digits}f}")


order = ["full", "half_box", "tilt_reuse", "skip_fine", "short_prep", "active", "active_fine"]
for (law, contact, prep, box, slope, rise), variants in drives.items():
    print(f"\nlaw {law}, contact {contact}, {prep} bed, {box} x {box} m reference box, slope {slope} deg + {rise} deg rise\n", file=out)
    print("| variant | seeds | moved per seed (top layer) | resurfaced % per seed | resurfaced % mean +- sd | "
          "difference from full (mean +- sd over seeds) | verdict | wall s (mean) |", file=out)
    print("| --- | --- | --- | --- | --- | --- | --- | --- |", file=out)
    full = variants.get("full", {})
    full_pct = [float(r["resurfaced_pct"]) for r in full.values()]
    _, full_sd = mean_sd(full_pct)
    for v in sorted(variants, key=lambda x: order.index(x) if x in order else len(order)):
        rows = variants[v]
        seeds = list(rows)
        pct = [float(rows[s]["resurfaced_pct"]) for s in seeds]
        moved = " / ".join(f'{rows[s]["moved"]} ({rows[s]["counted"]})' for s in seeds)
        per = " / ".join(f"{p:.2f}" for p in pct)
        m, s = mean_sd(pct)
        # A run resumed from a checkpoint has no whole wall time (wall_s left empty): not counted.
        walls = [float(rows[x]["wall_s"]) for x in seeds if rows[x]["wall_s"]]
        wall = f"{sum(walls) / len(walls):.0f}" if walls else "-"
        if walls and len(walls) < len(seeds):
            wall += f" ({len(walls)} of {len(seeds)} seeds)"
        # Walls on more than one DEM thread (column threads; rows before it ran on one).
        threads = sorted({rows[x].get("threads") or "1" for x in seeds if rows[x]["wall_s"]})
        if walls and threads != ["1"]:
            wall += f" ({'/'.join(threads)} threads)"
        diff_txt, verdict = "-", "-"
        if v == "half_box" and len(seeds) >= 2 and len(full) >= 2 and not math.isnan(full_sd):
            # A half box of seed k is another pour than the full box of seed k: no pairs. The
            # difference of the means beside the full box's spread, and Welch's t.
            fm, _ = mean_sd(full_pct)
            se = math.sqrt(s * s / len(pct) + full_sd * full_sd / len(full_pct))
            welch = f"Welch t {(m - fm) / se:+.1f}" if se > 0 else "no spread"
            diff_txt = (f"{m - fm:+.2f} (means of {len(pct)} and {len(full_pct)} beds, unpaired; {welch}; "
                        f"sd {s:.2f} against {full_sd:.2f})")
            verdict = (("within" if abs(m - fm) <= full_sd else "outside") + f" the spread ({full_sd:.2f})" +
                       provisional(min(len(pct), len(full_pct))))
        elif v != "full":
            common = [x for x in seeds if x in full]
            d = [float(rows[x]["resurfaced_pct"]) - float(full[x]["resurfaced_pct"]) for x in common]
            if len(common) >= 2 and not math.isnan(full_sd):
                dm, ds = mean_sd(d)
                # The paired t statistic: whether the per-seed differences are consistent with 0
                # (|t| of a few or more: a systematic shift, even when inside the spread).
                if ds > 1e-9 * max(1.0, abs(dm)):
                    paired = f"paired t {dm / (ds / math.sqrt(len(common))):+.1f}"
                else:
                    paired = "the same on every seed"
                diff_txt = f"{fmt(dm, ds, sign='+')} ({len(common)} seeds, {paired})"
                inside = abs(dm) <= full_sd and all(abs(x) <= 2 * full_sd for x in d)
                verdict = ("within" if inside else "outside") + f" the spread ({full_sd:.2f})" + provisional(len(common))
            elif common:
                diff_txt = " / ".join(f"{x:+.2f}" for x in d) + f" ({len(common)} seed)"
                verdict = "too few seeds"
        else:
            few = [x for x in seeds if int(rows[x]["moved"]) < 10]
            if few:
                verdict = "moved < 10 on seed " + ", ".join(few)
        print(f"| {v} | {','.join(seeds)} | {moved} | {per} | {fmt(m, s)} | {diff_txt} | {verdict} | {wall} |", file=out)

if doc:
    law = law_filter or "N"
    start = f"<!-- validation table, law {law}: bench/validation/summarize.py --law {law} -->\n"
    end = f"\n<!-- end of the law-{law} validation table -->"
    text = open(doc).read()
    if start not in text or end not in text:
        sys.exit(f"summarize.py: {doc}: no markers '{start.strip()}' ... '{end.strip()}' to write between")
    i, j = text.index(start) + len(start), text.index(end)
    open(doc, "w").write(text[:i] + out.getvalue().strip() + text[j:])
    print(f"summarize.py: wrote the law-{law} table into {doc}")
