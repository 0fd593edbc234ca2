#!/usr/bin/env bash
# vcrf plan --orientation as a user runs it: a strip of the concave surface planned across the feed,
# the toolpath verified gouge-free in positions and motion, the policy in the JSON provenance, the
# default the paper's; unknown names and the full-grid strategy refused (exit 2).
set -euo pipefail
: "${VCRF:?set VCRF to the vcrf binary}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

strip='60,60;90,60;90,72;60,72'
"$VCRF" plan --surface concave --orientation across-feed --side-step 10 --boundary "$strip" -o "$work/a.json" > "$work/plan.txt"
"$VCRF" verify --toolpath "$work/a.json" --surface concave > "$work/verify.txt" || { cat "$work/verify.txt"; fail "verify failed"; }
grep -q "gouge verification: PASSED" "$work/verify.txt" || fail "no PASSED verdict"
python3 - "$work/a.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["provenance"]["options"]["orientation"] == "across-feed", d["provenance"]["options"]
cuts = [p for p in d["positions"] if p.get("p2")]
assert cuts, "no two-contact positions"
# Across the feed (passes along y): the second contact lies mostly across, in x.
across = sum(abs(p["p1"][0] - p["p2"][0]) > abs(p["p1"][1] - p["p2"][1]) for p in cuts)
assert across > len(cuts) / 2, (across, len(cuts))
PY
"$VCRF" plan --surface concave --positions-only --x-start 70 --x-end 70 --y-start 70 --y-end 72 -o "$work/p.json" > /dev/null
grep -q '"orientation": "paper"' "$work/p.json" || fail "the default is not the paper's orientation"
for args in "--orientation sideways" "--orientation across-feed --strategy full-grid"; do
  set +e
  "$VCRF" plan --surface concave --positions-only $args -o "$work/bad.json" > /dev/null 2> "$work/err.txt"
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "plan $args should exit 2, got $rc"
  grep -q "orientation" "$work/err.txt" || fail "plan $args: the message does not name the orientation"
done
echo "orientation.sh: OK"
