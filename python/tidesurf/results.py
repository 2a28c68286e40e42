"""A run folder read back: CSV tables as numpy structured arrays, JSON files as dicts.

Names are the files' stems, looked up in the folder and then in its response/ folder (a
study's table): r.trajectory is trajectory.csv, r.bins response/bins.csv, r.summary
summary.json, r.manifest manifest.json. Columns keep the CSV header's names
(r.trajectory["distance_m"]). Nothing is read until asked for.
"""
import csv
import json
import os

import numpy as np

# Where a name is looked for, in this order (a study writes its table under response/).
_SUBFOLDERS = ("", "response")


def read_table(path):
    """One CSV file of a run as a numpy structured array with the header's column names;
    numeric columns are float (empty cells NaN), others str."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows:
        raise ValueError(f"{path}: empty (no header line)")
    header, body = rows[0], rows[1:]
    columns = []
    for j, name in enumerate(header):
        cells = [r[j] if j < len(r) else "" for r in body]
        try:
            columns.append(np.array([float(c) if c != "" else np.nan for c in cells], dtype=float))
        except ValueError:
            columns.append(np.array(cells, dtype=str))
    dtype = [(name, c.dtype) for name, c in zip(header, columns)]
    table = np.empty(len(body), dtype=dtype)
    for name, c in zip(header, columns):
        table[name] = c
    return table


class Result:
    """What tidesurf.run returns (or Result(folder) for a folder written before)."""

    def __init__(self, out_dir, sweep=None, summary_lines=None, values=None, wall_s=None):
        self.out_dir = os.fspath(out_dir)
        self.sweep = os.path.exists(os.path.join(self.out_dir, "cases.csv")) if sweep is None else sweep
        self.summary_lines = list(summary_lines or [])
        self.wall_s = wall_s
        if values is None:
            path = os.path.join(self.out_dir, "values.csv")
            values = {}
            if os.path.exists(path):
                with open(path, newline="") as f:
                    values = {r[0]: float(r[1]) for r in list(csv.reader(f))[1:] if len(r) >= 2}
        self.values = dict(values)
        self._cache = {}

    def path(self, name):
        """The file a table or JSON name refers to ("bins" -> .../response/bins.csv), or None."""
        for sub in _SUBFOLDERS:
            for ext in (".csv", ".json"):
                p = os.path.join(self.out_dir, sub, name + ext)
                if os.path.isfile(p):
                    return p
        return None

    def names(self):
        """The tables and JSON files this folder has (what the attributes give)."""
        found = []
        for sub in _SUBFOLDERS:
            d = os.path.join(self.out_dir, sub)
            if os.path.isdir(d):
                found += sorted(os.path.splitext(n)[0] for n in os.listdir(d)
                                if n.endswith((".csv", ".json")) and not n.endswith(".tmp"))
        return list(dict.fromkeys(found))

    def table(self, name):
        """A CSV file of the run by stem ("facets", "spin", "trajectory", "bins", "patches")."""
        p = self.path(name)
        if p is None or not p.endswith(".csv"):
            raise KeyError(f"{self.out_dir} has no {name}.csv (it has: {', '.join(self.names())})")
        if p not in self._cache:
            self._cache[p] = read_table(p)
        return self._cache[p]

    def json(self, name):
        """A JSON file of the run by stem ("summary", "manifest", "response", "body")."""
        p = self.path(name)
        if p is None or not p.endswith(".json"):
            raise KeyError(f"{self.out_dir} has no {name}.json (it has: {', '.join(self.names())})")
        if p not in self._cache:
            with open(p) as f:
                self._cache[p] = json.load(f)
        return self._cache[p]

    @property
    def tables(self):
        """Every CSV table of the folder, {stem: array}."""
        return {n: self.table(n) for n in self.names() if self.path(n).endswith(".csv")}

    @property
    def cases(self):
        """A sweep's cases, {name: Result} in cases.csv's order (empty without a sweep)."""
        p = os.path.join(self.out_dir, "cases.csv")
        if not os.path.exists(p):
            return {}
        with open(p, newline="") as f:
            names = [r[0] for r in list(csv.reader(f))[1:] if r]  # as written: "0" stays "0"
        return {n: Result(os.path.join(self.out_dir, n)) for n in names}

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        p = self.path(name)
        if p is None:
            raise AttributeError(f"{self.out_dir} has no {name}.csv or {name}.json "
                                 f"(it has: {', '.join(self.names())})")
        return self.table(name) if p.endswith(".csv") else self.json(name)

    def __repr__(self):
        return f"tidesurf.Result({self.out_dir!r}: {', '.join(self.names())})"
