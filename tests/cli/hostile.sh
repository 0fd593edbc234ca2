#!/usr/bin/env bash
# The hostile probe's findings (issue 10), as a user meets them on the command line: each is refused with a
# message naming the problem (exit 2, no output left behind) or now finishes correctly. The sanitizer run
# (scripts/test-sanitized.sh) runs this script too, so a crash, a leak or undefined behaviour on these
# inputs fails it.
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

source "$(dirname "$0")/refusal.sh"

# expect_success NAME SECONDS ARGS...: vcrf must exit 0 within SECONDS (the probe's hangs).
expect_success() {
  local name=$1 seconds=$2
  shift 2
  timeout "$seconds" "$VCRF" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL $name: exit $rc (124: still running after ${seconds} s)"; cat "$work/stderr"; failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}

ply() {  # ply FILE "FACE LINE": three vertices, one face
  printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n40 0 0\n0 40 0\n%s\n' "$2" > "$1"
}
ply "$work/index9.ply" "3 0 1 9"
ply "$work/negative.ply" "3 0 -5 2"
ply "$work/huge.ply" "3 0 1 4000000000"
ply "$work/truncated.ply" "3 0 1"
printf 'OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/claims.off"
printf 'OFF\n4 3 0\n0 0 0\n40 0 0\n0 40 0\n40 40 0\n4 0 1 3 2\n' > "$work/faces.off"
printf 'OFF\n4 1 0\n0 0 0\n40 0 0\n0 40 0\n3 0 1 2\n' > "$work/verts.off"
printf '{"type": "bezier", "control_points": [[[0,0,0],[100,0,1e300]],[[0,100,0],[100,100,0]]]}' > "$work/far.json"

for cmd in plan verify; do
  args=(--surface)
  [ $cmd = plan ] && out=(--out "$work/out.csv") || out=(--toolpath "$work/none.csv")
  expect_refusal "$cmd: PLY face index 9 on 3 vertices" "names vertex 9" $cmd "${args[@]}" "$work/index9.ply" "${out[@]}"
done
expect_refusal "PLY negative face index" "names vertex -5" plan --surface "$work/negative.ply" --out "$work/out.csv"
expect_refusal "PLY huge face index" "names vertex 4000000000" plan --surface "$work/huge.ply" --out "$work/out.csv"
expect_refusal "PLY truncated face" "truncated" plan --surface "$work/truncated.ply" --out "$work/out.csv"
expect_refusal "OFF of 45 bytes claiming 2e9 vertices" "claims 2000000000 vertices" plan --surface "$work/claims.off" --out "$work/out.csv"
expect_refusal "OFF claiming more faces than it holds" "truncated" plan --surface "$work/faces.off" --out "$work/out.csv"
expect_refusal "OFF truncated vertices" "truncated" plan --surface "$work/verts.off" --out "$work/out.csv"
expect_refusal "Bezier coordinate 1e300" "too far out" plan --surface "$work/far.json" --out "$work/out.csv"
expect_refusal "compare: PLY face index 9" "names vertex 9" compare --surface convex --with "$work/index9.ply"

# Options.
expect_refusal "extra positional argument" "unexpected argument 'extra.csv'" plan --out "$work/out.csv" extra.csv
expect_refusal "--starts 1e9" "starts per search" plan --starts 1000000000 --out "$work/out.csv"
expect_refusal "--sample-spacing 8 mm" "too coarse for this cutter" plan --sample-spacing 8 --out "$work/out.csv"
expect_refusal "--sample-spacing 1e-300" "40 million samples" plan --sample-spacing 1e-300 --out "$work/out.csv"
expect_refusal "huge radii" "radii" plan --ro 1e200 --ri 1e200 --out "$work/out.csv"

# Toolpath files.
cat > "$work/pass.json" <<'JSON'
{"positions": [{"pass": 1e20, "index": 0, "kind": "cut", "status": "two-contacts", "footprint": [0, 0],
  "tip": [0, 0, 90], "axis": [0, 0, 1], "drop_z": 0, "tilt_deg": 0, "p1": null, "p2": null}]}
JSON
expect_refusal "JSON toolpath pass 1e20" "'pass' must be an integer" verify --toolpath "$work/pass.json"

# Machine files: a name with a newline would inject lines into the G-code.
"$VCRF" plan --x-start 70 --x-end 80 --y-start 70 --y-end 80 --side-step 5 --forward-step 5 --out "$work/small.csv" -q 2> /dev/null
cat > "$work/machine.json" <<'JSON'
{"name": "mill\nM30\n%", "family": "table-table-ac", "tool_length_mm": 100,
 "tilt_axis_point_mm": [0, 0, 0], "c_axis_point_mm": [0, 0, 0], "part_origin_mm": [0, 0, 0],
 "limits": {"X": [-500, 500], "Y": [-500, 500], "Z": [-500, 500], "A": [-90, 90], "C": [-720, 720]},
 "feeds": {"cut_mm_per_min": 500}, "safe_z_mm": 300}
JSON
expect_refusal "machine name with a newline" "one line" post --toolpath "$work/small.csv" --machine "$work/machine.json" --out "$work/out.nc"

# The hang: the paper's convex part lifted by 1000 mm; verify --simulate, export and plot must finish.
python3 - "$work/lifted.json" <<'PY'
import json, sys
z = [[80, 90, 90, 80], [90, 105, 105, 90], [90, 105, 105, 90], [80, 90, 90, 80]]
net = [[[50.0 * i, 50.0 * j, z[i][j] + 1000] for j in range(4)] for i in range(4)]
json.dump({"type": "bezier", "control_points": net}, open(sys.argv[1], "w"))
PY
# (Two short passes: the hang was in each position's entry height, whatever the toolpath's size; the
# sanitized run takes 20-40x the Release time on the simulation.)
expect_success "plan on the part lifted 1000 mm" 300 plan --surface "$work/lifted.json" --x-start 60 --x-end 70 \
  --y-start 60 --y-end 70 --side-step 10 --forward-step 5 --out "$work/lifted.csv" -q
expect_success "verify --simulate 1000 mm up" 300 verify --surface "$work/lifted.json" --toolpath "$work/lifted.csv" --simulate
expect_success "export 1000 mm up" 300 export --surface "$work/lifted.json" --toolpath "$work/lifted.csv" --out-dir "$work/view" -q

# Loops that stepped in floating point (issue 10 item 8), each reached from the command line:
# - the stations of a pass were allocated whatever their count: --overhang 1e9 asked evenly_spaced for
#   1e9 stations (2.1 GB and std::bad_alloc after 50 s under a 4 GB limit); now refused at once.
expect_refusal "--overhang 1e9: more stations than a footprint may have" "more than 5e+07" plan --overhang 1e9 --out "$work/out.csv"
# - the lowest point along a mesh edge, by golden section `while (b - a > tol)`: with --drop-tolerance
#   1e-13 the tolerance on [0, 1] fell below the spacing of doubles and the bracket stopped shrinking
#   (no end after 120 s); now at most kMaxGoldenSectionSteps.
expect_success "mesh plan with --drop-tolerance 1e-13 ends" 120 plan --surface "$(dirname "$0")/../../meshes/convex-coarse.stl" \
  --positions-only --x-start 70 --x-end 72 --y-start 70 --y-end 72 --side-step 2 --forward-step 2 --drop-tolerance 1e-13 \
  --tilt-tolerance 1e-13 --threads 1 --out "$work/mesh_tol.csv" -q
# - the side step bracketed by safeguarded false position `while (fail - ok > tolerance)`: with
#   --scallop-step-tolerance 1e-300 no end after 300 s; now it ends when doubles cannot split the bracket.
expect_success "--scallop-step-tolerance 1e-300 ends" 300 plan --x-start 60 --x-end 68 --y-start 60 --y-end 64 --scallop 0.05 \
  --scallop-step-tolerance 1e-300 --threads 1 --out "$work/scallop_tol.csv" -q

if [ $failures -ne 0 ]; then echo "$failures hostile-input case(s) failed"; exit 1; fi
echo "all hostile-input cases passed"
