#!/usr/bin/env bash
# vcrf sweep as a user runs it: a 24-run grid end to end (small footprint, coarse steps), the same grid
# from a grid file as 3 shards merged back (equal to the unsharded CSV but for the timing columns),
# and the refusals of bad grids, bad shard specs and bad merges.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# A 10 x 18 mm patch of the paper's footprint: 2 passes of 3 to 4 positions (plus lifts), per run.
small=(--x-start 60 --x-end 78 --y-start 60 --y-end 70 --threads 1)

"$VCRF" sweep --help | grep -- "--shard" > /dev/null || fail "vcrf sweep --help misses --shard"
"$VCRF" sweep merge --help | grep -- "--allow-missing" > /dev/null || fail "vcrf sweep merge --help misses --allow-missing"

# 2 surfaces x 2 cutters x 3 Ri x 2 forward steps = 24 runs.
"$VCRF" sweep --surface convex,saddle --cutter torus,bullnose --ro 6.7 --ri 6,4,3 --side-step 18 \
  --forward-step 4,5 --drop-tolerance 1e-4 --tilt-tolerance 1e-3 "${small[@]}" --out "$work/all.csv" > "$work/sweep.txt" \
  || { cat "$work/sweep.txt"; fail "the 24-run sweep failed"; }
cat "$work/sweep.txt"
header="run_id,grid_runs,grid_id,surface,cutter,ro,ri,side_step,forward_step,drop_tolerance_mm,tilt_tolerance_deg,positions,lifts,two_contacts,limited_at_p,single_contact,flat_contact,no_surface,index_s,plan_s,plan_ms_per_position,verify_s,worst_gouge_mm,verdict,threads,passes,cutting_length_mm,simulated_scallop_mm"
[ "$(head -1 "$work/all.csv")" = "$header" ] || fail "sweep CSV header: $(head -1 "$work/all.csv")"
[ "$(tail -n +2 "$work/all.csv" | wc -l)" -eq 24 ] || fail "expected 24 rows"
[ "$(tail -n +2 "$work/all.csv" | cut -d, -f1 | tr '\n' ' ')" = "$(seq 0 23 | tr '\n' ' ')" ] || fail "run ids not 0..23 in order"
awk -F, 'NR > 1 && ($2 != 24 || $24 != "PASS" || $12 <= 0 || $12 != $14 + $15 + $16 + $17 + $18) {exit 1}' "$work/all.csv" \
  || fail "a row with a wrong grid size, a failed verdict, or counts that do not add up"
# The documented order: surface slowest, then cutter, Ri, and the forward step fastest.
sed -n 2p "$work/all.csv" | grep -q "^0,24,[0-9a-f]*,convex,torus,6.7,6,18,4,1e-04,0.001," || fail "run 0: $(sed -n 2p "$work/all.csv")"
sed -n 3p "$work/all.csv" | grep -q "^1,24,[0-9a-f]*,convex,torus,6.7,6,18,5," || fail "run 1: $(sed -n 3p "$work/all.csv")"
sed -n 9p "$work/all.csv" | grep -q "^7,24,[0-9a-f]*,convex,bullnose,6.7,6,18,5," || fail "run 7: $(sed -n 9p "$work/all.csv")"
sed -n 25p "$work/all.csv" | grep -q "^23,24,[0-9a-f]*,saddle,bullnose,6.7,3,18,5," || fail "run 23: $(sed -n 25p "$work/all.csv")"
grep -q ",saddle,torus,6.7,6,.*,PASS," "$work/all.csv" || fail "no saddle/torus row"
awk -F, 'NR > 1 && $5 == "torus" && $14 > 0 {found = 1} END {exit !found}' "$work/all.csv" || fail "no torus run found two contacts"

# The same grid from a file, as 3 shards, merged back.
cat > "$work/grid.json" <<'JSON'
{"surface": ["convex", "saddle"], "cutter": ["torus", "bullnose"], "ro": [6.7], "ri": [6, 4, 3],
 "side-step": [18], "forward-step": [4, 5], "drop-tolerance": 1e-4, "tilt-tolerance": [1e-3]}
