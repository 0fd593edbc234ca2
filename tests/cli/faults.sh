#!/usr/bin/env bash
# Faults while writing (issue 10 item 7), for every command that writes: an output that cannot be written
# (a read-only directory, a path that is a directory, a missing parent), a full disk (/dev/full; a full
# 64 KiB tmpfs when this runs as root and may mount), a closed pipe (the output itself on standard output,
# or the summary), SIGINT/SIGTERM mid-run. Each must give a message naming the file and the reason, exit
# non-zero, leave no half-written and no temporary file, and leave an existing output byte for byte.
set -uo pipefail
VCRF=$(realpath "${VCRF:?set VCRF to the vcrf binary}")
ROOT=${ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
work=$(mktemp -d)
mounts=()
cleanup() {
  for m in "${mounts[@]}"; do umount "$m" 2> /dev/null; done
  chmod -R u+w "$work" 2> /dev/null
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"  # a writer that took '-' for a file name would leave it here
# The devices are reached through links in $work: a writer that renamed a temporary file over its target
# (as vcrf did before) replaces the link, never /dev/full or /dev/stdout themselves (it did, as root).
ln -s /dev/full "$work/full.dev"
ln -s /dev/stdout "$work/stdout.dev"
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# Small, quick outputs (the paper's positions only, 9 cuts): each fault is met when the output is written.
small=(--positions-only --x-start 70 --x-end 74 --y-start 70 --y-end 74 --side-step 2 --forward-step 2 --threads 1)
machine="$ROOT/docs/machines/trunnion-ac.json"
"$VCRF" plan "${small[@]}" --out "$work/small.csv" -q || { echo "FAIL: plan of the small toolpath"; exit 1; }

# run_writer KIND OUT [EXTRA...]: the command KIND writing OUT; stdout to $work/stdout, stderr to $work/stderr.
run_writer() {
  local kind=$1 out=$2
  shift 2
  case $kind in
    plan-csv)   "$VCRF" plan "${small[@]}" --format csv --out "$out" "$@" ;;
    plan-json)  "$VCRF" plan "${small[@]}" --format json --out "$out" "$@" ;;
    plan-apt)   "$VCRF" plan "${small[@]}" --format apt --out "$out" "$@" ;;
    plan-gcode) "$VCRF" plan "${small[@]}" --format gcode --machine "$machine" --out "$out" "$@" ;;
    post-apt)   "$VCRF" post --toolpath "$work/small.csv" --format apt --out "$out" "$@" ;;
    post-gcode) "$VCRF" post --toolpath "$work/small.csv" --format gcode --machine "$machine" --out "$out" "$@" ;;
    verify-map) "$VCRF" verify --toolpath "$work/small.csv" --simulate --grid 1 --map "$out" "$@" ;;
    tessellate) "$VCRF" tessellate --surface convex --cells 8 --format stl --out "$out" "$@" ;;
    sweep)      "$VCRF" sweep --surface convex --ro 6.7 --ri 6 --side-step 18 --forward-step 5 --x-start 60 \
                  --x-end 70 --y-start 60 --y-end 66 --threads 1 --out "$out" "$@" ;;
    bench)      "$VCRF" bench --quick --workloads dense-2k --repeats 1 --threads 1 --json "$out" "$@" ;;
    compare)    "$VCRF" compare --surface convex --with saddle --x-start 70 --x-end 72 --y-start 70 --y-end 72 \
                  --side-step 2 --forward-step 2 --csv "$out" "$@" ;;
    export)     "$VCRF" export --toolpath "$work/small.csv" --grid 1 --cells 8 --out-dir "$out" "$@" ;;
    plot)       "$VCRF" plot --toolpath "$work/small.csv" --grid 1 --passes 0 --out-dir "$out" "$@" ;;
  esac > "${stdout_to:-$work/stdout}" 2> "$work/stderr"
}
single=(plan-csv plan-json plan-apt plan-gcode post-apt post-gcode verify-map tessellate sweep bench compare)
multi=(export)
python3 -c "import matplotlib" 2> /dev/null && multi+=(plot) || echo "skip plot: no matplotlib"

# expect_failure NAME PATTERN DIR: the last run exited non-zero, said PATTERN on stderr, left no temporary
# file in DIR.
expect_failure() {
  local name=$1 pattern=$2 dir=$3 rc=$4
  if [ "$rc" -eq 0 ]; then fail "$name: exit 0"; return 1; fi
  if ! grep -qi -- "$pattern" "$work/stderr"; then fail "$name: exit $rc, message does not say '$pattern':"; cat "$work/stderr"; return 1; fi
  if ls -a "$dir" 2> /dev/null | grep -q '\.tmp'; then fail "$name: left a temporary file: $(ls -a "$dir" | grep '\.tmp')"; return 1; fi
  ok "$name: $(grep -i -- "$pattern" "$work/stderr" | head -1)"
}
# old FILE: an existing output, to be left as it was.
old() { printf 'the old output, to be kept\n' > "$1"; cp "$1" "$work/old.copy"; }
intact() { cmp -s "$1" "$work/old.copy" || fail "$2: the existing output $1 was changed"; }

