#!/usr/bin/env bash
# Bad meshes get a clear message and exit 2 (or, where planning is still possible, a warning), never a
# crash or a partial output.
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
MODELS=/usr/share/assimp/models  # Debian's assimp-testmodels
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# run_case NAME EXPECTED_EXIT PATTERN FILE [extra plan args]
run_case() {
  local name=$1 want=$2 pattern=$3 file=$4
  shift 4
  rm -f "$work/out.csv"
  "$VCRF" plan --surface "$file" --out "$work/out.csv" --side-step 10 --forward-step 5 "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -ne "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if ! grep -qi -- "$pattern" "$work/stderr"; then
    echo "FAIL $name: stderr does not mention '$pattern':"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if [ "$want" -ne 0 ] && [ -e "$work/out.csv" ]; then
    echo "FAIL $name: left an output file behind"; failures=$((failures + 1)); return
  fi
  echo "ok   $name: $(grep -i -m1 -- "$pattern" "$work/stderr")"
}

# Binary STL writer: stl FILE "x y z  x y z  x y z" ... (one argument per facet), optional count override.
stl() {
  local file=$1
  shift
  python3 - "$file" "$@" <<'PY'
import struct, sys
path, facets = sys.argv[1], sys.argv[2:]
count = len(facets)
if facets and facets[0].startswith("count="):
    count = int(facets[0][6:]); facets = facets[1:]
with open(path, "wb") as f:
    f.write(b"vcrf test".ljust(80, b" "))
    f.write(struct.pack("<I", count))
    for facet in facets:
        v = [float(t) for t in facet.split()]
        f.write(struct.pack("<12fH", 0, 0, 0, *v, 0))
PY
}

: > "$work/empty.stl"
printf 'this is not a mesh at all\n' > "$work/garbage.stl"
stl "$work/truncated.stl" count=10 "0 0 0  10 0 0  0 10 0" "10 0 0  10 10 0  0 10 0"
stl "$work/nan.stl" "0 0 0  10 0 nan  0 10 0" "10 0 0  10 10 0  0 10 0"
stl "$work/inf.stl" "0 0 0  10 0 inf  0 10 0"
stl "$work/all_degenerate.stl" "0 0 0  10 0 0  20 0 0" "5 5 1  5 5 1  6 6 1"
stl "$work/some_degenerate.stl" "0 0 0  40 0 0  0 40 0" "0 0 0  20 0 0  40 0 0"
stl "$work/non_manifold.stl" "0 0 0  40 0 0  0 40 0" "0 0 0  40 0 0  0 -40 0" "0 0 0  40 0 0  20 0 30"
stl "$work/small.stl" "0 0 0  40 0 0  0 40 0" "40 0 0  40 40 0  0 40 0"

run_case "missing file" 2 "cannot read" "$work/none.stl"
run_case "empty file" 2 "empty" "$work/empty.stl"
run_case "not a mesh" 2 "not a mesh" "$work/garbage.stl"
run_case "truncated binary STL" 2 "not a mesh" "$work/truncated.stl"
run_case "NaN coordinate" 2 "not finite" "$work/nan.stl"
run_case "infinite coordinate" 2 "not finite" "$work/inf.stl"
run_case "only points" 2 "no triangles" "$MODELS/OBJ/testpoints.obj"
run_case "only lines" 2 "no triangles" "$MODELS/OBJ/testline.obj"
run_case "all triangles degenerate" 2 "degenerate" "$work/all_degenerate.stl"
run_case "some triangles degenerate (warning)" 0 "warning.*degenerate" "$work/some_degenerate.stl"
run_case "non-manifold edges (warning)" 0 "warning.*not manifold" "$work/non_manifold.stl"
run_case "footprint entirely off the part" 2 "entirely off" "$work/small.stl" --x-start 500 --x-end 600
run_case "mesh index out of range" 2 "mesh index" "$work/small.stl" --mesh-index 3
run_case "bad scale" 2 "scale" "$work/small.stl" --scale -2

if [ $failures -ne 0 ]; then echo "$failures bad-mesh checks failed"; exit 1; fi
echo "bad meshes: all checks passed"
