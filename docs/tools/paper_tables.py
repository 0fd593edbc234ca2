#!/usr/bin/env python3
"""Tables in the style of the paper's Tables 2-4: differences between two vcrf JSON toolpaths at the
cross sections x = 36, 72, 108 over v in [0.2, 0.8] (y in [30, 120] on the paper's surfaces).

usage: paper_tables.py RUN.json REFERENCE.json  (prints Markdown rows: max and mean of |d drop|,
|d p1| and |d tilt| per cross section)"""
import json
import math
import sys


def positions(path):
    with open(path) as f:
        return [p for p in json.load(f)["positions"] if p["kind"] == "cut"]


def main(run, ref):
    a, b = positions(run), positions(ref)
    if len(a) != len(b):
        sys.exit("the two toolpaths have different footprints")
    for x in (36.0, 72.0, 108.0):
        rows = [(p, q) for p, q in zip(a, b) if p["footprint"][0] == x and 30 <= p["footprint"][1] <= 120]
        drop = [abs(p["drop_z"] - q["drop_z"]) for p, q in rows]
        p1 = [math.dist(p["p1"], q["p1"]) for p, q in rows if p["p1"] and q["p1"]]
        tilt = [abs(p["tilt_deg"] - q["tilt_deg"]) for p, q in rows]
        fmt = lambda v: f"{max(v):.2e} | {sum(v) / len(v):.2e}"
        print(f"| {x:g} | {len(rows)} | {fmt(drop)} | {fmt(p1)} | {fmt(tilt)} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
