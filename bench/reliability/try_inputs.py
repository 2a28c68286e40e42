#!/usr/bin/env python3
"""Runs a catalogue of bad inputs and faults against the built `tidesurf` and tabulates outcomes.

Issue 18 asks for "the count of inputs tried against the final binary, by outcome". Each case
below is what a new user (or a broken disk) could hand the binary: scenario YAML, `--set`
overrides, meshes, ephemeris tables, tapes, sweeps, output names and folders, command lines,
physically impossible or doubtful encounters. Each runs in a fresh folder, with a time limit
and a 4 GiB address-space limit, and is classified:

  exit 0                         ran (or validated) and succeeded
  exit 0 + warning               succeeded, printed a "warning:" line
  exit 2, file:line + key        bad input, message names file:line and key
  exit 2, file:line              bad input, message names file:line; no key applies (the whole
                                 document: not a map, malformed YAML, too deep, too large)
  exit 2, key named              bad input from the command line / --set, message names the key
                                 (and "--set" or "command line" as its place: it has no line)
  exit 2, other                  bad input, message names neither a line nor a key
  exit 1                         failure while running
  crash                          killed by a signal (SIGSEGV, SIGABRT, ...)
  timeout                        still running at the time limit (killed)

Each case also states what it should give (0, warn, 2 or 1); the table counts the cases whose
outcome differs from that. The corpus files of tests/fuzz/corpus (meshes, tables, tapes, the
scenario seeds) are reused as cases.

usage: bench/reliability/try_inputs.py [--binary build/release/tidesurf] [--timeout 60]
                                       [--out bench/reliability/results.md] [--only SUBSTRING]
"""

import argparse
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import fcntl

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")

# ---- the scenarios the cases start from --------------------------------------------------------

TRAJ = ("time: {start: -1 h, stop: 1 h, sync: 600 s}\n"
        "components:\n"
        "  earth: {type: ephemeris.hyperbola}\n"
        "  out: {type: output.csv, file: out.csv, channels: [earth.distance]}\n")

BOX = ("v -2 -1.5 -1\nv 2 -1.5 -1\nv 2 1.5 -1\nv -2 1.5 -1\nv -2 -1.5 1\nv 2 -1.5 1\nv 2 1.5 1\nv -2 1.5 1\n"
       "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n"
       "f 4 1 5\nf 4 5 8\n")  # three different moments: Earth's torque acts

CUBE = ("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n"
        "f 4 1 5\nf 4 5 8\n")


def body(shape="cube.obj", extra=""):
    return ("time: {start: 0 s, stop: 0 s}\ncomponents:\n"
            "  shape: {type: body.shape, file: " + shape + ", unit: 1 m, density: 2000 kg/m^3" + extra + "}\n"
            "  gravity: {type: gravity.polyhedron}\n"
            "  spin: {type: spin.uniform, period: 1e6 h}\n"
            "  surface: {type: surface.acceleration}\n"
            "  table: {type: output.facets_csv}\n")


def dynamics(spin="type: spin.cvode, orientation.earth_axis: x", earth="type: ephemeris.hyperbola",
             window="start: -1 h, stop: 1 h, sync: 60 s"):
    return ("time: {" + window + "}\ncomponents:\n"
            "  shape: {type: body.shape, file: box.obj, unit: 100 m, density: 2000 kg/m^3}\n"
            "  gravity: {type: gravity.polyhedron}\n"
            "  spin: {" + spin + "}\n"
            "  earth: {" + earth + "}\n"
            "  surface: {type: surface.acceleration}\n"
            "  table: {type: output.facets_csv}\n")


def table_scn(file, extra=""):
    return ("time: {start: -1 h, stop: 1 h, sync: 600 s}\ncomponents:\n"
            "  earth: {type: ephemeris.table, file: " + file + extra + "}\n"
            "  out: {type: output.csv, file: out.csv, channels: [earth.distance]}\n")


