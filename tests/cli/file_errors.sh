#!/usr/bin/env bash
# Every file vcrf reads says why it cannot be read: no such file, permission denied, is a directory.
# (Permission denied cannot be tested as root, who reads anything; it is skipped then.)
set -uo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect NAME PATTERN ARGS...: vcrf must exit 2 and print PATTERN on stderr.
expect() {
  local name=$1 pattern=$2
  shift 2
  "$VCRF" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then
    echo "FAIL $name: exit $rc, expected 2"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -qi -- "$pattern" "$work/stderr"; then
    echo "FAIL $name: message does not say '$pattern':"; cat "$work/stderr"; failures=$((failures + 1))
  else
    echo "ok   $name: $(head -1 "$work/stderr")"
  fi
}

mkdir "$work/dir.json" "$work/dir.stl" "$work/dir.csv"
printf 'secret\n' > "$work/locked.json"; chmod 000 "$work/locked.json"
printf 'secret\n' > "$work/locked.stl"; chmod 000 "$work/locked.stl"
can_lock=1; cat "$work/locked.json" > /dev/null 2>&1 && can_lock=0

# file kind, the option that reads it, the files
check_kind() {
  local kind=$1 missing=$2 dir=$3 locked=$4
  shift 4
  expect "$kind: missing" "no such file" "$@" "$missing"
  expect "$kind: directory" "is a directory" "$@" "$dir"
  if [ $can_lock = 1 ] && [ -n "$locked" ]; then expect "$kind: unreadable" "permission denied" "$@" "$locked"; fi
}

"$VCRF" plan --quiet --positions-only --x-start 0 --x-end 0 --y-start 0 --y-end 4 --out "$work/path.csv" || { echo "FAIL: plan"; exit 1; }

check_kind "surface"      "$work/none.json" "$work/dir.json" "$work/locked.json" plan --out "$work/out.csv" --surface
check_kind "mesh"         "$work/none.stl"  "$work/dir.stl"  "$work/locked.stl"  plan --out "$work/out.csv" --surface
check_kind "toolpath"     "$work/none.csv"  "$work/dir.csv"  "$work/locked.json" verify --toolpath
check_kind "machine file" "$work/none.json" "$work/dir.json" "$work/locked.json" \
  post --toolpath "$work/path.csv" --format gcode --out "$work/out.nc" --machine
check_kind "grid file"    "$work/none.json" "$work/dir.json" "$work/locked.json" sweep --out "$work/out.csv" --grid
check_kind "boundary file" "$work/none.txt" "$work/dir.csv" "$work/locked.json" plan --out "$work/out.csv" --boundary-file
check_kind "sweep CSV"    "$work/none.csv"  "$work/dir.csv"  "$work/locked.json" sweep merge --out "$work/out.csv"
# The messages name the kind of file, too.
expect "machine file named" "cannot read machine file" post --toolpath "$work/path.csv" --format gcode \
  --out "$work/out.nc" --machine "$work/none.json"
expect "mesh named" "cannot read mesh file" plan --surface "$work/none.stl" --out "$work/out.csv"

if [ $failures -ne 0 ]; then echo "$failures file-error checks failed"; exit 1; fi
echo "file errors: all checks passed"
