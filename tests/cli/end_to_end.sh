#!/usr/bin/env bash
# vcrf plan, then vcrf verify at 1 micrometre, on the paper's three surfaces with both cutter models,
# as a user runs them; also the JSON output, the help texts and a surface read from a file.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" --help | grep "vcrf plan" > /dev/null || fail "vcrf --help does not list plan"
"$VCRF" plan --help | grep -- "--forward-step" > /dev/null || fail "vcrf plan --help misses --forward-step"
"$VCRF" verify --help | grep -- "--tolerance" > /dev/null || fail "vcrf verify --help misses --tolerance"

for surface in convex concave saddle; do
  for cutter in torus bullnose; do
    out="$work/$surface-$cutter.csv"
    "$VCRF" plan --surface "$surface" --cutter "$cutter" --out "$work/paper.csv" --positions-only > "$work/paper.txt"
    grep -q "760 cut + 20 lift" "$work/paper.txt" || fail "$surface/$cutter: --positions-only is not the paper footprint"
    [ "$(wc -l < "$work/paper.csv")" -eq 781 ] || fail "$surface/$cutter: expected 780 rows"
    "$VCRF" plan --surface "$surface" --cutter "$cutter" --out "$out" > "$work/plan.txt"
    grep -q "10 crossing the part, 760 stations planned" "$work/plan.txt" || fail "$surface/$cutter: not the paper's passes"
    head -1 "$out" | grep -qx "pass,index,kind,fx,fy,tip_x,tip_y,tip_z,axis_x,axis_y,axis_z,drop_z,tilt_deg,p1_x,p1_y,p1_z,p2_x,p2_y,p2_z" \
      || fail "$surface/$cutter: CSV header"
    ! grep -q ",lift," "$out" || fail "$surface/$cutter: lift rows in a motion toolpath"
    "$VCRF" verify --toolpath "$out" --surface "$surface" --cutter "$cutter" --tolerance 0.001 > "$work/verify.txt" \
      || { cat "$work/verify.txt"; fail "$surface/$cutter: verify found a gouge or a contact off"; }
    two=$(grep -c ",cut,.*,[-0-9.e]*,[-0-9.e]*,[-0-9.e]*$" "$out" || true)
    echo "$surface $cutter: $(grep 'two contacts' "$work/plan.txt" | tr -s ' ') ; verify: $(head -1 "$work/verify.txt")"
    if [ "$surface-$cutter" = convex-bullnose ]; then
      grep -q "two contacts   0" "$work/plan.txt" || fail "bullnose on the convex surface cannot have two contacts"
    else
      [ "$two" -ge 300 ] || fail "$surface/$cutter: only $two positions with a second contact"
    fi
  done
done

# JSON output, and verify reading it.
"$VCRF" plan --surface saddle --out "$work/saddle.json" --quiet
grep -q '"format": "vcrf-toolpath"' "$work/saddle.json" || fail "JSON toolpath"
# (the motion of this same plan was verified from its CSV above: here the positions read back)
"$VCRF" verify --toolpath "$work/saddle.json" --surface saddle --positions-only --quiet | grep -x PASS > /dev/null \
  || fail "verify of JSON"

# A surface from a file (a bilinear 3 x 2 net, degree 2 by 1), planned over its own XY bounds.
cat > "$work/part.json" <<'JSON'
{"type": "bezier", "control_points": [[[0,0,10],[0,40,12]], [[20,0,14],[20,40,15]], [[40,0,10],[40,40,11]]]}
JSON
"$VCRF" plan --surface "$work/part.json" --out "$work/part.csv" --side-step 10 --forward-step 4 > "$work/plan.txt"
"$VCRF" verify --toolpath "$work/part.csv" --surface "$work/part.json" --quiet | grep -x PASS > /dev/null || fail "file surface"

# A gouging toolpath is caught: lower every cut tip by 0.05 mm (at its positions: the motion check is
# tests/cli/verify_motion.sh's).
awk -F, 'BEGIN{OFS=","} NR>1 && $3=="cut" {$8=$8-0.05} {print}' "$work/saddle-torus.csv" > "$work/gouge.csv"
if "$VCRF" verify --toolpath "$work/gouge.csv" --surface saddle --positions-only --quiet > /dev/null; then
  fail "verify accepted a toolpath sunk by 0.05 mm"
fi
echo "end to end: all checks passed"
