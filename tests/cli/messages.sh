#!/usr/bin/env bash
# What a new user reads: --help defaults as typed, threads as the process may use, messages that name
# the actual problem, numbers with significant digits.
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# --help shows defaults as a user would type them: 0.2, not 0.20000000000000001.
for cmd in plan verify sweep compare plot export post bench; do
  "$VCRF" $cmd --help > "$work/help.txt" || fail "$cmd --help"
  if grep -E '\(=[-0-9.]*[0-9]{12,}' "$work/help.txt"; then fail "$cmd --help shows a binary expansion"; fi
done
grep -q -- '--sample-spacing arg (=0.2)' <("$VCRF" verify --help) && ok "verify --help: --sample-spacing (=0.2)" \
  || fail "verify --help does not show --sample-spacing (=0.2)"
grep -q -- '--max-tilt arg (=60)' <("$VCRF" plan --help) && ok "plan --help: --max-tilt (=60)" || fail "plan --help: --max-tilt"

# Threads: 0 means the CPUs this process may run on (taskset -c 0: one).
if command -v taskset > /dev/null; then
  taskset -c 0 "$VCRF" plan --x-end 18 --out "$work/p.csv" > "$work/plan.txt" || fail "plan under taskset"
  grep -q "(.*, 1 thread)" "$work/plan.txt" && ok "taskset -c 0: $(grep 'time' "$work/plan.txt")" \
    || fail "under taskset -c 0 plan did not use 1 thread: $(grep time "$work/plan.txt")"
else
  echo "skip taskset: not installed"
fi

# post --out with an extension it cannot tell: says so, does not talk about csv.
"$VCRF" plan --quiet --positions-only --x-end 0 --out "$work/path.csv"
"$VCRF" post --toolpath "$work/path.csv" --out "$work/x.txt" 2> "$work/err.txt"
rc=$?
{ [ $rc -eq 2 ] && grep -q "cannot tell the format from --out" "$work/err.txt" && ! grep -q csv "$work/err.txt"; } \
  && ok "post --out x.txt: $(cat "$work/err.txt")" || fail "post --out x.txt (exit $rc): $(cat "$work/err.txt")"

# verify -q: what its help says it prints.
"$VCRF" verify --help | grep -q "print only PASS or FAIL" || fail "verify --help on -q"
[ "$("$VCRF" verify --toolpath "$work/path.csv" --positions-only -q)" = PASS ] && ok "verify -q prints PASS" || fail "verify -q"

# Simulation: a clearance is written with significant digits, never as 0.000000.
"$VCRF" verify --toolpath "$work/path.csv" --positions-only --simulate --grid 2 > "$work/sim.txt" || fail "verify --simulate"
if grep -q "at least 0.000000" "$work/sim.txt"; then fail "at least 0.000000 mm"; else ok "no 0.000000 clearance"; fi

# The default footprint of a mesh (--positions-only: the paper's scheme) is its XY bounds: passes at x = 0 and 3 on the 3 mm sphere (the
# vertical lines at its rim miss it, so the samples alone would give 1 and 2), and a warning that the
# 25.4 mm tool is larger than the part.
if [ -n "${MESHES:-}" ]; then
  sphere="$MESHES/third-party/sphereWithHole.stl"
  "$VCRF" plan --surface "$sphere" --positions-only --side-step 1 --out "$work/sphere.csv" > /dev/null 2> "$work/sphere.err" || fail "plan sphere"
  xs=$(awk -F, 'NR > 1 && $3 == "cut" {print $4}' "$work/sphere.csv" | sort -un | tr '\n' ' ')
  [ "$xs" = "0 1 2 3 " ] && ok "sphere footprint passes at x = $xs" || fail "sphere footprint passes at x = $xs, expected 0 1 2 3"
  grep -q "larger than the part" "$work/sphere.err" && ok "sphere: tool larger than the part" || fail "no tool-size warning"
fi

if [ $failures -ne 0 ]; then echo "$failures message checks failed"; exit 1; fi
echo "messages: all checks passed"
