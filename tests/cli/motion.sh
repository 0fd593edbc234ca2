#!/usr/bin/env bash
# vcrf plan as motion, as a user runs it: a part turned by 30 degrees about z (no cut row off it, no
# tool rolling over its edge, every segment linked), a boundary polygon, a raster angle, and the
# provenance that makes other commands refuse a toolpath planned for another cutter.
set -euo pipefail
: "${VCRF:?set VCRF to the vcrf binary}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The paper's convex patch turned by 30 degrees about z.
python3 - "$work/turned.json" <<'PY'
import json, math, sys
z = [[80, 90, 90, 80], [90, 105, 105, 90], [90, 105, 105, 90], [80, 90, 90, 80]]
a = math.radians(30)
net = [[[50 * i * math.cos(a) - 50 * j * math.sin(a), 50 * i * math.sin(a) + 50 * j * math.cos(a), z[i][j]]
        for j in range(4)] for i in range(4)]
json.dump({"type": "bezier", "control_points": net}, open(sys.argv[1], "w"))
PY

# Checks a motion toolpath: every cut inside the turned square (contacts strictly, footprints up to
# 1e-6) and inside the boundary,
# cut rows only between an approach and a retract, link rows in the order retract, rapid, approach,
# and the largest tilt and axis step printed for the log.
check() {
  python3 - "$@" <<'PY'
import csv, math, sys
path, turn, polygon = sys.argv[1], float(sys.argv[2]), sys.argv[3]
a = -math.radians(turn)
def inside_square(x, y, slack):
    u, v = math.cos(a) * x - math.sin(a) * y, math.sin(a) * x + math.cos(a) * y
    return -slack < u < 150 + slack and -slack < v < 150 + slack
poly = [tuple(map(float, p.split(","))) for p in polygon.split(";")] if polygon else []
def inside_polygon(x, y):
    inside = False
    for (ax, ay), (bx, by) in zip(poly, poly[-1:] + poly[:-1]):
        if (ay > y) != (by > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            inside = not inside
    return inside
rows = list(csv.DictReader(open(path)))
bad = []
prev = None
worst_step = worst_tilt = 0
for k, r in enumerate(rows):
    kind = r["kind"]
    if kind == "cut":
        if not r["p1_x"]:
            bad.append(f"row {k}: a cut row without a contact")
        for c in ("p1", "p2"):
            if r[c + "_x"] and not inside_square(float(r[c + "_x"]), float(r[c + "_y"]), -1e-5):
                bad.append(f"row {k}: {c} on or off the part's edge")
        fx, fy = float(r["fx"]), float(r["fy"])
        if not inside_square(fx, fy, 1e-6):
            bad.append(f"row {k}: the footprint is off the part")
        if poly and not inside_polygon(fx, fy) and not inside_polygon(fx * (1 - 1e-9), fy * (1 - 1e-9)):
            bad.append(f"row {k}: the footprint is outside the boundary")
        if prev["kind"] not in ("cut", "approach"):
            bad.append(f"row {k}: a cut after a {prev['kind']}")
        if prev["kind"] == "cut":
            d = sum(float(prev["axis_" + c]) * float(r["axis_" + c]) for c in "xyz")
            worst_step = max(worst_step, math.degrees(math.acos(max(-1.0, min(1.0, d)))))
        worst_tilt = max(worst_tilt, abs(float(r["tilt_deg"])))
    elif kind in ("retract", "rapid", "approach"):
        expected = {"retract": ("cut",), "rapid": ("retract", None), "approach": ("rapid",)}[kind]
        if (prev["kind"] if prev else None) not in expected:
            bad.append(f"row {k}: a {kind} after a {prev['kind'] if prev else 'start'}")
    else:
        bad.append(f"row {k}: kind {kind} in a motion toolpath")
    prev = r
if worst_step > 2.5 + 1e-6:
    bad.append(f"an axis step of {worst_step:.3f} deg, above the default --max-axis-step 2.5")
if rows[-1]["kind"] != "retract":
    bad.append("the program does not end with a retract")
print(f"{path}: {len(rows)} rows, largest tilt {worst_tilt:.2f} deg, largest axis step {worst_step:.2f} deg")
if bad:
    print("\n".join(bad[:10]))
    sys.exit(1)
PY
}

"$VCRF" plan --surface "$work/turned.json" --out "$work/turned.csv" --threads 2 > "$work/plan.txt" || fail "plan on the turned part"
grep -q "0 off the part" "$work/plan.txt" || fail "stations off the turned part were planned"
check "$work/turned.csv" 30 "" || fail "the turned part's toolpath"
"$VCRF" verify --toolpath "$work/turned.csv" --surface "$work/turned.json" > "$work/verify.txt" \
  || { cat "$work/verify.txt"; fail "verify on the turned part"; }

# A raster angle and a boundary polygon.
polygon='20,20;130,40;60,120'
"$VCRF" plan --surface "$work/turned.json" --raster-angle -20 --side-step 8 --boundary "$polygon" \
  --out "$work/bounded.csv" --threads 2 --quiet || fail "plan with a boundary"
check "$work/bounded.csv" 30 "$polygon" || fail "the bounded toolpath"
printf '# the same triangle\n20,20\n130,40\n60,120\n' > "$work/boundary.txt"
"$VCRF" plan --surface "$work/turned.json" --raster-angle -20 --side-step 8 --boundary-file "$work/boundary.txt" \
  --out "$work/bounded2.csv" --threads 2 --quiet || fail "plan with a boundary file"
cmp -s "$work/bounded.csv" "$work/bounded2.csv" || fail "--boundary and --boundary-file differ"
if "$VCRF" plan --boundary '1,2;3' --out "$work/x.csv" 2> "$work/err.txt"; then fail "a bad polygon was accepted"; fi
grep -q "is not 'x,y'" "$work/err.txt" || fail "bad polygon message: $(cat "$work/err.txt")"

# Provenance: a JSON toolpath knows its cutter; verify and post refuse another.
"$VCRF" plan --out "$work/paper.json" --quiet
for command in "verify --toolpath $work/paper.json" "post --toolpath $work/paper.json --out $work/p.apt" \
    "export --toolpath $work/paper.json --out-dir $work/view"; do
  status=0
  $VCRF $command --ro 5 > /dev/null 2> "$work/err.txt" || status=$?
  [ "$status" -eq 2 ] || fail "$command with another cutter: exit $status, expected 2"
  grep -q "planned for the torus Ro 6.7 mm, Ri 6 mm cutter" "$work/err.txt" || fail "$command: $(cat "$work/err.txt")"
done
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
p = d['provenance']
assert p['cutter'] == {'model': 'torus', 'ro_mm': 6.7, 'ri_mm': 6.0}, p['cutter']
assert p['surface'] == 'convex' and p['units'] == 'mm' and p['options']['side-step'] == '18', p
" "$work/paper.json" || fail "provenance in the JSON"
echo "motion CLI checks passed"