def trajectory_table(scale=1.0, rows=13, step_s=600.0):
    """Earth on a straight line past the asteroid, 38,000 km at closest (CSV, km and km/s)."""
    lines = ["t_s,x_km,y_km,z_km,vx_kmps,vy_kmps,vz_kmps"]
    for k in range(rows):
        t = (k - rows // 2) * step_s
        lines.append("%g,%.6f,%.6f,0,0,%.6f,0" % (t, 38000.0 * scale, 7.4 * t * scale, 7.4 * scale))
    return "\n".join(lines) + "\n"


def cases():
    c = []

    def add(cls, what, expect, args, files=None, **kw):
        c.append(dict(cls=cls, what=what, expect=expect, args=args, files=files or {}, **kw))

    # -- YAML: structure, limits, duplicates --------------------------------------------------
    y = "yaml"
    add(y, "the base trajectory scenario (control)", "0", "run s.yaml --out out", {"s.yaml": TRAJ})
    add(y, "empty file", "2", "run s.yaml --out out", {"s.yaml": ""})
    add(y, "a list, not a map", "2", "run s.yaml --out out", {"s.yaml": "- a\n- b\n"})
    add(y, "a scalar, not a map", "2", "validate s.yaml", {"s.yaml": "hello\n"})
    add(y, "tab indentation", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("  earth", "\tearth")})
    add(y, "unclosed flow map", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("600 s}", "600 s")})
    add(y, "duplicate key v_inf", "2", "validate s.yaml",
        {"s.yaml": TRAJ.replace("ephemeris.hyperbola}", "ephemeris.hyperbola, v_inf: 5 km/s, v_inf: 6 km/s}")})
    add(y, "second time: block", "2", "validate s.yaml", {"s.yaml": TRAJ + "time: {start: 0 s, stop: 1 h}\n"})
    add(y, "10,000-level nesting", "2", "validate s.yaml", {"s.yaml": TRAJ + "x: " + "[" * 10000 + "]" * 10000 + "\n"})
    add(y, "5 MiB file", "2", "validate s.yaml", {"s.yaml": TRAJ + "# " + "x" * (5 << 20) + "\n"})
    add(y, "self-referencing alias in the file", "2", "validate s.yaml", {"s.yaml": TRAJ + "x: &a [*a]\n"})
    laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        "%s: &%s [*%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s, *%s]\n" % ((chr(98 + i),) * 2 + (chr(97 + i),) * 10)
        for i in range(8))
    add(y, "billion laughs in the file", "2", "validate s.yaml", {"s.yaml": TRAJ + "bomb:\n" + "".join("  " + l for l in laughs.splitlines(True))})
    add(y, "unknown top-level key", "2", "validate s.yaml", {"s.yaml": TRAJ + "tme: {start: 0 s}\n"})
    add(y, "unknown component type", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("ephemeris.hyperbola", "ephemeris.hyperbol")})
    add(y, "misspelt parameter", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("ephemeris.hyperbola}", "ephemeris.hyperbola, vinf: 5 km/s}")})
    add(y, "component without type", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("{type: ephemeris.hyperbola}", "{v_inf: 5 km/s}")})
    add(y, "components is a list", "2", "validate s.yaml", {"s.yaml": "time: {start: 0 s, stop: 1 h}\ncomponents: [a, b]\n"})
    add(y, "no components", "2", "validate s.yaml", {"s.yaml": "time: {start: 0 s, stop: 1 h}\n"})
    add(y, "no time block (the default window)", "0", "validate s.yaml", {"s.yaml": TRAJ.split("\n", 1)[1]})
    add(y, "binary garbage", "2", "validate s.yaml", {"s.yaml": bytes(range(256)) * 4})
    add(y, "NUL bytes in a value", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("600 s", "600\0 s")})
    add(y, "UTF-8 BOM at the start (valid YAML)", "0", "validate s.yaml", {"s.yaml": "\ufeff" + TRAJ})
    add(y, "a 1 MB single line value", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("600 s", "6" * 1000000 + " s")})
    add(y, "channel that nobody produces", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("[earth.distance]", "[earth.nothing]")})
    add(y, "unit of the wrong dimension (sync: 600 kg)", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("600 s", "600 kg")})
    add(y, "number without unit", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("600 s", "600")})
    add(y, "scenario file is a folder", "2", "validate folder.yaml", {"folder.yaml/x": ""})
    add(y, "scenario file missing", "2", "validate missing.yaml")
    for f in sorted(os.listdir(os.path.join(CORPUS, "scenario"))):
        text = open(os.path.join(CORPUS, "scenario", f), "rb").read()
        sets, body_lines = [], []
        for line in text.split(b"\n"):
            if line.startswith(b"--set ") and not body_lines:
                # A command line cannot carry a NUL byte (the harness's --set lines can): dropped.
                sets.append(line[6:].decode("utf-8", "replace").replace("\x00", ""))
            else:
                body_lines.append(line)
        args = "validate s.yaml" + "".join(" --set " + shq(s) for s in sets)
        expect = "0" if f in ("small.yaml", "trajectory.yaml", "table_graph.yaml", "sweep_range.yaml") else "2"
        add("fuzz corpus", "tests/fuzz/corpus/scenario/" + f, expect, args, {"s.yaml": b"\n".join(body_lines)})

    # -- --set overrides ------------------------------------------------------------------------
    o = "--set"
    base = {"s.yaml": TRAJ}
    for value, expect, what in [
        ("'time.sync=300 s'", "0", "a good override (control)"),
        ("'components.earth.v_inf=&a [*a]'", "2", "self-referencing alias"),
        ("components.earth.v_inf=" + shq("&a [x,x,x,x,x,x,x,x,x,x]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b]\nd: [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c]"), "2", "alias bomb"),
        ("'components.earth.v_inf=5 kg'", "2", "wrong dimension"),
        ("'components.earth.v_inf=abc'", "2", "not a number"),
        ("'components.earth.v_inf='", "2", "empty value"),
        ("'components.earth.v_inf=nan km/s'", "2", "NaN"),
        ("'components.earth.v_inf=inf km/s'", "2", "infinite"),
        ("'components.earth.v_inf=1e400 km/s'", "2", "overflowing number"),
        ("'components.out.channels.x=1'", "2", "a key below a list (fuzz 12-21)"),
        ("'components.earth.type.a.b=1'", "2", "a key below a scalar (fuzz 12-21)"),
        ("components.earth.nokey=1", "2", "unknown key"),
        ("components.nothing.type=x", "2", "unknown component"),
        ("components.earth.v_inf.x=1", "2", "key below a scalar"),
        ("components.earth", "2", "no '='"),
        ("=1", "2", "empty key"),
        ("'time.sync=0 s'", "2", "zero sync"),
        ("'time.sync=-60 s'", "2", "negative sync"),
        ("'time.stop=-2 h'", "2", "stop before start"),
        ("'time.stop=1e18 h'", "2", "step count overflow"),
        ("'time.sync=1e-9 s'", "2", "1e-9 s sync (24,000 h of run)"),
        ("run.threads=100000", "2", "100,000 threads"),
        ("run.threads=-1", "2", "negative threads"),
        ("run.threads=1.5", "2", "fractional threads"),
        ("run.max_steps=0", "2", "max_steps 0"),
        ("'time.epoch=2029-13-45T99:00:00 TDB'", "2", "impossible epoch"),
        ("'time.epoch=yesterday'", "2", "unparsable epoch"),
        ("components.earth.v_inf=" + shq("x" * 70000), "2", "70 kB value"),
        ("'components.earth.inclination=400 deg'", "2", "inclination out of range"),
        ("'components.out.channels=[]'", "2", "no channels"),
        ("'components.out.channels=earth.distance'", "0", "one channel, not a list (taken as a list of one)"),
    ]:
        add(o, what, expect, "run s.yaml --out out --set " + value, base)

    # -- physical sanity --------------------------------------------------------------------------
    p = "physics"
    for value, expect, what in [
        ("'components.earth.perigee_radius=1 km'", "2", "perigee 1 km (inside the Earth)"),
        ("'components.earth.perigee_radius=6378.137 km'", "2", "perigee at the Earth's surface"),
        ("'components.earth.perigee_radius=-5 km'", "2", "negative perigee"),
        ("'components.earth.v_inf=400000 km/s'", "2", "v_inf above the speed of light"),
        ("'components.earth.v_inf=299792.458 km/s'", "2", "v_inf at the speed of light"),
        ("'components.earth.v_inf=-1 km/s'", "2", "negative v_inf"),
        ("'components.earth.gm=0 km^3/s^2'", "2", "zero GM"),
        ("'components.earth.gm=-1 km^3/s^2'", "2", "negative GM"),
        ("'components.earth.planet_radius=0 km'", "2", "zero planet radius"),
    ]:
        add(p, what, expect, "run s.yaml --out out --set " + value, base)
    dyn = {"box.obj": BOX}
    add(p, "box flyby at the Apophis perigee (control)", "0", "run s.yaml --out out", dict(dyn, **{"s.yaml": dynamics()}))
    add(p, "perigee 15,000 km: inside the Roche limit", "warn", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(earth="type: ephemeris.hyperbola, perigee_radius: 15000 km")}))
    add(p, "perigee 7,000 km: lofting and Roche", "warn", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(earth="type: ephemeris.hyperbola, perigee_radius: 7000 km")}))
    add(p, "spin.rk4 step 120 s (coarse against the encounter)", "warn", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.rk4, step: 120 s, orientation.earth_axis: x",
                                          window="start: -1 h, stop: 1 h, sync: 120 s")}))
    add(p, "spin.rk4 step 0 s", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.rk4, step: 0 s")}))
    add(p, "spin period 0 h", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, spin.period: 0 h")}))
    add(p, "spin period 60 s (the box spins apart)", "warn", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, spin.period: 60 s")}))
    add(p, "rtol 1e-6 stalls in 2 Newton iterations; the run misses 1e-10 rad", "1", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, rtol: 1e-6, orientation.earth_axis: x, shooting.max_iterations: 2")}))
    add(p, "orientation.time 0.5 h after perigee (not perigee)", "warn", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, orientation.earth_axis: x, orientation.time: 0.5 h")}))
    add(p, "quaternion of norm 2", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, orientation.quaternion: [2, 0, 0, 0]")}))
    add(p, "target attitude before the window", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics(spin="type: spin.cvode, orientation.earth_axis: x, orientation.time: -2 h")}))
    add(p, "density 0", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics().replace("density: 2000", "density: 0")}))
    add(p, "negative density", "2", "run s.yaml --out out",
        dict(dyn, **{"s.yaml": dynamics().replace("density: 2000", "density: -2000")}))
    add(p, "table in m read as km (Earth 38 km away: inside it)", "2", "run s.yaml --out out",
        {"t.csv": trajectory_table(1e-3), "s.yaml": table_scn("t.csv")})

    # -- meshes -------------------------------------------------------------------------------
    m = "mesh"
    add(m, "cube (control)", "0", "run s.yaml --out out", {"cube.obj": CUBE, "s.yaml": body()})
    for f in sorted(os.listdir(os.path.join(CORPUS, "mesh"))):
        data = open(os.path.join(CORPUS, "mesh", f), "rb").read()
        expect = "0" if f in ("cube_ok.obj", "cube_slashes.obj", "cube_counts.txt", "cube_0based_crlf.tab") else "2"
        add("fuzz corpus", "tests/fuzz/corpus/mesh/" + f, expect, "run s.yaml --out out",
            {f: data, "s.yaml": body(f)})
    add(m, "shape file is a folder", "2", "run s.yaml --out out", {"d.obj/x": "", "s.yaml": body("d.obj")})
    add(m, "shape file missing", "2", "validate s.yaml", {"s.yaml": body("none.obj")})
    add(m, "empty shape file", "2", "run s.yaml --out out", {"e.obj": "", "s.yaml": body("e.obj")})
    two = CUBE + "".join("v %d %d %d\n" % (x + 5, y, z) for x, y, z in
                         [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)])
    two += "".join("f %d %d %d\n" % tuple(int(i) + 8 for i in l.split()[1:]) for l in CUBE.splitlines() if l.startswith("f"))
    add(m, "two disjoint cubes", "2", "run s.yaml --out out", {"two.obj": two, "s.yaml": body("two.obj")})
    add(m, "two disjoint cubes, allow_pieces", "0", "run s.yaml --out out",
        {"two.obj": two, "s.yaml": body("two.obj", ", allow_pieces: true")})
    add(m, "unit 0 m", "2", "validate s.yaml", {"cube.obj": CUBE, "s.yaml": body().replace("unit: 1 m", "unit: 0 m")})
    add(m, "a 1e300 coordinate", "2", "run s.yaml --out out",
        {"big.obj": CUBE.replace("v 1 1 1", "v 1e300 1 1"), "s.yaml": body("big.obj")})

    # -- ephemeris tables -----------------------------------------------------------------------
    t = "table"
    add(t, "straight-line CSV table (control)", "0", "run s.yaml --out out", {"t.csv": trajectory_table(), "s.yaml": table_scn("t.csv")})
    for f in sorted(os.listdir(os.path.join(CORPUS, "table"))):
        data = open(os.path.join(CORPUS, "table", f), "rb").read()
        expect = {"horizons_full.txt": "0"}.get(f, "2")
        add("fuzz corpus", "tests/fuzz/corpus/table/" + f, expect, "run s.yaml --out out", {f: data, "s.yaml": table_scn(f)})
    add(t, "table missing", "2", "validate s.yaml", {"s.yaml": table_scn("none.csv")})
    add(t, "table is a folder", "2", "run s.yaml --out out", {"d.csv/x": "", "s.yaml": table_scn("d.csv")})
    add(t, "table shorter than the window", "1", "run s.yaml --out out",
        {"t.csv": trajectory_table(rows=5), "s.yaml": table_scn("t.csv")})
    add(t, "table with a NaN row", "2", "run s.yaml --out out",
        {"t.csv": trajectory_table().replace("38000.000000", "nan", 1), "s.yaml": table_scn("t.csv")})
    add(t, "table with repeated times", "2", "run s.yaml --out out",
        {"t.csv": trajectory_table().replace("-3000,", "-3600,"), "s.yaml": table_scn("t.csv")})
    add(t, "table header without units", "2", "run s.yaml --out out",
        {"t.csv": "t,x,y,z,vx,vy,vz\n0,1,2,3,4,5,6\n", "s.yaml": table_scn("t.csv")})
    add(t, "unknown units choice", "2", "validate s.yaml", {"t.csv": trajectory_table(), "s.yaml": table_scn("t.csv", ", units: furlongs")})

    # -- tapes (dem.patch reads them before building anything) -----------------------------------
    for f in sorted(os.listdir(os.path.join(CORPUS, "tape"))):
        if f == "seed_small.bin":
            continue  # a valid tape: a real patch would run for minutes
        data = open(os.path.join(CORPUS, "tape", f), "rb").read()
        add("fuzz corpus", "tests/fuzz/corpus/tape/" + f + " as dem.patch tape", "2", "run s.yaml --out out",
            {f: data, "s.yaml": "time: {start: 0 s, stop: 0 s}\ncomponents:\n  patch: {type: dem.patch, tape: " + f +
             ", facet: 0, particles: 50, box: 1 m}\n"})

    # -- sweeps ---------------------------------------------------------------------------------
    s = "sweep"
    def sweep(block):
        return TRAJ + "sweep:\n" + block
    add(s, "two good cases (control)", "0", "run s.yaml --out out", {"s.yaml": sweep("  cases:\n    a: {time.sync: 600 s}\n    b: {time.sync: 300 s}\n")})
    add(s, "a bad case (unknown key), validate", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    a: {time.sync: 600 s}\n    b: {components.earth.nokey: 1}\n")})
    add(s, "a bad case (unit), run", "2", "run s.yaml --out out", {"s.yaml": sweep("  cases:\n    a: {time.sync: 600 kg}\n")})
    add(s, "self alias in a case", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    a: &a {x: *a}\n")})
    add(s, "alias bomb in a case", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    a: {components.earth.v_inf: [" + ",".join(["*z"] * 10) + "]}\n").replace("sweep:", "z: &z [" + ",".join(["q"] * 10) + "]\nsweep:")})
    add(s, "sweep is a list", "2", "validate s.yaml", {"s.yaml": sweep("  - a\n")})
    add(s, "no cases", "2", "validate s.yaml", {"s.yaml": sweep("  cases: {}\n")})
    add(s, "duplicate case names", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    a: {time.sync: 600 s}\n    a: {time.sync: 300 s}\n")})
    add(s, "case name ../x (a hidden folder before)", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    ../x: {time.sync: 600 s}\n")})
    add(s, "case with a 10 MB stop", "2", "validate s.yaml", {"s.yaml": sweep("  cases:\n    a: {time.stop: 1e18 h}\n")})
    add(s, "range count not a number (fuzz 12-21)", "2", "validate s.yaml", {"s.yaml": sweep("  key: run.threads\n  range: {from: 0, count: sweep3}\n")})
    add(s, "range from at LONG_MAX", "2", "validate s.yaml", {"s.yaml": sweep("  key: run.threads\n  range: {from: 9223372036854775807, count: 3}\n")})
    add(s, "sweep key a list", "2", "validate s.yaml", {"s.yaml": sweep("  key: [run.threads]\n  values: [1, 2]\n")})

    # -- outputs and run folders ----------------------------------------------------------------
    w = "outputs"
    add(w, "output named manifest.json", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("out.csv", "manifest.json")})
    add(w, "output ../../x.csv", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("out.csv", "../../x.csv")})
    add(w, "output /tmp/x.csv (absolute)", "2", "validate s.yaml", {"s.yaml": TRAJ.replace("out.csv", "/tmp/tidesurf_try_abs.csv")})
    add(w, "two outputs, one file", "2", "validate s.yaml",
        {"s.yaml": TRAJ + "  out2: {type: output.csv, file: out.csv, channels: [earth.position]}\n"})
    add(w, "scenario.name=../../x", "2", "run s.yaml --set scenario.name=../../x", base)
    add(w, "--out is a file", "1", "run s.yaml --out afile", dict(base, afile="x"))
    add(w, "--out under /proc", "1", "run s.yaml --out /proc/tidesurf_try", base)
    add(w, "every write to /dev/full", "1", "run s.yaml --out out", dict(base, **{"out/out.csv.tmp": "@symlink:/dev/full"}))
    add(w, "16 kB file size limit", "1", "@ulimit16 run s.yaml --out out",
        {"s.yaml": TRAJ.replace("600 s}", "1 s}")})
    add(w, "folder locked by a live process", "1", "run s.yaml --out out", base, hold_lock="out/.lock")
    add(w, "stale lock of a dead process", "0", "run s.yaml --out out", dict(base, **{"out/.lock": "pid 2147480000\n"}))

    # -- command line ---------------------------------------------------------------------------
    k = "cli"
    for args, expect, what in [
        ("", "2", "no command"),
        ("frobnicate", "2", "unknown command"),
        ("runn s.yaml", "2", "misspelt command"),
        ("run", "2", "run without a scenario"),
        ("run s.yaml s.yaml", "2", "two scenarios"),
        ("run s.yaml --outt x", "2", "unknown option"),
        ("run s.yaml --out", "2", "--out without a value"),
        ("validate s.yaml --ranks 0", "2", "--ranks 0"),
        ("validate s.yaml --ranks abc", "2", "--ranks abc"),
        ("describe no.such.type", "2", "describe an unknown type"),
        ("version", "0", "version (control)"),
    ]:
        add(k, what, expect, args, base)
    field = {"cube.obj": CUBE, "b.yaml": body(), "bad.csv": "x_m,y_m,z_m\na,b,c\n", "good.csv": "x_m,y_m,z_m\n5,0,0\n"}
    for args, expect, what in [
        ("field b.yaml --points good.csv --out f.csv", "0", "field at one point (control)"),
        ("field b.yaml", "2", "field without --points"),
        ("field b.yaml --points none.csv", "2", "field with a missing points file"),
        ("field b.yaml --points bad.csv", "2", "field with a points file of text"),
        ("field b.yaml --points good.csv --frame sideways", "2", "field with an unknown frame"),
    ]:
        add(k, what, expect, args, field)
    return c


def shq(s):
    return "'" + s.replace("'", "'\\''") + "'"


def setup(folder, files):
    for name, content in files.items():
        path = os.path.join(folder, name)
        if name.endswith("/"):
            os.makedirs(path, exist_ok=True)
            if content == "@readonly":
                os.chmod(path, 0o555)
            continue
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if isinstance(content, str) and content.startswith("@symlink:"):
            os.symlink(content[len("@symlink:"):], path)
            continue
        with open(path, "wb") as f:
            f.write(content.encode("utf-8") if isinstance(content, str) else content)


def limits():
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
    os.setsid()


PLACE = re.compile(r"[^\s:]+:\d+(:\d+)?: key '")
LINE = re.compile(r"[^\s:]+:\d+(:\d+)?: ")
KEY = re.compile(r"key '|--set [\w.]+|command line")


def classify(code, output, timed_out):
    if timed_out:
        return "timeout"
    if code < 0 or code >= 128:
        return "crash"
    if code == 0:
        return "exit 0 + warning" if "warning:" in output else "exit 0"
    if code == 2:
        if PLACE.search(output):
            return "exit 2, file:line + key"
        if LINE.search(output):
            return "exit 2, file:line"
        return "exit 2, key named" if KEY.search(output) else "exit 2, other"
    if code == 1:
        return "exit 1"
    return "exit %d" % code


EXPECTED = {"0": ("exit 0",), "warn": ("exit 0 + warning",), "1": ("exit 1",),
            "2": ("exit 2, file:line + key", "exit 2, file:line", "exit 2, key named", "exit 2, other")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "release", "tidesurf"))
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "reliability", "results.md"))
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    binary = os.path.abspath(a.binary)
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    version = subprocess.run([binary, "version"], capture_output=True, text=True).stdout.strip()
    rows = []
    tmp = tempfile.mkdtemp(prefix="tidesurf_try_")
    started = time.time()
    for i, case in enumerate(x for x in cases() if a.only in x["what"] or a.only in x["cls"]):
        folder = os.path.join(tmp, "%03d" % i)
        os.makedirs(folder)
        setup(folder, case["files"])
        args = case["args"]
        ulimit = args.startswith("@ulimit16 ")
        if ulimit:
            args = args[len("@ulimit16 "):]
        cmd = shq(binary) + " " + args
        if ulimit:
            cmd = "trap '' XFSZ; ulimit -f 16; exec " + cmd
        lock = None
        if case.get("hold_lock"):
            path = os.path.join(folder, case["hold_lock"])
            os.makedirs(os.path.dirname(path), exist_ok=True)
            lock = open(path, "w")
            lock.write("pid %d\n" % os.getpid())
            lock.flush()
            fcntl.flock(lock, fcntl.LOCK_EX)
        t0 = time.time()
        p = subprocess.Popen(["bash", "-c", cmd], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             preexec_fn=limits, env=dict(os.environ, TIDESURF_QUIET="1"))
        timed_out = False
        try:
            out, _ = p.communicate(timeout=a.timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            out, _ = p.communicate()
            timed_out = True
        wall = time.time() - t0
        if lock:
            lock.close()
        text = out.decode("utf-8", "replace")
        # bash reports a signal as 128 + n; Popen as -n.
        outcome = classify(p.returncode, text, timed_out)
        ok = outcome in EXPECTED[case["expect"]]
        first = next((l for l in text.splitlines() if "error" in l or "failed" in l or "warning" in l), text.strip()[:200])
        rows.append(dict(case, outcome=outcome, ok=ok, wall=wall, message=first[:220]))
        print("%3d %-12s %-22s %-5s %5.1fs %s" % (i, case["cls"], outcome, "ok" if ok else "DIFF", wall, case["what"]),
              flush=True)
        subprocess.run(["chmod", "-R", "u+w", folder])
    shutil.rmtree(tmp, ignore_errors=True)
    total = time.time() - started

    outcomes = ["exit 0", "exit 0 + warning", "exit 2, file:line + key", "exit 2, file:line", "exit 2, key named",
                "exit 2, other", "exit 1",
                "crash", "timeout"]
    counts = {o: sum(1 for r in rows if r["outcome"] == o) for o in outcomes}
    for r in rows:
        if r["outcome"] not in counts:
            counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    classes = []
    for r in rows:
        if r["cls"] not in classes:
            classes.append(r["cls"])
    lines = ["# Bad inputs and faults tried against the binary (issue 18)", "",
             "Written by `bench/reliability/try_inputs.py` (its docstring defines the outcomes). Command:", "",
             "```sh", "bench/reliability/try_inputs.py --binary build/release/tidesurf --timeout %g" % a.timeout, "```", "",
             "Binary: `%s` (%s), tree at git %s; %d cases in %.0f s, each in a fresh folder with a %g s limit and "
             "4 GiB of address space." % (os.path.relpath(binary, ROOT), version, rev, len(rows), total, a.timeout), "",
             "| outcome | cases |", "|---|---|"]
    lines += ["| %s | %d |" % (o, n) for o, n in counts.items()]
    lines += ["| **total** | **%d** |" % len(rows), "",
              "Outcome other than the case's expectation: %d." % sum(1 for r in rows if not r["ok"]), "",
              "By class:", "", "| class | cases | " + " | ".join(outcomes) + " |",
              "|---|---|" + "---|" * len(outcomes)]
    for cl in classes:
        sub = [r for r in rows if r["cls"] == cl]
        lines.append("| %s | %d | " % (cl, len(sub)) + " | ".join(str(sum(1 for r in sub if r["outcome"] == o)) for o in outcomes) + " |")
    lines += ["", "Every case (expected: 0, warn = exit 0 with a warning, 2, 1):", "",
              "| # | class | case | expected | outcome | s | first message line |", "|---|---|---|---|---|---|---|"]
    for i, r in enumerate(rows):
        msg = r["message"].replace("|", "\\|").replace("\n", " ")
        lines.append("| %d | %s | %s | %s | %s%s | %.1f | %s |" % (i, r["cls"], r["what"].replace("|", "\\|"), r["expect"],
                                                                r["outcome"], "" if r["ok"] else " **(differs)**",
                                                                r["wall"], msg))
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines[:20 + len(counts)]))
    print("wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
