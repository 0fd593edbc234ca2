#!/usr/bin/env bash
# Parts as a user brings them from CAD: the paper's convex surface as a Bézier STEP face, as two STEP
# faces, as a multi-patch JSON part and as a NURBS JSON file plan to the same positions; a trimmed IGES
# face is cut around its hole and never touched inside it; plan, verify (motion and --simulate), compare,
# export and tessellate take any of them; bad CAD input is refused.
set -euo pipefail
: "${VCRF:?set VCRF to the vcrf binary}"
: "${WRITE_CAD:?set WRITE_CAD to vcrf_write_cad_samples}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$WRITE_CAD" "$work"

# 1. The same surface written four ways: the same positions (the paper's scheme, a coarse footprint).
coarse=(--positions-only --side-step 15 --forward-step 5 --no-lifts)
for part in convex.step convex_two_faces.step convex_split.json convex_bspline.json; do
  "$VCRF" plan --surface "$work/$part" "${coarse[@]}" --out "$work/$part.csv" 2> "$work/$part.err" > /dev/null ||
    { cat "$work/$part.err"; fail "plan on $part"; }
done
grep -q "unit: millimetre" "$work/convex.step.err" || { cat "$work/convex.step.err"; fail "the STEP part's unit is not reported"; }
grep -q "2 faces" "$work/convex_two_faces.step.err" || { cat "$work/convex_two_faces.step.err"; fail "the faces read are not reported"; }
python3 - "$work"/convex.step.csv "$work"/convex_two_faces.step.csv "$work"/convex_split.json.csv "$work"/convex_bspline.json.csv <<'PY'
import csv, math, sys
paths = sys.argv[1:]
rows = [list(csv.DictReader(open(p))) for p in paths]
assert len(rows[0]) > 100, len(rows[0])
worst = 0.0
for other, name in zip(rows[1:], paths[1:]):
    assert len(other) == len(rows[0]), (name, len(other), len(rows[0]))
    for a, b in zip(rows[0], other):
        assert a["kind"] == b["kind"], (name, a, b)
        if a["kind"] != "cut":
            continue
        d = math.dist([float(a[k]) for k in ("tip_x", "tip_y", "tip_z")], [float(b[k]) for k in ("tip_x", "tip_y", "tip_z")])
        t = abs(float(a["tilt_deg"]) - float(b["tilt_deg"]))
        worst = max(worst, d)
        assert d < 1e-5 and t < 1e-3, (name, a["pass"], a["index"], d, t)
print(f"ok   the same surface as one STEP face, two STEP faces, four JSON patches and a NURBS: tips within {worst:.1e} mm")
PY

# 2. Motion on a part of several faces: verify judges positions and motion, and the simulation.
# A window across both seams (x = 55.5, y = 91.5) keeps the run short.
window=(--x-start 35 --x-end 75 --y-start 70 --y-end 110)
"$VCRF" plan --surface "$work/convex_split.json" "${window[@]}" --side-step 10 --forward-step 3 --out "$work/split.json" -q
grep -q '"p1_face"' "$work/split.json" || fail "the JSON toolpath does not say which patch each contact is on"
"$VCRF" verify --toolpath "$work/split.json" --surface "$work/convex_split.json" --simulate > "$work/verify.txt" ||
  { cat "$work/verify.txt"; fail "verify of the multi-patch motion"; }
head -1 "$work/verify.txt" | grep -q PASSED || { cat "$work/verify.txt"; fail "multi-patch verdict"; }
echo "ok   multi-patch motion verified: $(head -1 "$work/verify.txt")"
# The same toolpath checked against the part as STEP faces: the same surface.
"$VCRF" verify --toolpath "$work/split.json" --surface "$work/convex_two_faces.step" > "$work/verify2.txt" ||
  { cat "$work/verify2.txt"; fail "verify against the STEP part"; }

# 3. A trimmed IGES face: the hole (radius 15 mm about (75, 75), a circle of radius 0.1 in the patch's
#    parameters, x = 150 u, y = 150 v) is never touched, and the motion verifies.
"$VCRF" plan --surface "$work/convex_holed.igs" --x-start 45 --x-end 105 --y-start 55 --y-end 95 --side-step 8 --forward-step 3 --out "$work/holed.csv" 2> "$work/holed.err" > /dev/null ||
  { cat "$work/holed.err"; fail "plan on the holed IGES part"; }
