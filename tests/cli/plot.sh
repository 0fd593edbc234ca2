#!/usr/bin/env bash
# vcrf plot writes valid, non-trivial PNGs; vcrf export writes VTK and PLY files whose header counts
# match their bodies; vcrf verify --simulate on the paper runs reports no gouge beyond the verifier's
# tolerance away from the part's edges on the concave surface, and within the documented chord bound
# (docs/simulation.md) on the convex and saddle ones.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" plan --surface saddle --out "$work/saddle.csv" --quiet
"$VCRF" plot --toolpath "$work/saddle.csv" --surface saddle --passes 0,4 --grid 1.5 --out-dir "$work/plots" --quiet
for png in contacts height_map; do
  f="$work/plots/$png.png"
  [ -s "$f" ] || fail "$png.png not written"
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$png.png is not a PNG"
  [ "$(stat -c %s "$f")" -gt 20000 ] || fail "$png.png is under 20 kB"
done
"$VCRF" plot --toolpath "$work/saddle.csv" --surface saddle --passes 99 --out-dir "$work/p2" --quiet 2> "$work/err.txt" \
  && fail "plot of a pass that does not exist succeeded"
grep -q "no pass 99" "$work/err.txt" || fail "no clear error for a pass that does not exist: $(cat "$work/err.txt")"
# One missing pass among existing ones is refused too, by name (not silently left out).
"$VCRF" plot --toolpath "$work/saddle.csv" --surface saddle --passes 0,20 --no-map --out-dir "$work/p4" --quiet \
  2> "$work/err.txt" && fail "plot of passes 0,20 succeeded: pass 20 does not exist"
grep -q "no pass 20" "$work/err.txt" || fail "pass 20 not named: $(cat "$work/err.txt")"
VCRF_PYTHON=/nonexistent/python "$VCRF" plot --toolpath "$work/saddle.csv" --out-dir "$work/p3" --no-map 2> "$work/err.txt" \
  && fail "plot without python succeeded"
grep -q "matplotlib" "$work/err.txt" || fail "no clear error when python/matplotlib is missing"

"$VCRF" export --toolpath "$work/saddle.csv" --surface saddle --grid 1.5 --out-dir "$work/exp" --quiet
for name in surface axes contacts tools height_map; do
  vtk="$work/exp/$name.vtk" ply="$work/exp/$name.ply"
  head -1 "$vtk" | grep -q "# vtk DataFile" || fail "$name.vtk header"
  points=$(awk '/^POINTS /{print $2}' "$vtk")
  [ "$points" -gt 0 ] || fail "$name.vtk has no points"
  vertices=$(awk '/^element vertex /{print $3}' "$ply")
  [ "$vertices" = "$points" ] || fail "$name: $points VTK points but $vertices PLY vertices"
  cells=$(awk '/^element (face|edge) /{n+=$3} END{print n+0}' "$ply")
  body=$(awk 'f{n++} /^end_header$/{f=1} END{print n}' "$ply")
  [ "$body" -eq $((vertices + cells)) ] || fail "$name.ply body has $body lines, header says $((vertices + cells))"
done

# The height map's PLY is coloured: many distinct colours, not every vertex white.
colours=$(awk -v n="$(awk '/^element vertex /{print $3}' "$work/exp/height_map.ply")" \
  'f && k < n {c[$(NF-2) " " $(NF-1) " " $NF] = 1; k++} /^end_header$/{f=1} END{print length(c)}' "$work/exp/height_map.ply")
[ "$colours" -gt 50 ] || fail "height_map.ply has $colours distinct vertex colours"
echo "height_map.ply: $colours distinct colours"

for surface in convex concave saddle; do
  "$VCRF" plan --surface "$surface" --out "$work/$surface.csv" --quiet
  "$VCRF" verify --toolpath "$work/$surface.csv" --surface "$surface" --simulate --grid 1 > "$work/sim.txt"
  gouge=$(awk '/inside the part/{f=1} f && /largest gouge/{print ($3=="none:" ? 0 : $3); exit}' "$work/sim.txt")
  bound=0.001; [ "$surface" = concave ] || bound=0.003
  [[ "$gouge" =~ ^[0-9.eE+-]+$ ]] || { cat "$work/sim.txt"; fail "$surface: no interior gouge line in the report"; }
  awk -v g="$gouge" -v b="$bound" 'BEGIN{exit !(g + 0 <= b + 0)}' || { cat "$work/sim.txt"; fail "$surface: interior gouge $gouge mm > $bound"; }
  echo "$surface: interior gouge $gouge mm (bound $bound)"
done
# Bad options are refused before anything is written.
if "$VCRF" export --toolpath "$work/convex.csv" --surface convex --out-dir "$work/bad-export" --grid 0 2> /dev/null; then
  fail "export accepted --grid 0"
fi
[ ! -e "$work/bad-export" ] || fail "a refused export left $(ls "$work/bad-export" | tr '\n' ' ')"
if "$VCRF" export --toolpath "$work/convex.csv" --surface convex --out-dir "$work/bad-export" --axis-length nan 2> /dev/null; then
  fail "export accepted --axis-length nan"
fi
[ ! -e "$work/bad-export" ] || fail "a refused export left a directory"
echo "plot, export and simulate: all checks passed"
