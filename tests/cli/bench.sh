#!/usr/bin/env bash
# vcrf bench on one paper workload: the JSON is written and complete, the toolpath is identical for one
# and for all threads, the default's accuracy against the finer reference is within the tolerances, cold
# starts agree with it to within them, drop-only runs
# (no timing is asserted: times are the bench's to print, not a test's to judge).
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" bench --workloads paper-saddle-bullnose --repeats 1 --quiet --json "$work/bench.json" > "$work/bench.txt"
cat "$work/bench.txt"
grep paper-saddle-bullnose "$work/bench.txt" > /dev/null || fail "no row for the workload"
python3 - "$work/bench.json" <<'PY' || fail "bench JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "vcrf-bench", d.get("format")
(w,) = d["workloads"]
assert w["cut_positions"] == 760, w["cut_positions"]
assert w["identical_for_1_and_threads"] is True
assert w["max_drop_error_mm"] < 1e-4 and w["max_tilt_error_deg"] < 1e-3, (w["max_drop_error_mm"], w["max_tilt_error_deg"])
b = w["baseline"]
assert b["strategy"] == "full-grid" and b["max_drop_error_mm"] < 1e-4, b
assert b["seconds_per_position"] > 0 and w["seconds_per_position_1_thread"] > 0
c = w["cold_starts"]  # warm starts change nothing beyond the tolerances
# (a second contact that ties with P's limit within the tilt tolerance may be named either way: a few)
assert c["max_drop_difference_mm"] < 1e-4 and c["max_tilt_difference_deg"] < 1e-3 and c["status_differs"] <= 8, c
o = w["drop_only"]
assert o["seconds_per_position"] > 0 and o["evaluations_per_position"] < w["evaluations_per_position"], o
print("bench JSON: ok")
PY
# A workload without the baseline shows '-' in the columns it did not measure, never nan.
"$VCRF" bench --scaling --quick --workloads scale-mesh-968 --repeats 1 --quiet > "$work/scaling.txt"
cat "$work/scaling.txt"
row=$(grep '^scale-mesh-968' "$work/scaling.txt") || fail "no row for scale-mesh-968"
if grep -qi nan <<< "$row"; then fail "nan in a bench row: $row"; fi
grep -q ' - ' <<< "$row" || fail "the unmeasured baseline columns are not marked '-': $row"
if "$VCRF" bench --workloads no-such-workload --json "$work/bad.json" 2> "$work/err.txt"; then fail "unknown workload accepted"; fi
grep "unknown workload" "$work/err.txt" > /dev/null || fail "unknown workload: no message"
[ ! -e "$work/bad.json" ] || fail "a refused bench left a JSON file"
echo "bench: all checks passed"