JSON
for i in 0 1 2; do
  "$VCRF" sweep --grid "$work/grid.json" --shard "$i/3" "${small[@]}" --out "$work/shard$i.csv" --quiet
  [ "$(tail -n +2 "$work/shard$i.csv" | wc -l)" -eq 8 ] || fail "shard $i/3 should hold 8 runs"
  tail -n +2 "$work/shard$i.csv" | cut -d, -f1 | awk -v i=$i '$1 % 3 != i {exit 1}' || fail "shard $i/3 holds a foreign run"
done
"$VCRF" sweep merge "$work/shard2.csv" "$work/shard0.csv" "$work/shard1.csv" --out "$work/merged.csv" --quiet
# Everything but the timing columns must match the unsharded run.
untimed() { awk -F, 'NR == 1 {for (k = 1; k <= NF; ++k) skip[k] = ($k == "index_s" || $k == "plan_s" || $k == "plan_ms_per_position" || $k == "verify_s")}
                     {line = ""; for (k = 1; k <= NF; ++k) if (!skip[k]) line = line $k ","; print line}' "$1"; }
diff <(untimed "$work/all.csv") <(untimed "$work/merged.csv") > "$work/diff.txt" || { cat "$work/diff.txt"; fail "merged shards differ from the unsharded sweep"; }

# Surfaces from files: a mesh (checked on its triangles) and a Bézier JSON patch, with a warning for the
# open mesh, and --quiet printing nothing.
cat > "$work/part.json" <<'JSON'
{"type": "bezier", "control_points": [[[0,0,10],[0,40,12]], [[20,0,14],[20,40,15]], [[40,0,10],[40,40,11]]]}
JSON
"$VCRF" sweep --surface "$ROOT/meshes/saddle-coarse.stl,$work/part.json" --cutter bullnose \
  --x-start 10 --x-end 28 --y-start 10 --y-end 20 --forward-step 5 --threads 1 --out "$work/files.csv" --quiet > "$work/quiet.txt" \
  || fail "the sweep over a mesh and a JSON patch failed"
[ ! -s "$work/quiet.txt" ] || fail "--quiet printed: $(cat "$work/quiet.txt")"
[ "$(grep -c ',bullnose,.*,PASS,' "$work/files.csv")" -eq 2 ] || fail "mesh and JSON runs: $(cat "$work/files.csv")"
grep -q "saddle-coarse.stl,bullnose" "$work/files.csv" && grep -q "part.json,bullnose" "$work/files.csv" || fail "surface names in the CSV"

# A run that fails verification (a tolerance far below the planner's accuracy) is a FAIL row and exit 1.
rc=0
"$VCRF" sweep --surface convex "${small[@]}" --verify-tolerance 1e-15 --out "$work/strict.csv" --quiet || rc=$?
[ $rc -eq 1 ] || fail "a failed verification should exit 1, not $rc"
tail -1 "$work/strict.csv" | grep -q ",FAIL," || fail "no FAIL row: $(cat "$work/strict.csv")"

# Merging only two of the three shards: refused, unless --allow-missing.
if "$VCRF" sweep merge "$work/shard0.csv" "$work/shard1.csv" --out "$work/part.csv" 2> "$work/err.txt"; then
  fail "merge accepted missing shards"
fi
grep -q "8 of 24 run ids are in none of the files: 2, 5, 8" "$work/err.txt" || fail "missing ids not reported: $(cat "$work/err.txt")"
[ ! -e "$work/part.csv" ] || fail "a refused merge left its output behind"
"$VCRF" sweep merge "$work/shard0.csv" "$work/shard1.csv" --out "$work/part.csv" --allow-missing --quiet 2> "$work/err.txt"
[ "$(tail -n +2 "$work/part.csv" | wc -l)" -eq 16 ] || fail "--allow-missing: expected 16 rows"
grep -q "warning: 8 of 24 run ids missing" "$work/err.txt" || fail "--allow-missing does not warn"

# expect_refusal NAME PATTERN ARGS...: vcrf must exit 2, print PATTERN on stderr, write no output file.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  rm -f "$work/out.csv"
  local rc=0
  "$VCRF" "$@" > "$work/stdout" 2> "$work/stderr" || rc=$?
  [ $rc -eq 2 ] || { cat "$work/stderr"; fail "$name: exit $rc, expected 2"; }
  grep -qi -- "$pattern" "$work/stderr" || { cat "$work/stderr"; fail "$name: message does not mention '$pattern'"; }
  [ ! -e "$work/out.csv" ] || fail "$name: left an output file behind"
  echo "ok   $name: $(head -1 "$work/stderr")"
}
expect_refusal "unknown surface" "sweep axis 'surface'.*nosuch" sweep --surface convex,nosuch --out "$work/out.csv"
expect_refusal "Ri = 0" "sweep axis 'ri': 0 is not positive" sweep --ri 6,0 --out "$work/out.csv"
expect_refusal "Ri < 0" "sweep axis 'ri'" sweep --ri=-1 --out "$work/out.csv"
expect_refusal "NaN" "sweep axis 'ro': 'nan' is not a finite number" sweep --ro nan --out "$work/out.csv"
expect_refusal "not a number" "sweep axis 'forward-step': '2mm' is not a number" sweep --forward-step 2mm --out "$work/out.csv"
expect_refusal "unknown cutter" "unknown cutter 'ball'" sweep --cutter torus,ball --out "$work/out.csv"
expect_refusal "empty grid" "sweep axis 'side-step' has no values" sweep --side-step "" --out "$work/out.csv"
expect_refusal "negative verify tolerance" "--verify-tolerance must be a positive number" sweep --verify-tolerance=-1 --out "$work/out.csv"
expect_refusal "shard 3/2" "--shard '3/2'" sweep --shard 3/2 --out "$work/out.csv"
expect_refusal "shard 1/0" "--shard '1/0'" sweep --shard 1/0 --out "$work/out.csv"
expect_refusal "shard without N" "--shard 'x'" sweep --shard x --out "$work/out.csv"
printf '{"ri": []}' > "$work/empty.json"
expect_refusal "empty list in a grid file" "empty.json: \"ri\" is an empty list" sweep --grid "$work/empty.json" --out "$work/out.csv"
printf '{"radius": [6]}' > "$work/unknown.json"
expect_refusal "unknown grid key" "unknown sweep axis 'radius'" sweep --grid "$work/unknown.json" --out "$work/out.csv"
expect_refusal "missing grid file" "cannot read grid file" sweep --grid "$work/none.json" --out "$work/out.csv"
expect_refusal "merge duplicates" "duplicate run ids" sweep merge "$work/shard0.csv" "$work/shard0.csv" "$work/shard1.csv" --out "$work/out.csv"
"$VCRF" plan --surface convex "${small[@]}" --out "$work/toolpath.csv" --quiet
expect_refusal "merge other headers" "header differs" sweep merge "$work/shard0.csv" "$work/toolpath.csv" --out "$work/out.csv"
# Shards of another sweep of the same size (other extents) are refused.
"$VCRF" sweep --grid "$work/grid.json" --shard 1/3 --x-start 60 --x-end 78 --y-start 60 --y-end 66 --threads 1 --out "$work/other1.csv" --quiet
expect_refusal "merge another sweep" "rows from different sweeps" sweep merge "$work/shard0.csv" "$work/other1.csv" "$work/shard2.csv" --out "$work/out.csv"
expect_refusal "merge a toolpath" "not a vcrf sweep CSV" sweep merge "$work/toolpath.csv" --out "$work/out.csv"
echo "sweep: all checks passed"
