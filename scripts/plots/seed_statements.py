#!/usr/bin/env python3
"""The seed paper's resurfacing statements (Kim et al. 2023, as docs/design.md states them) set
beside a response-table run, point by point, each with our number, its interval and a verdict
by a rule written in the table (issue 16 item 3; docs/results-apophis.md).

    python3 scripts/plots/seed_statements.py RUN_DIR [--doc FILE | --out FILE]

RUN_DIR is the output folder of a study sweep (scenarios/apophis_2029_table.yaml): it holds
response/patches.csv (one row per DEM patch; for a run that named a committed table, the
table folder its summaries name), <case>/summary.json (one per orientation) and
orientations.csv (per-orientation class statistics). Cases named random_<k> are the seed's 30
random orientations. --doc writes the table into FILE between the lines
"<!-- seed statements: scripts/plots/seed_statements.py -->" and
"<!-- end of the seed statements -->" instead of printing it; --out writes it to FILE (the
study does, as RUN_DIR/seed_statements.md, after a sweep).

Intervals: a class's or the surface's expected fraction carries the study's 95 % bootstrap
interval (summary.json); a fraction of patches, the 95 % Wilson interval of a binomial count;
a mean over patches, mean +- 1.96 standard errors (n >= 2). A statement the data cannot decide
(too few patches, or an interval across the seed's value) says "undecided", never "agrees".
Standard library only.
"""
import csv
import glob
import json
import math
import os
import statistics
import sys

BEGIN = "<!-- seed statements: scripts/plots/seed_statements.py -->"
END = "<!-- end of the seed statements -->"
Z95 = 1.959964
PERIGEE_WINDOW_S = (-1800.0, 0.0)  # "the half hour before perigee"


def fail(msg):
    sys.exit(f"seed_statements: {msg}")


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_patches(path):
    if not os.path.isfile(path):
        fail(f"{path}: no such file (RUN_DIR must be a study run folder with response/patches.csv)")
    need = ["initial_slope_deg", "slope_variation_deg", "moved_count", "resurfaced_pct",
            "first_motion_s", "most_moving_s"]
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if rows and any(c not in rows[0] for c in need):
        fail(f"{path}: header must hold the columns {', '.join(need)}")
    return [{k: number(r[k]) for k in need} for r in rows]


def read_summaries(run):
    out = {}
    for path in sorted(glob.glob(os.path.join(run, "*", "summary.json"))):
        case = os.path.basename(os.path.dirname(path))
        try:
            with open(path) as f:
                out[case] = json.load(f)
        except json.JSONDecodeError as e:
            fail(f"{path}: not JSON ({e})")
    if not out:
        fail(f"{run}: no <case>/summary.json (run the study sweep first)")
    return out


def read_orientations(path):
    if not os.path.isfile(path):
        return {}
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out.setdefault(r["orientation"], {})[r["class"]] = number(r["frac_ge3"])
    return out


