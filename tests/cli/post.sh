#!/usr/bin/env bash
# vcrf plan --format apt|gcode and vcrf post on the paper's case (--positions-only: the paper's scheme,
# and the default plan with cutting segments and links), with both example machines:
# the files are complete (last lines), at least one record per position (subdivision adds more), C never
# turns by more than half a turn between records, the summary names the blocks added and the largest
# deviation within the tolerance; --rtcp and --inverse-time; bad post options are refused with exit 2 and
# no file left behind.
set -euo pipefail
VCRF=${VCRF:?set VCRF to the vcrf binary}
MACHINES=${MACHINES:?set MACHINES to docs/machines}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$VCRF" --help | grep "vcrf post" > /dev/null || fail "vcrf --help does not list post"
"$VCRF" post --help | grep -- "--machine" > /dev/null || fail "vcrf post --help misses --machine"
positions=780 passes=10   # the paper's footprint: 760 cut + 20 lift positions in 10 passes

# APT from the planner.
"$VCRF" plan --positions-only --format apt --out "$work/paper.apt" --quiet
[ "$(tail -1 "$work/paper.apt")" = FINI ] || fail "APT: last line is not FINI"
[ "$(tail -2 "$work/paper.apt" | head -1)" = END ] || fail "APT: END is not before FINI"
grep -qx "CUTTER/25.400000,6.000000,6.700000,6.000000,0.000000,0.000000,12.000000" "$work/paper.apt" || fail "APT: CUTTER"
grep -qx "MULTAX/ON" "$work/paper.apt" || fail "APT: MULTAX"
[ "$(grep -c '^GOTO/' "$work/paper.apt")" -eq $((positions + 2 * passes)) ] || fail "APT: GOTO count"
[ "$(grep -c '^RAPID$' "$work/paper.apt")" -eq $((2 * passes)) ] || fail "APT: RAPID count"
echo "apt: $(grep -c '^GOTO/' "$work/paper.apt") GOTO records"

