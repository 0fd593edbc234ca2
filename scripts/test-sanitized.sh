#!/usr/bin/env bash
# Runs the unit tests and the command-line tests on bad and hostile inputs in ./build-asan (made by
# scripts/build.sh --sanitize) under AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer.
# Every report ends the process with exit code 86, which fails its test: a CLI test expects 0, 1 or 2.
set -euo pipefail
cd "$(dirname "$0")/.."
export ASAN_OPTIONS=exitcode=86:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=exitcode=86:halt_on_error=1:print_stacktrace=1
# Leaks inside assimp (not ours to free) are suppressed: tests/fuzz/lsan.supp says which.
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0
# Left out: the CLI scripts that plan whole parts with no hostile input (minutes under the sanitizers;
# the unit tests cover the same code), the documented commands (docs_commands), the STEP/IGES CLI
# script (its sample writer is not built here), and the unit tests of tests/sanitized-skip.txt (over
# 0.3 s each in Release: whole plans, motions and simulations, 5-40x that here), and the allocation
# count (vcrf_allocation_tests replaces operator new, which the sanitizers own: not built here).
cli='^(cli_(end_to_end|mesh_end_to_end|post|plot|bench|sweep|parts|motion|scallop|compare|smooth_tolerance|verify_motion|body|baselines|orientation)|docs_commands|vcrf_allocation_tests_NOT_BUILT|PlanAllocation\..*)$'
slow=$(grep -v '^#' tests/sanitized-skip.txt | paste -sd '|')
ctest --test-dir build-asan --output-on-failure -j2 -E "$cli${slow:+|$slow}"
