#!/usr/bin/env bash
# vcrf verify judges the motion: a toolpath whose every position is exact but whose positions are too
# far apart on the convex surface (every fifth position of a planned pass, 10 mm apart: the straight
# motion between them cuts the convex part by tens of micrometres) fails, naming the pass and both
# indices; --positions-only restores the positions-only verdict. A toolpath with no cut row is
# refused as "nothing to check"; --simulate's gouge in the machined region fails the verdict.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" plan --surface convex --out "$work/plan.csv" --quiet
# Pass 4's cut rows at indices 10, 15, ..., 60 (by the index column), renumbered 0, 1, ... as one pass.
awk -F, -v OFS=, 'NR == 1 {print; next} $1 == 4 && $3 == "cut" && $2 >= 10 && $2 <= 60 && $2 % 5 == 0 {$2 = n++; print}' \
  "$work/plan.csv" > "$work/sparse.csv"
[ "$(wc -l < "$work/sparse.csv")" -eq 12 ] || { cat "$work/sparse.csv"; fail "expected 11 cut rows of pass 4"; }

rc=0
"$VCRF" verify --toolpath "$work/sparse.csv" --surface convex > "$work/verify.txt" || rc=$?
cat "$work/verify.txt"
[ "$rc" -eq 1 ] || fail "verify of a gouging motion exited $rc, not 1"
head -1 "$work/verify.txt" | grep -q FAILED || fail "verdict is not FAILED"
grep -q "gouging positions: 0;" "$work/verify.txt" || fail "the positions themselves should not gouge"
grep -Eq "motion: 10 moves checked, 10 gouge; worst 0\.0[0-9]+ mm between pass 4 index [0-9]+ and index [0-9]+ \(rows" \
  "$work/verify.txt" || fail "the motion line does not name the worst move's pass and both indices"
# The named indices are consecutive rows of the file.
line=$(grep "motion: " "$work/verify.txt")
from=$(sed -E 's/.*pass 4 index ([0-9]+) and index ([0-9]+).*/\1/' <<< "$line")
to=$(sed -E 's/.*pass 4 index ([0-9]+) and index ([0-9]+).*/\2/' <<< "$line")
[ "$to" -eq $((from + 1)) ] || fail "worst move between index $from and $to"

"$VCRF" verify --toolpath "$work/sparse.csv" --surface convex --positions-only > "$work/positions.txt" \
  || { cat "$work/positions.txt"; fail "--positions-only should pass exact positions"; }
grep -q "motion: not checked" "$work/positions.txt" || fail "--positions-only still reports motion"
"$VCRF" verify --help | grep -- "--positions-only" > /dev/null || fail "--help does not document --positions-only"

# Nothing to check: only the header, or only lift rows.
head -1 "$work/plan.csv" > "$work/empty.csv"
rc=0
"$VCRF" verify --toolpath "$work/empty.csv" --surface convex > "$work/empty.txt" || rc=$?
[ "$rc" -eq 1 ] || { cat "$work/empty.txt"; fail "verify of an empty toolpath exited $rc, not 1"; }
grep -q "nothing to check" "$work/empty.txt" || fail "no 'nothing to check' verdict"
awk -F, 'NR == 1 || $3 == "lift"' "$work/plan.csv" > "$work/lifts.csv"
rc=0
"$VCRF" verify --toolpath "$work/lifts.csv" --surface convex --positions-only --quiet > "$work/lifts.txt" || rc=$?
[ "$rc" -eq 1 ] && grep -qx FAIL "$work/lifts.txt" || fail "verify of lifts only exited $rc: $(cat "$work/lifts.txt")"

# --simulate: the sweep between the sparse positions gouges the machined region; it fails the verdict
# even with the motion check's own verdict aside (--tolerance large for the verifier would not help:
# the simulation is judged at the same tolerance).
rc=0
"$VCRF" verify --toolpath "$work/sparse.csv" --surface convex --simulate --grid 1 > "$work/sim.txt" || rc=$?
[ "$rc" -eq 1 ] || fail "verify --simulate exited $rc"
grep -q "simulation: FAILED" "$work/sim.txt" || { cat "$work/sim.txt"; fail "--simulate does not say the simulated gouge fails"; }
echo "verify motion: all checks passed"
