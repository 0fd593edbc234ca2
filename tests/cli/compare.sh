#!/usr/bin/env bash
# vcrf compare: the --with parts can be moved into the reference's coordinates (--with-translate,
# --with-rotate-z, --with-scale), the table's columns stay aligned with long names, and a part smaller
# than the tool is warned about.
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A dome on 0..60 x 0..60, and the same dome moved by (100, 50, 5) and turned by 90 degrees about z
# (control point (x, y, z) -> (100 - y, 50 + x, z + 5)).
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
net = [[[20 * i, 20 * j, 10 + (4 if 0 < i < 3 and 0 < j < 3 else 0)] for j in range(4)] for i in range(4)]
moved = [[[100 - y, 50 + x, z + 5] for x, y, z in row] for row in net]
for name, n in (("dome", net), ("moved", moved)):
    json.dump({"type": "bezier", "control_points": n}, open(f"{work}/{name}.json", "w"))
PY
long="$work/a/rather/long/folder/name/for/a/part/that/someone/keeps/deep/inside"
mkdir -p "$long" && cp "$work/dome.json" "$long/dome.json"
small=(--side-step 20 --forward-step 10 --quiet)

# Moved back by the transform: the same part, so the same toolpath (to rounding).
"$VCRF" compare --surface "$work/dome.json" --with "$work/moved.json" --with-translate=-50,100,-5 \
  --with-rotate-z -90 "${small[@]}" > "$work/back.txt" || fail "compare with a transform"
cat "$work/back.txt"
awk -v f="$work/moved.json" '$1 == f && ($3 > 1e-9 || $5 > 1e-6) {exit 1}' "$work/back.txt" \
  || fail "the moved-back part differs from the reference"
grep -q "^$work/moved.json " "$work/back.txt" || fail "no row for the moved part"
# Without it the parts barely overlap, 5 mm apart in z: the drop differs by millimetres.
"$VCRF" compare --surface "$work/dome.json" --with "$work/moved.json" "${small[@]}" > "$work/apart.txt" \
  || fail "compare without a transform"
awk -v f="$work/moved.json" '$1 == f && $3 > 1 {found = 1} END {exit !found}' "$work/apart.txt" \
  || { cat "$work/apart.txt"; fail "without the transform the parts should differ"; }

# Long names: every row's columns start where the header's do.
"$VCRF" compare --surface "$work/dome.json" --with "$long/dome.json" --with "$work/dome.json" "${small[@]}" \
  > "$work/long.txt" || fail "compare with a long name"
cat "$work/long.txt"
python3 - "$work/long.txt" <<'PY' || fail "the columns of compare's table are not aligned"
import re, sys
lines = open(sys.argv[1]).read().split("\n")
header = next(l for l in lines if l.startswith("input "))
ends = [m.end() for m in re.finditer(r"\S+( mm| max| mean| s)?", header)]  # right edges of the header's columns
rows = [l for l in lines if l.startswith("/")]
assert len(rows) == 2, rows
for row in rows:
    name = row.split()[0]
    values = [m.end() for m in re.finditer(r"\S+", row[len(name):])]
    got = [len(name) + e for e in values]
    assert got == ends[1:], (name, got, ends[1:])
print("columns aligned:", len(ends), "columns")
PY

# A bad transform is refused before anything is planned.
if "$VCRF" compare --surface "$work/dome.json" --with "$work/moved.json" --with-translate 1,2 "${small[@]}" \
  2> "$work/err.txt"; then fail "a two-number translation was accepted"; fi
grep -q "three numbers" "$work/err.txt" || fail "bad --with-translate: $(cat "$work/err.txt")"

# A part much smaller than the tool plans, but with a warning (plan and compare).
python3 - "$work" <<'PY'
import json, sys
net = [[[1.5 * i, 1.5 * j, 1 + (0.5 if i == j == 1 else 0)] for j in range(3)] for i in range(3)]
json.dump({"type": "bezier", "control_points": net}, open(f"{sys.argv[1]}/tiny.json", "w"))
PY
"$VCRF" plan --surface "$work/tiny.json" --positions-only --out "$work/tiny.csv" > /dev/null 2> "$work/tiny.err" || fail "plan of a tiny part"
grep -q "larger than the part" "$work/tiny.err" || fail "no warning for a part smaller than the tool: $(cat "$work/tiny.err")"
"$VCRF" compare --surface "$work/tiny.json" --with "$work/tiny.json" --quiet > /dev/null 2> "$work/tiny2.err" \
  || fail "compare of a tiny part"
grep -q "larger than the part" "$work/tiny2.err" || fail "compare: no warning for a tiny part"
"$VCRF" plan --surface "$work/dome.json" --positions-only --out "$work/dome.csv" > /dev/null 2> "$work/dome.err" || fail "plan dome"
if grep -q "larger than the part" "$work/dome.err"; then fail "a 60 mm part warned about"; fi
echo "compare: all checks passed"
