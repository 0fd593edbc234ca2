#!/usr/bin/env python3
"""Largest simulated scallop of a `vcrf verify --simulate --map` height map inside a box: the covered
grid points at least MARGIN mm inside the rectangle X0..X1 x Y0..Y1 (a strip's ends and the part's
edges are where pass ends leave material that is no side step's). Usage:
interior_scallop.py MAP.csv X0 X1 Y0 Y1 [MARGIN=12.7]"""
import csv
import sys

path, x0, x1, y0, y1 = sys.argv[1], *map(float, sys.argv[2:6])
m = float(sys.argv[6]) if len(sys.argv) > 6 else 12.7
heights = []
worst = (float("-inf"), None)
for r in csv.DictReader(open(path)):
    x, y = float(r["x"]), float(r["y"])
    if r["covered"] not in ("1", "true") or not (x0 + m <= x <= x1 - m and y0 + m <= y <= y1 - m):
        continue
    h = float(r["height"])
    heights.append(h)
    worst = max(worst, (h, (x, y)))
if not heights:
    sys.exit("no covered grid point lies %g mm inside the box" % m)
heights.sort()
print("interior scallop %.4f mm at %s (99th percentile %.4f mm, %d points)"
      % (worst[0], worst[1], heights[int(0.99 * (len(heights) - 1))], len(heights)))
