#!/usr/bin/env bash
# Bad input gets a clear message naming the problem, exit code 2, and no output file left behind.
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

source "$(dirname "$0")/refusal.sh"

printf '{"type": "bezier", "control_points": [[[0,0,0],[1,0,0]]' > "$work/truncated.json"
printf '{"type": "bezier", "control_points": [[[0,0,0],[10,0,0]],[[0,10,NaN],[10,10,0]]]}' > "$work/nan.json"
printf '{"type": "bezier", "control_points": [[[0,0,0],[10,0,0]],[[0,10,"nan"],[10,10,0]]]}' > "$work/nanstr.json"
printf '{"type": "bezier", "control_points": [[[0,0,0],[10,0,0]],[[0,10,0]]]}' > "$work/ragged.json"
printf 'solid part\nendsolid\n' > "$work/notjson.json"
: > "$work/empty.json"
chmod 000 "$work/empty.json" 2>/dev/null || true

expect_refusal "missing surface file" "cannot read surface" plan --surface "$work/none.json" --out "$work/out.csv"
expect_refusal "truncated JSON" "malformed JSON" plan --surface "$work/truncated.json" --out "$work/out.csv"
expect_refusal "NaN literal" "malformed JSON" plan --surface "$work/nan.json" --out "$work/out.csv"
expect_refusal "NaN as a string" "not a number" plan --surface "$work/nanstr.json" --out "$work/out.csv"
expect_refusal "ragged control net" "rectangular" plan --surface "$work/ragged.json" --out "$work/out.csv"
expect_refusal "not JSON at all" "malformed JSON" plan --surface "$work/notjson.json" --out "$work/out.csv"
expect_refusal "negative radius" "must not be negative" plan --ro -1 --out "$work/out.csv"
expect_refusal "NaN radius" "finite" plan --ri nan --out "$work/out.csv"
expect_refusal "ball cutter" "ball cutter" plan --ro 0 --out "$work/out.csv"
expect_refusal "flat end mill" "flat end mill" plan --cutter bullnose --ri 0 --out "$work/out.csv"
expect_refusal "unknown cutter" "unknown cutter" plan --cutter drill --out "$work/out.csv"
expect_refusal "zero forward step" "step must be positive" plan --forward-step 0 --out "$work/out.csv"
expect_refusal "empty footprint extent" "extent is empty" plan --y-start 100 --y-end 10 --out "$work/out.csv"
expect_refusal "boundary off the part" "entirely off the part" plan --x-start 500 --x-end 600 --out "$work/out.csv"
expect_refusal "footprint off the part" "entirely off the surface" plan --positions-only --x-start 500 --x-end 600 --out "$work/out.csv"
expect_refusal "unwritable output" "cannot write output" plan --out "$work/no/such/dir/out.csv"
expect_refusal "unknown option" "unrecognised option" plan --frobnicate --out "$work/out.csv"
# Not an abbreviation of --part-name (boost's guessing planned the default surface under that name).
# A reader past its time limit is stopped and the file refused (a 45k-triangle STL takes assimp far
# more than 1 ms); a negative limit is refused before anything is read.
meshes="$(dirname "$0")/../../meshes"
expect_refusal "reader past its time limit" "took longer than 0.001 s, the time limit" plan --surface "$meshes/convex-fine.stl" --read-time-limit 0.001 --out "$work/out.csv"
expect_refusal "negative read time limit" "read-time-limit must be a number of seconds" plan --surface "$meshes/convex-coarse.stl" --read-time-limit -1 --out "$work/out.csv"
expect_refusal "abbreviated option" "unrecognised option '--part'" plan --part "$work/none.step" --out "$work/out.csv"
expect_refusal "abbreviated option (sweep merge)" "unrecognised option '--allow'" sweep merge --allow "$work/a.csv" --out "$work/m.csv"
expect_refusal "bad format" "unknown toolpath format" plan --format xml --out "$work/out.csv"
expect_refusal "missing toolpath" "cannot read toolpath" verify --toolpath "$work/none.csv"
printf 'a,b,c\n' > "$work/bad.csv"
expect_refusal "not a toolpath" "header" verify --toolpath "$work/bad.csv"

# An existing output is left untouched by a failed run.
echo "keep me" > "$work/keep.csv"
"$VCRF" plan --surface "$work/ragged.json" --out "$work/keep.csv" 2> /dev/null
grep -qx "keep me" "$work/keep.csv" || { echo "FAIL: a failed run replaced an existing output"; failures=$((failures + 1)); }

if [ $failures -ne 0 ]; then echo "$failures bad-input checks failed"; exit 1; fi
echo "bad input: all checks passed"
