#!/usr/bin/env bash
# Meshes end to end: plan and verify on STL (binary, ASCII), OBJ and PLY, a third-party mesh, the
# mesh-versus-patch comparison, and a mesh of a million triangles.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
MODELS=/usr/share/assimp/models  # Debian's assimp-testmodels
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
small=(--side-step 36 --forward-step 6)

plan_and_verify() {  # plan_and_verify NAME SURFACE [options...]
  local name=$1 surface=$2
  shift 2
  "$VCRF" plan --surface "$surface" --out "$work/$name.csv" "$@" > "$work/plan.txt" 2> "$work/plan.err" \
    || { cat "$work/plan.err"; fail "$name: plan"; }
  local verify_opts=()
  for a in "$@"; do if [ "$a" = --positions-only ]; then verify_opts+=("$a"); fi; done
  "$VCRF" verify --toolpath "$work/$name.csv" --surface "$surface" $(printf '%s\n' "$@" | grep -A1 -e '--scale' | tr '\n' ' ') \
    "${verify_opts[@]}" \
    > "$work/verify.txt" || { cat "$work/verify.txt"; fail "$name: verify"; }
  echo "$name: $(grep -E 'two contacts' "$work/plan.txt" | tr -s ' '); $(head -1 "$work/verify.txt")"
}

for fmt in stl stl-ascii obj; do
  "$VCRF" tessellate --surface saddle --cells 60 --format "$fmt" --out "$work/saddle-$fmt.mesh.$([ "$fmt" = obj ] && echo obj || echo stl)" > /dev/null
done
plan_and_verify saddle-stl "$work/saddle-stl.mesh.stl" "${small[@]}"
# The same mesh in the text formats: its positions (the motion is the binary STL's above).
plan_and_verify saddle-stl-ascii "$work/saddle-stl-ascii.mesh.stl" "${small[@]}" --positions-only
plan_and_verify saddle-obj "$work/saddle-obj.mesh.obj" "${small[@]}" --positions-only
plan_and_verify third-party-sphere "$ROOT/meshes/third-party/sphereWithHole.stl" --scale 20 --side-step 6 --forward-step 3
plan_and_verify third-party-ply "$MODELS/PLY/Wuson.ply" --scale 40 --side-step 9 --forward-step 4

# The mesh of a surface converges to the surface: compare the shipped coarse and fine meshes.
"$VCRF" compare --surface concave --with "$ROOT/meshes/concave-coarse.stl" --with "$ROOT/meshes/concave-fine.stl" \
  "${small[@]}" --csv "$work/compare.csv" > "$work/compare.txt"
cat "$work/compare.txt"
order=$(awk '/concave-fine.stl/ {print $(NF-2)}' "$work/compare.txt")
awk -v o="$order" 'BEGIN { exit !(o > 1.6 && o < 2.6) }' || fail "mesh-to-patch drop difference does not shrink quadratically (order $order)"
[ "$(wc -l < "$work/compare.csv")" -gt 40 ] || fail "compare CSV"

# The smooth model of the mesh: no gouge of the mesh itself at 1e-6 mm (the second contact is within the
# mesh's deviation from the smooth model), and the final tip converges to the patch's, tilt included.
"$VCRF" plan --surface "$ROOT/meshes/saddle-fine.stl" --mesh-model smooth "${small[@]}" --out "$work/smooth.csv" \
  > /dev/null 2>&1 || fail "plan --mesh-model smooth"
"$VCRF" verify --toolpath "$work/smooth.csv" --surface "$ROOT/meshes/saddle-fine.stl" --tolerance 1e-6 \
  --contact-tolerance 0.01 --positions-only > "$work/verify.txt" 2> /dev/null || { cat "$work/verify.txt"; fail "smooth model: verify"; }
# and its motion within the default tolerance (the chordal tolerance the planner held)
"$VCRF" verify --toolpath "$work/smooth.csv" --surface "$ROOT/meshes/saddle-fine.stl" \
  --contact-tolerance 0.01 > "$work/verify.txt" 2> /dev/null || { cat "$work/verify.txt"; fail "smooth model: verify the motion"; }
"$VCRF" compare --surface saddle --with "$ROOT/meshes/saddle-coarse.stl" --with "$ROOT/meshes/saddle-fine.stl" \
  --mesh-model smooth "${small[@]}" --csv "$work/smooth-compare.csv" > "$work/compare.txt" 2> /dev/null
cat "$work/compare.txt"
# Mean tilt difference (column d_tilt_deg) for the coarse and the fine mesh: five times finer, at least 3x smaller.
means=$(awk -F, 'NR > 1 { n[$1]++; s[$1] += $7 } END { for (k in n) print k, s[k] / n[k] }' "$work/smooth-compare.csv")
echo "$means"
coarse=$(echo "$means" | awk '/coarse/ {print $2}'); fine=$(echo "$means" | awk '/fine/ {print $2}')
awk -v c="$coarse" -v f="$fine" 'BEGIN { exit !(f < c / 3) }' || fail "smooth model: tilt does not converge ($coarse -> $fine deg)"

# A million triangles: loads and plans the paper footprint; the summary reports the peak memory.
"$VCRF" tessellate --surface convex --cells 708 --out "$work/million.stl" | tee "$work/tess.txt"
grep -q "1002528 triangles" "$work/tess.txt" || fail "expected 1002528 triangles"
"$VCRF" plan --surface "$work/million.stl" --positions-only --out "$work/million.csv" > "$work/plan.txt" 2> /dev/null || fail "plan on 1M triangles"
grep -E "positions|two contacts|time|peak memory" "$work/plan.txt"
grep -q "760 cut" "$work/plan.txt" || fail "the million-triangle plan is not the 760-position footprint"
peak=$(awk '/peak memory/ {print $3}' "$work/plan.txt")
awk -v p="$peak" 'BEGIN { exit !(p < 512) }' || fail "peak memory $peak MB for a million triangles (about 290 expected)"
echo "meshes end to end: all checks passed"