# Outputs that cannot be written: a directory of that name, a missing parent directory.
for kind in "${single[@]}"; do
  mkdir -p "$work/isdir/out.x"
  run_writer "$kind" "$work/isdir/out.x"; rc=$?
  expect_failure "$kind: output is a directory" "'$work/isdir/out.x': is a directory" "$work/isdir" $rc
  [ -d "$work/isdir/out.x" ] && [ -z "$(ls -A "$work/isdir/out.x")" ] || fail "$kind: the directory was touched"
  run_writer "$kind" "$work/missing/out.x"; rc=$?
  expect_failure "$kind: missing parent" "'$work/missing/out.x': no directory '$work/missing': no such file" "$work" $rc
  [ -e "$work/missing" ] && fail "$kind: created the missing directory"
done
for kind in "${multi[@]}"; do
  printf 'x\n' > "$work/afile"
  run_writer "$kind" "$work/afile"; rc=$?
  expect_failure "$kind: --out-dir is a file" "cannot create output directory '$work/afile'" "$work" $rc
done

# A read-only directory: a read-only mount as root (root writes into a mode-555 directory), else mode 555.
ro="$work/ro"
mkdir -p "$ro"
if [ "$(id -u)" -eq 0 ]; then
  if mount -t tmpfs -o size=64k tmpfs "$ro" 2> /dev/null; then
    mounts+=("$ro")
    mkdir "$ro/view"; old "$ro/out.x"; cp "$ro/out.x" "$ro/view/surface.vtk"; cp "$ro/out.x" "$ro/view/contacts.csv"
    mount -o remount,ro "$ro" || { echo "skip read-only directory: cannot remount read-only"; ro=; }
  else
    echo "skip read-only directory: cannot mount a tmpfs here"; ro=
  fi
else
  mkdir "$ro/view"; old "$ro/out.x"; cp "$ro/out.x" "$ro/view/surface.vtk"; cp "$ro/out.x" "$ro/view/contacts.csv"
  chmod 555 "$ro" "$ro/view"
fi
if [ -n "$ro" ]; then
  for kind in "${single[@]}"; do
    run_writer "$kind" "$ro/out.x"; rc=$?
    expect_failure "$kind: read-only directory" "'$ro/out.x': \(read-only file system\|permission denied\)" "$ro" $rc
    intact "$ro/out.x" "$kind: read-only directory"
  done
  for kind in "${multi[@]}"; do
    run_writer "$kind" "$ro/view"; rc=$?
    expect_failure "$kind: read-only --out-dir" "\(read-only file system\|permission denied\)" "$ro/view" $rc
    intact "$ro/view/surface.vtk" "$kind: read-only --out-dir"
  done
fi

# A full disk: /dev/full fails every write with ENOSPC.
for kind in "${single[@]}"; do
  run_writer "$kind" "$work/full.dev"; rc=$?
  expect_failure "$kind: /dev/full" "'$work/full.dev': no space left on device" "$work" $rc
  [ -c "$work/full.dev" ] || { fail "$kind: /dev/full: replaced the link to the device"; rm -f "$work/full.dev"; ln -s /dev/full "$work/full.dev"; }
