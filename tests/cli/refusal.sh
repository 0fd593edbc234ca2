# Sourced by the bad-input CLI scripts. Needs $VCRF and $work; counts failures in $failures.
# expect_refusal NAME PATTERN ARGS...: vcrf must exit 2 (within 300 s), print PATTERN on stderr, and leave
# no out* file and no temporary file behind in $work.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  rm -rf "$work"/out*
  timeout 300 "$VCRF" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then
    echo "FAIL $name: exit $rc, expected 2"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qi -- "$pattern" "$work/stderr"; then
    echo "FAIL $name: message does not mention '$pattern':"; cat "$work/stderr"; failures=$((failures + 1))
  elif ls "$work" | grep -q "^out"; then
    echo "FAIL $name: left an output behind: $(ls "$work" | grep '^out')"; failures=$((failures + 1))
  elif ls -a "$work" | grep -q '\.tmp'; then
    echo "FAIL $name: left a temporary file behind"; failures=$((failures + 1))
  else
    echo "ok   $name: $(head -1 "$work/stderr")"
  fi
}
