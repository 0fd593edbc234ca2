#!/usr/bin/env bash
# The measurements of docs/scallop.md, "Measured": for each paper surface and target H,
# (c) today's orientation with the scallop-driven side step over the whole part, checked in the
# simulation; (b) today's orientation at a uniform step (the smallest inner step (c) found); (a) the
# tool kept vertical (--max-tilt 0.001), scallop-driven, on a strip y 60..80 across the whole part.
# Takes about an hour on 2 busy cores. Usage: VCRF=build/apps/vcrf bash docs/tools/scallop_baselines.sh OUTDIR
set -euo pipefail
V=${VCRF:-build/apps/vcrf}
out=${1:?output directory}
mkdir -p "$out" && cd "$out"
for h in 0.05 0.01; do for s in convex concave saddle; do
  "$V" plan --surface "$s" --scallop "$h" -o "$s-$h.json" > "$s-$h.plan.txt"
  "$V" verify --toolpath "$s-$h.json" --surface "$s" --simulate --grid 0.25 --scallop "$h" --positions-only > "$s-$h.verify.txt" || true
  step=$(python3 -c "
import json; o=json.load(open('$s-$h.json'))['provenance']['options']['scallop.pass_offsets_mm'].split()
a=[float(x) for x in o]; st=[b-c for c,b in zip(a,a[1:])][:-1]; print('%.2f' % (int(min(st)*100)/100))")
  "$V" plan --surface "$s" --side-step "$step" -o "uni-$s-$h.json" > "uni-$s-$h.plan.txt"
  "$V" verify --toolpath "uni-$s-$h.json" --surface "$s" --simulate --grid 0.25 --scallop "$h" --positions-only > "uni-$s-$h.verify.txt" || true
  "$V" plan --surface "$s" --max-tilt 0.001 --scallop "$h" --boundary '-1,60;151,60;151,80;-1,80' -o "vert-$s-$h.json" > "vert-$s-$h.plan.txt"
done; done