python3 - "$work/holed.csv" <<'PY'
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["kind"] == "cut"]
assert rows
nearest = min(math.hypot(float(r[k + "_x"]) - 75, float(r[k + "_y"]) - 75) for r in rows for k in ("p1", "p2") if r[k + "_x"])
assert nearest > 15 - 1e-3, nearest
print(f"ok   holed IGES part: {len(rows)} cuts, nearest contact {nearest:.4f} mm from the hole's centre (radius 15)")
PY
"$VCRF" verify --toolpath "$work/holed.csv" --surface "$work/convex_holed.igs" > "$work/verify3.txt" ||
  { cat "$work/verify3.txt"; fail "verify on the holed part"; }

# 4. --faces: only the second face of the two-face STEP part (u >= 0.37: x >= 55.5).
"$VCRF" plan --surface "$work/convex_two_faces.step" --faces 1 "${coarse[@]}" --out "$work/face1.csv" -q
python3 - "$work/face1.csv" <<'PY'
import csv, sys
xs = [float(r["p1_x"]) for r in csv.DictReader(open(sys.argv[1])) if r["kind"] == "cut" and r["p1_x"]]
assert xs and min(xs) >= 55.5 - 1e-6, min(xs)
print(f"ok   --faces 1: {len(xs)} contacts, all at x >= 55.5")
PY

# 5. compare, export and tessellate take any part.
"$VCRF" compare --surface "$work/convex_split.json" --with "$work/convex.step" --side-step 30 --forward-step 10 > "$work/compare.txt"
"$VCRF" export --toolpath "$work/split.json" --surface "$work/convex_split.json" --out-dir "$work/view" --no-map -q
[ -s "$work/view/surface.vtk" ] || fail "export wrote no surface"
"$VCRF" tessellate --surface "$work/convex_holed.igs" --spacing 3 --out "$work/holed.stl" > /dev/null
[ -s "$work/holed.stl" ] || fail "tessellate wrote nothing"
"$VCRF" plot --toolpath "$work/split.json" --surface "$work/convex_split.json" --passes 0,1 --grid 2 --out-dir "$work/plots" > /dev/null
[ -s "$work/plots/contacts.png" ] || fail "plot drew no contacts"
echo "ok   compare, export, plot and tessellate on CAD parts"

# 6. Bad CAD input: a clear message naming the file, exit 2, nothing written.
failures=0
set +e  # expect_refusal looks at each exit status itself
source "$(dirname "$0")/refusal.sh"
printf 'ISO-10303-21;\nthis is not a STEP file\n' > "$work/garbage.step"
: > "$work/empty.igs"
echo '{"type": "nurbs", "degree": [1, 1], "knots_u": [0, 0, 1, 0.5], "knots_v": [0, 0, 1, 1],
 "control_points": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1,0]]]}' > "$work/decreasing.json"
echo '{"type": "nurbs", "degree": [1, 1], "knots_u": [0, 0, 1, 1], "knots_v": [0, 0, 1, 1],
 "control_points": [[[0,0,0],[0,1,0]],[[1,0,0],[1,1,0]]], "weights": [[1, 0], [1, 1]]}' > "$work/zero_weight.json"
echo '{"type": "part", "patches": []}' > "$work/no_patches.json"
expect_refusal "corrupt STEP" "garbage.step" plan --surface "$work/garbage.step" --out "$work/out.csv"
expect_refusal "empty IGES" "empty.igs" plan --surface "$work/empty.igs" --out "$work/out.csv"
expect_refusal "decreasing knots" "knots_u" plan --surface "$work/decreasing.json" --out "$work/out.csv"
expect_refusal "zero weight" "weight" plan --surface "$work/zero_weight.json" --out "$work/out.csv"
expect_refusal "empty patch list" "patches" plan --surface "$work/no_patches.json" --out "$work/out.csv"
expect_refusal "face out of range" "2 faces" plan --surface "$work/convex_two_faces.step" --faces 5 --out "$work/out.csv"
expect_refusal "bad --faces" "--faces" plan --surface "$work/convex.step" --faces one --out "$work/out.csv"
[ "$failures" -eq 0 ] || fail "$failures refusals failed"
echo "cli_parts: all passed"
