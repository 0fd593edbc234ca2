#!/usr/bin/env bash
# vcrf plan --scallop and vcrf verify --simulate --scallop, as a user runs them, on a strip of the
# paper's concave surface (coarse sections for CI speed): the target is held in the simulated surface,
# the JSON provenance reports what was reached, the verifier passes, and bad combinations are refused.
set -euo pipefail
: "${VCRF:?set VCRF to the vcrf binary}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

strip='40,60;100,60;100,74;40,74'
"$VCRF" plan --surface concave --scallop 0.02 --scallop-sections 3 --boundary "$strip" -o "$work/s.json" > "$work/plan.txt"
grep -q "scallop        target 0.02 mm" "$work/plan.txt" || fail "no scallop summary line"
grep -q "cutting length" "$work/plan.txt" || fail "no cutting length line"
# --scallop without --orientation plans with curvature-matched and paper and keeps the fewer passes.
grep -q "orientations   curvature-matched: [0-9]* passes" "$work/plan.txt" || fail "no orientations line"
grep -q "paper: [0-9]* passes" "$work/plan.txt" || fail "no paper candidate line"
[ "$(grep -c '<- kept' "$work/plan.txt")" = 1 ] || fail "not exactly one orientation kept"
python3 - "$work/s.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))["provenance"]["options"]
passes, ridge = int(p["scallop.passes"]), float(p["scallop.ridge_max_mm"])
assert passes >= 3, passes
assert 0 < ridge <= 0.02, ridge
assert float(p["scallop.cutting_length_mm"]) > passes * 10
assert p["orientation"] == "widest-strip", p["orientation"]
assert p["scallop.orientation"] in ("curvature-matched", "paper"), p["scallop.orientation"]
offsets = [float(a) for a in p["scallop.pass_offsets_mm"].split()]
assert len(offsets) == passes and abs(offsets[0] - 40) < 1e-3 and abs(offsets[-1] - 100) < 1e-3, offsets
# The last pass's own strip (no pass after it) may leave more than the target: the plan reports it
# (measured on sections 3 mm apart here: the simulation finds up to 15 % more between them).
open(sys.argv[1] + ".target", "w").write("%.6g" % max(0.021, 1.15 * float(p["scallop.last_strip_mm"])))
print("scallop.sh: %d passes, ridge %.4f mm, steps %s" % (passes, ridge, [round(b - a, 2) for a, b in zip(offsets, offsets[1:])]))
PY
target=$(cat "$work/s.json.target")
"$VCRF" verify --toolpath "$work/s.json" --surface concave --simulate --grid 0.25 --scallop "$target" > "$work/verify.txt" \
  || { cat "$work/verify.txt"; fail "verify --simulate --scallop $target failed"; }
grep -q "scallop target $target mm: PASSED" "$work/verify.txt" || fail "no scallop verdict line"
# A target the toolpath does not hold fails the verdict (exit 1).
set +e
"$VCRF" verify --toolpath "$work/s.json" --surface concave --simulate --grid 0.5 --scallop 0.002 --positions-only > "$work/tight.txt"
rc=$?
set -e
[ "$rc" = 1 ] || fail "a scallop target not held should exit 1, got $rc"
grep -q "scallop target 0.002 mm: FAILED" "$work/tight.txt" || fail "no FAILED scallop line"
# Refusals: exit 2 with a message.
for args in "--scallop 0.01 --side-step 5" "--scallop -1" "--scallop 0.01 --positions-only" "--orientation widest-strip" \
            "--scallop 0.01 --scallop-refine -1" "--scallop 0.01 --scallop-refine 1e-300" "--scallop 0.01 --scallop-edge-margin -1"; do
  set +e
  "$VCRF" plan --surface concave $args -o "$work/bad.json" > /dev/null 2> "$work/err.txt"
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "plan $args should exit 2, got $rc"
  [ -s "$work/err.txt" ] || fail "plan $args: no message"
done
echo "scallop.sh: OK"