done
# A full tmpfs: the temporary file cannot be written; the existing output stays, no temporary file is left.
if [ "$(id -u)" -eq 0 ] && mkdir "$work/full" && mount -t tmpfs -o size=64k tmpfs "$work/full" 2> /dev/null; then
  mounts+=("$work/full")
  mkdir "$work/full/view"; old "$work/full/out.x"
  for f in surface.vtk surface.ply contacts.csv contacts.png; do cp "$work/old.copy" "$work/full/view/$f"; done
  dd if=/dev/zero of="$work/full/filler" bs=4k 2> /dev/null  # until the disk is full
  for kind in "${single[@]}"; do
    run_writer "$kind" "$work/full/out.x"; rc=$?
    expect_failure "$kind: full tmpfs" "'$work/full/out.x': no space left on device" "$work/full" $rc
    intact "$work/full/out.x" "$kind: full tmpfs"
  done
  for kind in "${multi[@]}"; do
    run_writer "$kind" "$work/full/view"; rc=$?
    expect_failure "$kind: full tmpfs --out-dir" "no space left on device" "$work/full/view" $rc
    for f in "$work/full/view"/*; do intact "$f" "$kind: full tmpfs --out-dir"; done
    [ "$(ls "$work/full/view" | wc -l)" -eq 4 ] || fail "$kind: full tmpfs: files added: $(ls "$work/full/view")"
  done
else
  echo "skip full tmpfs: not root or cannot mount a tmpfs here"
fi

# A closed pipe. The output itself on standard output (--out -, /dev/stdout), into a reader that has gone:
# EPIPE, named, exit non-zero.
closed_pipe() {  # closed_pipe NAME PATTERN COMMAND...: COMMAND's stdout into a pipe closed at once
  local name=$1 pattern=$2
  shift 2
  "$@" 2> "$work/stderr" | (exec 0<&-)
  local rc=${PIPESTATUS[0]}
  expect_failure "$name" "$pattern" "$work" "$rc"
}
closed_pipe "plan --out - (csv)" "'-' (standard output): broken pipe" "$VCRF" plan "${small[@]}" --out -
closed_pipe "plan --out - --format gcode" "'-' (standard output): broken pipe" \
  "$VCRF" plan "${small[@]}" --out - --format gcode --machine "$machine"
closed_pipe "post --out - --format apt" "'-' (standard output): broken pipe" \
  "$VCRF" post --toolpath "$work/small.csv" --format apt --out -
closed_pipe "plan --out /dev/stdout" "'$work/stdout.dev': broken pipe" "$VCRF" plan "${small[@]}" --format json --out "$work/stdout.dev"
# Into head -c 1: a mesh far larger than the pipe holds, so the writer meets the closed end for sure.
"$VCRF" tessellate --surface convex --cells 200 --format stl-ascii --out - 2> "$work/stderr" | head -c 1 > /dev/null
rc=${PIPESTATUS[0]}
expect_failure "tessellate --out - | head -c 1" "'-' (standard output): broken pipe" "$work" $rc
# --out - writes the whole output to standard output, and the summary not among it.
"$VCRF" plan "${small[@]}" --format json --out - > "$work/stdout.json" 2> "$work/stderr" || fail "plan --out -: exit $?"
"$VCRF" plan "${small[@]}" --format json --out "$work/file.json" -q || fail "plan --out file.json"
python3 - "$work/stdout.json" "$work/file.json" <<'PY' || fail "plan --out -: not the toolpath written to a file"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
a["provenance"].pop("options", None), b["provenance"].pop("options", None)
sys.exit(0 if a == b else 1)
PY
# The summary on standard output into a closed pipe: the output file is complete (written and renamed
# before the summary), the lost summary is an error.
for kind in plan-csv plan-gcode post-gcode verify-map tessellate compare export; do
  run_writer "$kind" "$work/sum.x"; cp -r "$work/sum.x" "$work/ref.copy"  # the complete output
  rm -rf "$work/sum.x"; old "$work/sum.x"
  [ $kind = export ] && { rm "$work/sum.x"; mkdir "$work/sum.x"; old "$work/sum.x/surface.vtk"; }
  stdout_to=/dev/stdout run_writer "$kind" "$work/sum.x" | (exec 0<&-)
  rc=${PIPESTATUS[0]}
  expect_failure "$kind: summary into a closed pipe" "cannot write to standard output: broken pipe" "$work" $rc
  diff -r "$work/sum.x" "$work/ref.copy" > /dev/null || fail "$kind: summary into a closed pipe: the output is not the complete one"
  rm -rf "$work/sum.x" "$work/ref.copy"
done

# SIGINT and SIGTERM mid-run: a long plan (and export) signalled after a fraction of a second. The process
# ends by the signal (exit 128 + N), says it was interrupted, and leaves the existing output as it was.
set -m  # background jobs keep SIGINT (a shell without job control starts them with SIGINT ignored)
interrupt() {  # interrupt NAME SIGNAL DELAY TARGET COMMAND...
  local name=$1 sig=$2 delay=$3 target=$4
  shift 4
  "$@" > /dev/null 2> "$work/stderr" &
  local pid=$! bit=$((1 << ($(kill -l "$sig") - 1))) mask=0 waited=0
  # From when vcrf catches the signal (its first statement; /proc says so): before that the process is
  # still being loaded and dies by the signal's default action, with nothing to say and nothing written.
  while [ $waited -lt 200 ]; do
    mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$pid/status" 2> /dev/null) || break
    [ -n "$mask" ] && (( 0x$mask & bit )) && break
    sleep 0.05; waited=$((waited + 1))
  done
  sleep "$delay"
  kill -s "$sig" $pid
  wait $pid
  local rc=$? want
  want=$((128 + $(kill -l "$sig")))
  if [ $rc -ne $want ]; then fail "$name: exit $rc, expected $want (killed by SIG$sig)"; cat "$work/stderr"; return; fi
  expect_failure "$name" "interrupted by SIG$sig" "$(dirname "$target")" $rc
  intact "$target" "$name"
}
for sig in INT TERM; do
  for delay in 0.1 0.5; do
    old "$work/long.csv"
    interrupt "plan, SIG$sig after $delay s" $sig $delay "$work/long.csv" "$VCRF" plan --out "$work/long.csv" --threads 1
  done
  mkdir -p "$work/longview"; old "$work/longview/surface.vtk"
  interrupt "export, SIG$sig after 0.5 s" $sig 0.5 "$work/longview/surface.vtk" \
    "$VCRF" export --toolpath "$work/small.csv" --grid 0.05 --out-dir "$work/longview"
  [ "$(ls -A "$work/longview")" = surface.vtk ] || fail "export, SIG$sig: files added: $(ls -A "$work/longview")"
done
set +m

if [ $failures -ne 0 ]; then echo "$failures fault case(s) failed"; exit 1; fi
echo "all fault cases passed"
