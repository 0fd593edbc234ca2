#!/usr/bin/env bash
# The measurements of docs/scallop.md, "Whole part": for each paper surface, target H and orientation
# policy, `vcrf plan --scallop H` over the whole part (one thread), then `vcrf verify` of the toolpath
# (positions and motion) with the simulated surface judged against H at least Ro + Ri inside the part.
# Usage: VCRF=build/apps/vcrf bash docs/tools/scallop_whole_part.sh OUTDIR [surfaces] [targets] [policies]
# Prints a tab-separated line per run: surface, H, policy, passes, cutting length, plan time, the
# search's summary line, the verification's verdicts.
set -euo pipefail
V=$(realpath "${VCRF:-build/apps/vcrf}")
out=${1:?output directory}
surfaces=${2:-convex concave saddle}
targets=${3:-0.01 0.05}
policies=${4:-paper curvature-matched}
mkdir -p "$out" && cd "$out"
for h in $targets; do for s in $surfaces; do for o in $policies; do
  n="$s-$h-$o"
  "$V" plan --surface "$s" --scallop "$h" --orientation "$o" --threads 1 -o "$n.json" > "$n.plan.txt"
  "$V" verify --toolpath "$n.json" --surface "$s" --simulate --grid 0.25 --scallop "$h" > "$n.verify.txt" || true
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$s" "$h" "$o" \
    "$(grep -E '^ *passes ' "$n.plan.txt" | awk '{print $2}')" \
    "$(grep -E '^ *cutting length' "$n.plan.txt" | awk '{print $3}')" \
    "$(grep -E '^ *time ' "$n.plan.txt" | awk '{print $2}')" \
    "$(grep -E '^ *scallop ' "$n.plan.txt" | head -1 | sed 's/^ *//')" \
    "$(grep -E 'gouge verification|gouging positions|motion:|scallop target' "$n.verify.txt" | sed 's/^ *//' | tr '\n' ' ')"
done; done; done
