#!/usr/bin/env bash
# The measurements of docs/scallop.md, "Orientation policies, measured": for each paper surface, target
# H and orientation policy, the scallop-driven plan on a strip y 50..100 across the whole part, then
# the simulated check (largest scallop at least Ro + Ri inside the part, within the covered region) and
# the motion's gouge check; then the largest scallop at least 12.7 mm inside the strip and the part
# (interior_scallop.py on a 0.5 mm height map: the strip's ends leave pass-end material). Usage: VCRF=build/apps/vcrf bash docs/tools/orientation_table.sh OUTDIR
# [surfaces] [targets] [policies]
set -euo pipefail
V=${VCRF:-build/apps/vcrf}
out=${1:?output directory}
surfaces=${2:-convex concave saddle}
targets=${3:-0.05 0.01}
policies=${4:-paper across-feed curvature-matched}
strip='-1,50;151,50;151,100;-1,100'
tools=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out" && cd "$out"
for h in $targets; do for s in $surfaces; do for o in $policies; do
  n="$s-$h-$o"
  "$V" plan --surface "$s" --scallop "$h" --orientation "$o" --boundary "$strip" -o "$n.json" > "$n.plan.txt"
  "$V" verify --toolpath "$n.json" --surface "$s" --simulate --grid 0.25 --scallop "$h" > "$n.verify.txt" || true
  "$V" verify --toolpath "$n.json" --surface "$s" --simulate --grid 0.5 --positions-only --map "$n.map.csv" > /dev/null || true
  python3 "$tools/interior_scallop.py" "$n.map.csv" 0 150 50 100 > "$n.interior.txt" || true
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$s" "$h" "$o" \
    "$(grep -o '"scallop.passes": *"[0-9]*"' "$n.json" | grep -o '[0-9]*"$' | tr -d '"')" \
    "$(grep -E '^ *scallop ' "$n.plan.txt" | head -1)" \
    "$(grep -E 'scallop target|gouge|PASSED|FAILED' "$n.verify.txt" | tr '\n' ' ')" "$(cat "$n.interior.txt")"
done; done; done
