#!/usr/bin/env bash
# Runs the libFuzzer targets of ./build-asan (scripts/build.sh --sanitize) over their seed corpora,
# two at a time, each for a bounded time; fails if any target finds a crash, a leak, a timeout,
# undefined behaviour or memory above the limit. docs/hostile-inputs.md, "Fuzzing".
#   bash scripts/fuzz.sh [TARGET...]        the CI set (default) or the named ones (surface_json, mesh_ply, ...)
# VCRF_FUZZ_SECONDS (default 60) per target; the STEP/IGES targets, whose OCCT reader is slow and not
# instrumented, get VCRF_FUZZ_CAD_SECONDS (default 30).
# VCRF_FUZZ_SEED=N (CI): libFuzzer's random seed is N, each target starts from the seeds alone and
# stops after the number of inputs of the table below (about 20 s each here) or at the time above,
# whichever comes first: every machine then tries the same inputs in the same order (checked: the
# same log twice), and a clean clone's run here is the CI's run.
# Without it each run is new (seeded from the clock): that is how findings are made; each is kept as a
# regression (tests/fuzz/regressions). A crashing input is written to
# build-asan/fuzz-artifacts/TARGET-crash-...; new corpus entries go to build-asan/fuzz-corpus/TARGET
# (never into the repository: tests/fuzz/corpus is the seed).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bin=$root/build-asan/tests/fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(surface_json toolpath machine sweep_grid mesh_ply mesh_off mesh_stl mesh_obj cad_step cad_iges)
fi
mkdir -p build-asan/fuzz-artifacts build-asan/fuzz-logs

run_one() {
  local target=$1 seconds=${VCRF_FUZZ_SECONDS:-60} max_len=4096 dict= seeds=
  case $target in
    surface_json | machine) dict=json.dict ;;
    toolpath | sweep_grid) dict=$target.dict ;;
    mesh_*) dict=${target#mesh_}.dict; max_len=16384
      # The repository's meshes and assimp's own small test models of that format, as extra seeds.
      seeds=$(find meshes /usr/share/assimp/models -maxdepth 2 -type f -iname "*.${target#mesh_}" -size -100k 2>/dev/null |
              sort | tr '\n' ',' | sed 's/,$//') ;;
    cad_step) dict=step.dict; max_len=16384; seconds=${VCRF_FUZZ_CAD_SECONDS:-30} ;;
    cad_iges) dict=iges.dict; max_len=16384; seconds=${VCRF_FUZZ_CAD_SECONDS:-30} ;;
  esac
  local work=$root/build-asan/fuzz-corpus/$target log=$root/build-asan/fuzz-logs/$target.log
  local runs=()
  if [ -n "${VCRF_FUZZ_SEED:-}" ]; then
    work=$root/build-asan/fuzz-corpus-seeded/$target  # from the seeds alone, as in a clean clone
    rm -rf "$work"
    # Inputs tried in CI: about 20 s (STEP/IGES 15 s) on the 2-core dev machine, two targets at once.
    local count
    case $target in
      surface_json) count=160000 ;; toolpath) count=70000 ;; machine) count=380000 ;; sweep_grid) count=400000 ;;
      mesh_ply) count=12000 ;; mesh_off) count=16000 ;; mesh_stl) count=1000 ;; mesh_obj) count=220 ;;
      cad_step) count=450 ;; cad_iges) count=6000 ;; *) count=1000 ;;
    esac
    runs=(-seed="$VCRF_FUZZ_SEED" -runs="$count" -reload=0)  # no corpus reload on a timer
  fi
  # Address randomisation changes what the fuzzer sees (the operands of traced comparisons include
  # stack and heap addresses): a seeded run goes without it where the system lets us.
  local launch=()
  if [ -n "${VCRF_FUZZ_SEED:-}" ] && setarch -R true 2>/dev/null; then
    launch=(setarch -R)
  fi
  mkdir -p "$work"
  local args=("$work" "$root/tests/fuzz/corpus/$target" -max_total_time="$seconds" -timeout=10 "${runs[@]}"
              -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len="$max_len" -print_final_stats=1
              -artifact_prefix="$root/build-asan/fuzz-artifacts/$target-")
  [ -n "$dict" ] && args+=(-dict="$root/tests/fuzz/dict/$dict")
  [ -n "$seeds" ] && args+=(-seed_inputs="$seeds")
  # Every report is fatal; leaks are checked after each input.
  if ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
     LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0 \
     "${launch[@]}" "$bin/fuzz_$target" "${args[@]}" > "$log" 2>&1; then
    echo "fuzz_$target: ok, $(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$') inputs in $(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o '[0-9]* second' || echo "${seconds} s at most")"
  else
    echo "fuzz_$target: FAILED (log: $log)"
    grep -E 'ERROR|SUMMARY|runtime error|vcrf fuzz check|Test unit written' "$log" | head -20
    return 1
  fi
}
export -f run_one
export root bin
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one "$1"' _ {}
