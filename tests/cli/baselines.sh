#!/usr/bin/env bash
# vcrf baselines --quick as a user runs it: a row per baseline on screen and in the JSON, each row's
# numbers consistent with the geometry it claims (the ball's steps within its closed form's range, the
# uniform search's bracket, the scallop-driven ridge at or below the target), and bad options refused.
set -euo pipefail
: "${VCRF:?set VCRF to the vcrf binary}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" baselines --quick --json "$work/b.json" > "$work/b.txt" || { cat "$work/b.txt"; fail "baselines --quick"; }
cat "$work/b.txt"
for label in "(a) tool kept vertical" "(b) today's orientation, best uniform" "(c) today's orientation, scallop-driven" "(c') curvature-matched orientation" "(c*) widest strip" "(d) ball-end mill"; do
  grep -qF "$label" "$work/b.txt" || fail "no row '$label'"
done
grep -q "^wall time" "$work/b.txt" || fail "no wall time"
python3 - "$work/b.json" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "vcrf-baselines" and d["options"]["quick"] is True, d["options"]
rows = {r["row"]: r for r in d["results"]}
assert sorted(rows) == ["ball", "matched-adaptive", "today-adaptive", "today-uniform", "vertical", "widest-adaptive"], sorted(rows)
H, R = 0.05, 12.7
for r in rows.values():
    assert r["part"] == "convex-strip" and r["target_mm"] == H and r["passes"] >= 2, r
    assert r["cutting_length_mm"] > 10 * r["passes"], r
    assert r["seconds"] >= 0 and abs(r["pass_offsets_mm"][0] - 50) < 1e-3 and abs(r["pass_offsets_mm"][-1] - 90) < 1e-3, r
for name in ("vertical", "today-adaptive", "today-uniform", "matched-adaptive", "widest-adaptive"):
    assert rows[name]["ridge_max_mm"] <= H, rows[name]
u = rows["today-uniform"]
assert u["held"] and 0 < u["uniform_step_mm"] <= 2 * (6.7 + 6.0), u
assert u["uniform_failing_step_mm"] is None or u["uniform_failing_step_mm"] - u["uniform_step_mm"] <= 0.1 + 1e-9, u
assert u["search_start_mm"] == rows["today-adaptive"]["inner_step_min_mm"], (u["search_start_mm"], rows["today-adaptive"])
# The ball's steps: no wider than on a plane (2 sqrt(R^2 - (R - H)^2)), the convex patch bends them
# down by a few per cent only (its cross curvature is about 0.004 / mm).
plane = 2 * math.sqrt(R * R - (R - H) ** 2)
b = rows["ball"]
assert 0.9 * plane <= b["inner_step_min_mm"] <= b["inner_step_max_mm"] <= plane + 1e-9, (b, plane)
# Tilting pays: the vertical tool needs more passes than today's two-contact orientation.
assert rows["vertical"]["passes"] > rows["today-adaptive"]["passes"], rows
# The widest strip is the better of the two orientations' plans: one of them, never more passes.
w, c, m = rows["widest-adaptive"], rows["today-adaptive"], rows["matched-adaptive"]
kept = m if w["planner_kept"] == 0 else c
assert w["passes"] == kept["passes"] and w["passes"] <= max(c["passes"], m["passes"]), (w, c, m)
assert w["pass_offsets_mm"] == kept["pass_offsets_mm"], (w, kept)
print("baselines JSON: ok")
PY
for args in "--quick --parts convex" "--targets -1" "--rows nothing" "--y-band 5" "--parts convex-strip --y-band 1,2"; do
  set +e
  "$VCRF" baselines $args > /dev/null 2> "$work/err.txt"
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "baselines $args should exit 2, got $rc"
  [ -s "$work/err.txt" ] || fail "baselines $args: no message"
done
echo "baselines.sh: OK"