def wilson(k, n):
    if n == 0:
        return math.nan, math.nan
    p = k / n
    d = 1 + Z95 ** 2 / n
    c = (p + Z95 ** 2 / (2 * n)) / d
    h = Z95 * math.sqrt(p * (1 - p) / n + Z95 ** 2 / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def mean_ci(v):
    if len(v) < 2:
        m = v[0] if v else math.nan
        return m, math.nan, math.nan
    m = statistics.fmean(v)
    se = statistics.stdev(v) / math.sqrt(len(v))
    return m, m - Z95 * se, m + Z95 * se


def pct(x, digits=2):
    return "-" if math.isnan(x) else f"{x:.{digits}f} %"


def interval(lo, hi, digits=2, scale=1.0):
    if math.isnan(lo) or math.isnan(hi):
        return "no interval"
    return f"[{scale * lo:.{digits}f}, {scale * hi:.{digits}f}] %"


def unmeasured(summary, cls):
    """Share of a class's area whose slope rows hold no patch (set to 0 by the empty-bin rule,
    summary.json frac_area_zero_filled): none in a finished table, most in an interim one."""
    return summary.get("classes", {}).get(cls, {}).get("frac_area_zero_filled") or 0.0


def unmeasured_note(share, what):
    return (f"undecided: {100 * share:.0f} % of {what} lies in slope rows without a patch (0 by the empty-bin "
            f"rule, not measured), which can only lower ours")


def global_fraction(summaries):
    named = []
    for case in ("x", "y", "z"):
        if case in summaries:
            s = summaries[case]
            lo, hi = s.get("global_expected_resurfacing_pct_95", [math.nan, math.nan])
            named.append(f"{case} {pct(s['global_expected_resurfacing_pct'])} {interval(lo, hi)}")
    vals = sorted(s["global_expected_resurfacing_pct"] for s in summaries.values())
    bounds = [s.get("global_expected_resurfacing_pct_95", [math.nan, math.nan]) for s in summaries.values()]
    # One orientation without an interval leaves the span unknown (min/max would skip NaN by luck of order).
    known = all(not math.isnan(b[0]) and not math.isnan(b[1]) for b in bounds)
    lo, hi = (min(b[0] for b in bounds), max(b[1] for b in bounds)) if known else (math.nan, math.nan)
    median = statistics.median(vals)
    ours = (f"{'; '.join(named)}; over the {len(vals)} orientations median {pct(median)}, "
            f"range {pct(vals[0])} .. {pct(vals[-1])}, "
            + (f"95 % intervals within {interval(lo, hi)}" if known else "not every orientation has a 95 % interval"))
    gap = max((s.get("frac_area_zero_filled") or 0.0 for s in summaries.values()), default=0.0)
    if math.isnan(lo):
        verdict = "undecided: no interval"
    elif gap > 0 and not lo > 1.0:  # zeros where nothing was measured can only pull ours down
        verdict = unmeasured_note(gap, "the surface (the largest share over the orientations)")
    elif lo <= 1.0 <= hi:
        verdict = "agrees: 1 % lies inside the orientations' 95 % intervals"
    else:
        verdict = (f"disagrees: ours is {'lower' if hi < 1.0 else 'higher'}, the median about "
                   f"{median:.2g} times the seed's 1 %")
    return ("about 1 % of the whole surface resurfaced", ours, verdict,
            "rule: agrees when 1 % lies inside the span of the orientations' 95 % intervals")


def timing(patches):
    out = []
    for key, what in (("most_moving_s", "most grains moving"), ("first_motion_s", "first grain moved")):
        t = [p[key] for p in patches if p["moved_count"] > 0 and not math.isnan(p[key])]
        k = sum(PERIGEE_WINDOW_S[0] <= x <= PERIGEE_WINDOW_S[1] for x in t)
        lo, hi = wilson(k, len(t))
        share = k / len(t) if t else math.nan
        out.append((what, len(t), share, lo, hi))
    what, n, share, lo, hi = out[0]
    ours = "; ".join(f"{w}: {'-' if math.isnan(s) else f'{100 * s:.1f}'} % in the half hour before perigee, "
                     f"Wilson {interval(l, h, 1, 100)} ({c} patches that moved)" for w, c, s, l, h in out)
    if n < 5:
        verdict = f"undecided: {n} patches moved grains (5 needed)"
    elif lo > 0.5:
        verdict = "agrees: more than half, at 95 %"
    elif hi < 0.5:
        verdict = "disagrees: fewer than half, at 95 %"
    else:
        verdict = "undecided: the interval spans one half"
    return ("grain motion mostly in the half hour before perigee", ours, verdict,
            "rule: 'mostly' = more than half of the patches that moved have their time of most grains "
            "moving in [-30, 0] min, judged on the Wilson interval")


def high_slopes(summaries, patches):
    with_high = {c: s["classes"]["high"] for c, s in summaries.items()
                 if s.get("classes", {}).get("high", {}).get("facets", 0) > 0}
    positive = [c for c, h in with_high.items() if h.get("mean_pct_95", [0, 0])[0] > 0]
    steep = [p for p in patches if p["initial_slope_deg"] > 30]
    moved = sum(p["moved_count"] > 0 for p in steep)
    means = sorted(h["mean_pct"] for h in with_high.values())
    ours = (f"high class (> 30 deg) mean > 0 at 95 % in {len(positive)} of {len(with_high)} orientations "
            f"with such facets (class means {pct(means[0]) if means else '-'} .. {pct(means[-1]) if means else '-'}); "
            f"{moved} of {len(steep)} table patches above 30 deg moved grains")
    gap = max((unmeasured(summaries[c], "high") for c in with_high), default=0.0)
    if not with_high:
        verdict = "undecided: no facet above 30 deg"
    elif len(positive) == len(with_high):
        verdict = "agrees: every orientation"
    elif gap > 0:
        verdict = unmeasured_note(gap, "the high class's area (the largest share over the orientations)")
    else:
        missing = len(with_high) - len(positive)
        verdict = f"disagrees: {missing} orientation{'' if missing == 1 else 's'} without"
    return ("slopes above 30 deg resurface whatever the orientation", ours, verdict,
            "rule: the high class's 95 % interval lies above 0 in every orientation")


def mid_slopes(patches):
    mid = [p for p in patches if 15 <= p["initial_slope_deg"] <= 30]
    rise = [p["resurfaced_pct"] for p in mid if p["slope_variation_deg"] > 0.5]
    rest = [p["resurfaced_pct"] for p in mid if p["slope_variation_deg"] <= 0.5]
    m1, l1, h1 = mean_ci(rise)
    m0, l0, h0 = mean_ci(rest)
    ours = (f"15-30 deg rising > 0.5 deg: {pct(m1)} {interval(l1, h1)} ({len(rise)} patches); "
            f"rising <= 0.5 deg or falling: {pct(m0)} {interval(l0, h0)} ({len(rest)} patches)")
    if len(rise) < 2 or len(rest) < 2:
        verdict = "undecided: fewer than 2 patches in a group"
    elif l1 > 0 and l1 > h0:
        verdict = "agrees: the rising group resurfaces, above the others at 95 %"
    elif h1 <= 0 or h1 < l0:
        verdict = "disagrees: the rising group does not resurface more"
    else:
        verdict = "undecided: the intervals overlap"
    return ("mid slopes (15-30 deg) resurface where the slope rises by more than 0.5 deg", ours, verdict,
            "rule: the rising group's 95 % interval lies above 0 and above the other group's")


def negative(patches):
    neg = [p for p in patches if p["slope_variation_deg"] < 0 and p["initial_slope_deg"] >= 15]
    pos = [p for p in patches if p["slope_variation_deg"] > 0 and p["initial_slope_deg"] >= 15]
    mn, ln, hn = mean_ci([p["resurfaced_pct"] for p in neg])
    mp, lp, hp = mean_ci([p["resurfaced_pct"] for p in pos])
    moved = sum(p["moved_count"] > 0 for p in neg)
    ours = (f"slopes >= 15 deg, falling: {pct(mn)} {interval(ln, hn)} ({len(neg)} patches, {moved} moved grains); "
            f"rising: {pct(mp)} {interval(lp, hp)} ({len(pos)} patches)")
    if len(neg) < 2 or len(pos) < 2:
        verdict = "undecided: fewer than 2 patches in a group"
    elif hn < lp:
        verdict = "agrees: falling slopes resurface less than rising ones at 95 %"
    elif ln > hp:
        verdict = "disagrees: falling slopes resurface more"
    else:
        verdict = "undecided: the intervals overlap"
    return ("negative slope variations are stable", ours, verdict,
            "rule: on slopes >= 15 deg the falling patches' 95 % interval lies below the rising ones'")


def class_share(orient, summaries, cls, seed_lo, seed_hi, statement):
    shares = sorted(100 * v[cls] for c, v in orient.items() if c.startswith("random_") and cls in v
                    and not math.isnan(v[cls]))
    if not shares:
        return (statement, "no random_<k> orientation in orientations.csv", "undecided: no data", "")
    gap = max((unmeasured(s, cls) for c, s in summaries.items() if c.startswith("random_")), default=0.0)
    median = statistics.median(shares)
    ours = (f"over {len(shares)} random orientations: median {median:.1f} %, range {shares[0]:.1f} .. "
            f"{shares[-1]:.1f} % of the class's facets at >= 3 %")
    if gap > 0 and not shares[0] > seed_hi:  # unmeasured zeros can only lower the shares
        verdict = unmeasured_note(gap, f"the {cls} class's area (the largest share over the orientations)")
    elif shares[-1] < seed_lo:
        verdict = f"disagrees: lower (at most {shares[-1]:.1f} %)"
    elif shares[0] > seed_hi:
        verdict = f"disagrees: higher (at least {shares[0]:.1f} %)"
    else:
        verdict = "agrees: the ranges overlap"
    rng = f"{seed_lo:g} %" if seed_lo == seed_hi else f"{seed_lo:g}-{seed_hi:g} %"
    return (statement, ours, verdict, f"rule: agrees when our range over the orientations meets {rng}")


def table_folder(run, summaries):
    """The response table the run mapped: its own response/, or the one a scenario named
    (study.resurfacing response_table; every summary.json gives its folder)."""
    own = os.path.join(run, "response")
    if os.path.isfile(os.path.join(own, "patches.csv")):
        return own
    folders = {s.get("response_table", {}).get("folder") for s in summaries.values()} - {None}
    if len(folders) == 1:
        return folders.pop()
    fail(f"{run}: no response/patches.csv and the summaries name {len(folders)} table folders, not one")


def table(run):
    if not os.path.isdir(run):
        fail(f"{run}: no such folder (RUN_DIR must be a study run folder)")
    summaries = read_summaries(run)
    folder = table_folder(run, summaries)
    patches = read_patches(os.path.join(folder, "patches.csv"))
    orient = read_orientations(os.path.join(run, "orientations.csv"))
    rows = [global_fraction(summaries), timing(patches), high_slopes(summaries, patches), mid_slopes(patches),
            negative(patches),
            class_share(orient, summaries, "high", 32, 80, "32-80 % of high-slope facets at >= 3 % over 30 orientations"),
            class_share(orient, summaries, "mid", 10, 10, "about 10 % of mid-slope facets at >= 3 % over 30 orientations")]
    moved = sum(p["moved_count"] > 0 for p in patches)
    named = "" if folder == os.path.join(run, "response") else f" (the table of `{folder}`)"
    lines = [f"From `{run}`{named}: {len(patches)} patches ({moved} moved grains), "
             f"{len(summaries)} orientations. Command: `python3 scripts/plots/seed_statements.py {run}`.",
             "", "| seed statement | tidesurf | verdict | how judged |", "| --- | --- | --- | --- |"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    response = os.path.join(folder, "response.json")
    interim = os.path.isfile(response) and json.load(open(response)).get("interim", False)
    if interim:  # finished_only: a view of a table still being computed
        # How many facets lack a measured bin (a neighbour's mean or 0), from the summaries (the worst orientation).
        unmeasured = max((100.0 * (s.get("facets_from_neighbour_bin", 0) + s.get("facets_zero_filled", 0)) /
                          max(1, s.get("facets", 1)) for s in summaries.values()), default=0.0)
        lines[0] += (f" **An interim table** (finished_only: the pilot's finished patches only; up to {unmeasured:.0f} % of "
                     "the facets take a neighbouring bin's mean or 0): the verdicts below follow the rules, but are not "
                     "results.")
    return "\n".join(lines) + "\n"


def option(argv, name):
    if name not in argv:
        return None
    k = argv.index(name)
    if k + 1 >= len(argv):
        fail(f"{name} needs a file")
    return argv[k + 1]


def main(argv):
    doc, out = option(argv, "--doc"), option(argv, "--out")
    args = [a for a in argv if not a.startswith("--") and a not in (doc, out)]
    if len(args) != 1 or (doc and out):
        fail("usage: seed_statements.py RUN_DIR [--doc FILE | --out FILE]")
    text = table(args[0])
    if out:
        with open(out, "w") as f:
            f.write(text)
        return
    if doc is None:
        sys.stdout.write(text)
        return
    body = open(doc).read()
    if BEGIN not in body or END not in body:
        fail(f"{doc}: needs the lines '{BEGIN}' and '{END}' to write between")
    head, rest = body.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    with open(doc, "w") as f:
        f.write(head + BEGIN + "\n" + text + END + tail)


if __name__ == "__main__":
    main(sys.argv[1:])