# G-code from the planner and from a toolpath file, for both example machines.
"$VCRF" plan --positions-only --out "$work/paper.csv" --quiet
check_gcode() {  # FILE TILT_LETTER
  local file=$1 tilt=$2
  [ "$(tail -1 "$file")" = "%" ] || fail "$file: last line is not %"
  [ "$(tail -2 "$file" | head -1)" = M30 ] || fail "$file: M30 is not the last block"
  [ "$(grep -c '^G1 ' "$file")" -gt $positions ] || fail "$file: $(grep -c '^G1 ' "$file") G1 records, expected more than $positions"
  grep -q "^G1 X[-0-9.]* Y[-0-9.]* Z[-0-9.]* $tilt[-0-9.]* C[-0-9.]*" "$file" || fail "$file: no full 5-axis record"
  awk '/^G[01] / { for (i = 2; i <= NF; i++) if (substr($i, 1, 1) == "C") c = substr($i, 2) + 0;
                   if (seen && (c - last > 180.0001 || last - c > 180.0001)) { print "C jumps " last " -> " c; bad = 1 }
                   last = c; seen = 1 }
       END { exit bad }' "$file" || fail "$file: C turns by more than half a turn between records"
}
for machine in trunnion-ac:A head-table-bc:B; do
  name=${machine%%:*} tilt=${machine##*:}
  "$VCRF" plan --positions-only --format gcode --machine "$MACHINES/$name.json" --out "$work/plan-$name.nc" --quiet
  check_gcode "$work/plan-$name.nc" "$tilt"
  "$VCRF" post --toolpath "$work/paper.csv" --machine "$MACHINES/$name.json" --out "$work/post-$name.nc" > "$work/post.out"
  check_gcode "$work/post-$name.nc" "$tilt"
  grep -q "blocks written, [0-9]* added by subdividing" "$work/post.out" || { cat "$work/post.out"; fail "post $name: no summary"; }
  awk '{ for (i = 1; i < NF; i++) if ($i == "tip") { if ($(i + 1) + 0 > 0.01) bad = 1; seen = 1 } } END { exit !seen || bad }' \
    "$work/post.out" || { cat "$work/post.out"; fail "post $name: largest tip deviation over 0.01 mm"; }
  echo "gcode $name: $(grep -c '^G1 ' "$work/plan-$name.nc") G1 records from plan and from post"
done
"$VCRF" post --toolpath "$work/paper.csv" --machine "$MACHINES/trunnion-ac.json" --rtcp --inverse-time \
  --linearisation-tolerance 0.005 --out "$work/rtcp.nc" --quiet
grep -qx "G43.4 H1" "$work/rtcp.nc" || fail "rtcp: no G43.4 H1"
grep -qx "G93" "$work/rtcp.nc" || fail "inverse time: no G93"
[ "$(tail -5 "$work/rtcp.nc" | head -1)" = G49 ] || fail "rtcp: G49 is not before G94 M5 M30 %"
awk '/^G93$/ { g93 = 1 } /^G94$/ { g93 = 0 } /^G1 / && g93 && !/ F[0-9.]+$/ { bad = 1 } END { exit bad }' "$work/rtcp.nc" \
  || fail "inverse time: a G93 block without F"
echo "rtcp + inverse time: $(grep -c '^G1 ' "$work/rtcp.nc") G1 records"
"$VCRF" post --toolpath "$work/paper.csv" --out "$work/post.apt" --quiet
[ "$(grep -c '^GOTO/' "$work/post.apt")" -eq $((positions + 2 * passes)) ] || fail "post APT: GOTO count"

# The default plan (cutting segments joined by retract, rapid, approach rows): link rows are G0, the
# motion is held, and the APT has a RAPID before each link row.
"$VCRF" plan --out "$work/linked.csv" --quiet
links=$(grep -c ',\(retract\|rapid\|approach\),' "$work/linked.csv")
[ "$links" -gt 0 ] || fail "the default plan has no link rows"
for name in trunnion-ac head-table-bc; do
  "$VCRF" post --toolpath "$work/linked.csv" --machine "$MACHINES/$name.json" --out "$work/linked-$name.nc" > "$work/post.out" \
    || fail "linked $name: exit $?"
  awk '{ for (i = 1; i < NF; i++) if ($i == "tip") { if ($(i + 1) + 0 > 0.01) bad = 1; seen = 1 } } END { exit !seen || bad }' \
    "$work/post.out" || { cat "$work/post.out"; fail "linked $name: largest tip deviation over 0.01 mm"; }
  [ "$(tail -1 "$work/linked-$name.nc")" = "%" ] || fail "linked $name: program incomplete"
  [ "$(grep -c '^G0 ' "$work/linked-$name.nc")" -gt "$links" ] || fail "linked $name: fewer G0 than link rows"
  echo "linked $name: $(head -1 "$work/post.out" | cut -c1-110)"
done
"$VCRF" post --toolpath "$work/linked.csv" --out "$work/linked.apt" --quiet
[ "$(grep -c '^RAPID$' "$work/linked.apt")" -gt "$links" ] || fail "linked APT: fewer RAPIDs than link rows"

# A hand-made linked toolpath whose axis turns 500 degrees about C, on a head with C limited to +-200:
# the segment is split once, the warning names the location on stderr, the program is still written.
awk 'BEGIN { pi = atan2(0, -1); t = 30 * pi / 180
  print "pass,index,kind,fx,fy,tip_x,tip_y,tip_z,axis_x,axis_y,axis_z,drop_z,tilt_deg,p1_x,p1_y,p1_z,p2_x,p2_y,p2_z"
  n = 0
  for (i = -1; i <= 61; i++) {
    u = (i < 0 ? 0 : (i > 60 ? 1 : i / 60)); a = 500 * u * pi / 180
    ax = sin(t) * cos(a); ay = sin(t) * sin(a); az = cos(t); x = -30 + 60 * u; y = 5; z = 20
    if (i < 0) {
      printf "0,%d,rapid,%g,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,0,0,,,,,,\n", n++, x, y, x + 30 * ax, y + 30 * ay, z + 30 * az, ax, ay, az
      printf "0,%d,approach,%g,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,0,0,,,,,,\n", n++, x, y, x + 3 * ax, y + 3 * ay, z + 3 * az, ax, ay, az
    } else if (i > 60) {
      printf "0,%d,retract,%g,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,0,0,,,,,,\n", n++, x, y, x + 30 * ax, y + 30 * ay, z + 30 * az, ax, ay, az
    } else {
      printf "0,%d,cut,%g,%g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%g,30,,,,,,\n", n++, x, y, x, y, z, ax, ay, az, z
    }
  } }' > "$work/sweep.csv"
