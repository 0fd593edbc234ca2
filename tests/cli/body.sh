#!/usr/bin/env bash
# The cutter's body, shank and holder on the command line (docs/cutters.md, "The tool body"): bad values
# refused with exit 2; a pin inside the ring of inserts refused by plan (status body-collision, a warning)
# and found by verify (exit 1, naming the cylinder); the paper's plan unchanged by the default body.
set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
source "$(dirname "$0")/refusal.sh"
fail() { echo "FAIL $1"; failures=$((failures + 1)); }

# A 60 x 60 mm plane at z = 0 with a pin 0.8 x 0.8 mm and 20 mm high at the origin (top and four walls).
{
  echo "v -30 -30 0"; echo "v 30 -30 0"; echo "v 30 30 0"; echo "v -30 30 0"
  echo "f 1 2 3"; echo "f 1 3 4"
  for z in 0 20; do echo "v -0.4 -0.4 $z"; echo "v 0.4 -0.4 $z"; echo "v 0.4 0.4 $z"; echo "v -0.4 0.4 $z"; done
  echo "f 9 10 11"; echo "f 9 11 12"
  for k in 0 1 2 3; do
    a=$((5 + k)); c=$((5 + (k + 1) % 4))
    echo "f $a $c $((c + 4))"; echo "f $a $((c + 4)) $((a + 4))"
  done
} > "$work/pin.obj"

expect_refusal body_face_negative "body face" plan --surface "$work/pin.obj" --body-face -1 --out "$work/out.csv"
expect_refusal body_face_above_ri "body face" plan --surface "$work/pin.obj" --body-face 7 --out "$work/out.csv"
expect_refusal body_face_word "body-face" plan --surface "$work/pin.obj" --body-face high --out "$work/out.csv"
expect_refusal body_length_zero "body length" plan --surface "$work/pin.obj" --body-length 0 --out "$work/out.csv"
expect_refusal shank_on_endless_body "body-length" plan --surface "$work/pin.obj" --shank 20,40 --out "$work/out.csv"
expect_refusal holder_one_number "holder" plan --surface "$work/pin.obj" --body-length 10 --holder 50 --out "$work/out.csv"
expect_refusal holder_negative "holder" plan --surface "$work/pin.obj" --body-length 10 --holder -50,40 --out "$work/out.csv"
expect_refusal shank_absurd "shank" verify --toolpath "$work/none.csv" --surface "$work/pin.obj" --body-length 10 --shank 1e6,40

# The paper's scheme over the pin: the positions above it carry the status, by name, in the JSON.
"$VCRF" plan --surface "$work/pin.obj" --positions-only --x-start -10 --x-end 10 --side-step 10 --forward-step 2 \
  --out "$work/pin.json" > "$work/plan.out" 2> "$work/plan.err" || fail "positions-only plan over the pin: exit $?"
grep -q '"body-collision"' "$work/pin.json" || fail "no body-collision status in the positions-only JSON"
grep -q "body, shank or holder would meet the part" "$work/plan.err" || fail "plan printed no body warning: $(cat "$work/plan.err")"
grep -q '"body-face": "ri"' "$work/pin.json" || fail "the body options are not in the JSON's provenance"
# ... post refuses to write a program of it (exit 2, nothing written) ...
expect_refusal post_body_collision "body-collision" post --toolpath "$work/pin.json" --out "$work/out.apt"
# ... and it is not written as CSV, which has no status column (its rows would read back as cuts).
expect_refusal csv_body_collision "body-collision" plan --surface "$work/pin.obj" --positions-only --x-start -10 \
  --x-end 10 --side-step 10 --forward-step 2 --out "$work/out.csv"
# ... and verify refuses that toolpath: it holds rows whose body contains the pin.
"$VCRF" verify --toolpath "$work/pin.json" --surface "$work/pin.obj" --positions-only > "$work/verify.out" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "verify of the positions over the pin: exit $rc, expected 1"
grep -q "the body meets the part" "$work/verify.out" || fail "verify does not name the body: $(tail -5 "$work/verify.out")"

# The motion over the pin: the stations there are not cut, and what is written passes verify.
"$VCRF" plan --surface "$work/pin.obj" --side-step 10 --body-length 10 --holder 40,50 --out "$work/motion.json" \
  > "$work/motion.out" 2> "$work/motion.err" || fail "motion plan over the pin: exit $?"
grep -q "would meet the part" "$work/motion.err" || fail "motion plan printed no body warning"
"$VCRF" verify --toolpath "$work/motion.json" --surface "$work/pin.obj" --body-length 10 --holder 40,50 \
  --contact-tolerance auto > "$work/mverify.out" 2>&1
grep -q "tool body (body face, body, shank, holder): 0 collisions" "$work/mverify.out" ||
  fail "the motion's body collides: $(grep -A3 'tool body' "$work/mverify.out")"

# Checked without the holder it was planned for: a warning names the option.
"$VCRF" verify --toolpath "$work/motion.json" --surface "$work/pin.obj" --body-length 10 --positions-only \
  --contact-tolerance auto > /dev/null 2> "$work/other.err"
grep -q "planned with --holder 40,50, checked with none" "$work/other.err" || fail "no warning of another holder: $(cat "$work/other.err")"

if [ $failures -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "all body checks passed"
