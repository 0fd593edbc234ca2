#!/usr/bin/env bash
# A mesh planned on its smooth model (the paper's positions, --positions-only: contacts, not the motion): vcrf plan reports the mesh's deviation from the model, and
# vcrf verify --contact-tolerance auto accepts the contact gap that deviation allows (and nothing else:
# the gouge tolerance is unchanged).
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
MESHES=${MESHES:?set MESHES to the meshes folder of the repository}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mesh="$MESHES/saddle-fine.stl"
"$VCRF" plan --surface "$mesh" --positions-only --mesh-model smooth --x-end 36 --out "$work/smooth.csv" > "$work/plan.txt" 2> /dev/null \
  || fail "plan on the smooth model"
cat "$work/plan.txt"
deviation=$(awk '/mesh vs model/{print $4}' "$work/plan.txt")
[[ "$deviation" =~ ^[0-9.eE+-]+$ ]] || fail "plan does not report the mesh's deviation from its model"
# The 150 x 150 saddle mesh deviates from its model by a few um, not by the 30 x 30's hundredths.
awk -v d="$deviation" 'BEGIN{exit !(d > 1e-4 && d < 0.01)}' || fail "deviation $deviation mm out of range"

"$VCRF" verify --toolpath "$work/smooth.csv" --surface "$mesh" --positions-only > "$work/plain.txt"
rc=$?
off=$(grep "contacts off" "$work/plain.txt")
echo "plain verify: exit $rc, $off"
"$VCRF" verify --toolpath "$work/smooth.csv" --surface "$mesh" --positions-only --contact-tolerance auto > "$work/auto.txt" \
  || { cat "$work/auto.txt"; fail "verify --contact-tolerance auto failed"; }
head -3 "$work/auto.txt"
grep -q "^contact tolerance auto: .*deviation from its smooth model, $deviation mm" "$work/auto.txt" \
  || fail "verify's auto tolerance does not use the deviation plan printed ($deviation mm)"
# Not a number and not auto: refused.
"$VCRF" verify --toolpath "$work/smooth.csv" --surface "$mesh" --positions-only --contact-tolerance often 2> "$work/err.txt"
[ $? -eq 2 ] && grep -q "number of mm or auto" "$work/err.txt" || fail "a bad --contact-tolerance: $(cat "$work/err.txt")"
echo "smooth model tolerance: all checks passed"