sed 's/"C": \[-360, 360\]/"C": [-200, 200]/' "$MACHINES/head-table-bc.json" > "$work/c200.json"
"$VCRF" post --toolpath "$work/sweep.csv" --machine "$work/c200.json" --out "$work/sweep.nc" > "$work/stdout" 2> "$work/stderr" \
  || { cat "$work/stderr"; fail "split: exit $?"; }
grep -q "vcrf post: warning: pass 0 index [0-9]* (.*): no single rotary solution holds the segment" "$work/stderr" \
  || { cat "$work/stderr"; fail "split: no warning naming the location"; }
grep -q "1 segment splits, 1 warnings" "$work/stdout" || { cat "$work/stdout"; fail "split: summary"; }
[ "$(tail -1 "$work/sweep.nc")" = "%" ] || fail "split: program incomplete"
echo "split: $(head -1 "$work/stderr" | cut -c1-120)"

# Refusals: exit 2, a message naming the problem, no output file.
expect_refusal() {  # NAME PATTERN OUT ARGS...
  local name=$1 pattern=$2 out=$3
  shift 3
  rm -f "$out"
  set +e
  "$VCRF" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$name: exit $rc, expected 2"
  grep -qi -- "$pattern" "$work/stderr" || { cat "$work/stderr"; fail "$name: message lacks '$pattern'"; }
  [ ! -e "$out" ] || fail "$name: left $out behind"
  echo "ok   $name: $(head -1 "$work/stderr")"
}
sed 's/"table-table-ac"/"table-table-xz"/' "$MACHINES/trunnion-ac.json" > "$work/bad-family.json"
sed 's/"A": \[-120, 30\]/"A": [-5, 5]/' "$MACHINES/trunnion-ac.json" > "$work/tight-a.json"
expect_refusal "gcode without machine" "needs --machine" "$work/x.nc" post --toolpath "$work/paper.csv" --out "$work/x.nc"
expect_refusal "machine with csv" "only used with --format gcode" "$work/x.csv" \
  plan --machine "$MACHINES/trunnion-ac.json" --out "$work/x.csv"
expect_refusal "unknown family" "unknown kinematic family" "$work/x.nc" \
  post --toolpath "$work/paper.csv" --machine "$work/bad-family.json" --out "$work/x.nc"
expect_refusal "tilt out of limits" "no rotary solution within the limits: A" "$work/x.nc" \
  post --toolpath "$work/paper.csv" --machine "$work/tight-a.json" --out "$work/x.nc"
expect_refusal "zero tolerance" "linearisation-tolerance must be a positive" "$work/x.nc" \
  post --toolpath "$work/paper.csv" --machine "$MACHINES/trunnion-ac.json" --linearisation-tolerance 0 --out "$work/x.nc"
expect_refusal "not a post format" "must be apt or gcode" "$work/x.csv" post --toolpath "$work/paper.csv" --out "$work/x.csv"
echo "post: all checks passed"
