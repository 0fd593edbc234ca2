#!/usr/bin/env bash
# Runs the unit tests and the command-line tests on bad and hostile inputs in ./build-asan (made by
# scripts/build.sh --sanitize). Every AddressSanitizer, LeakSanitizer or UndefinedBehaviorSanitizer
# report ends the process with exit code 86, which fails its test: a CLI test expects 0, 1 or 2.
set -euo pipefail
cd "$(dirname "$0")/.."
export ASAN_OPTIONS=exitcode=86:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=exitcode=86:halt_on_error=1:print_stacktrace=1
# The end-to-end, post, plot, bench and sweep scripts plan whole parts: under the sanitizers they add
# minutes and no hostile input; the unit tests cover the same code.
ctest --test-dir build-asan --output-on-failure -j2 -E '^cli_(end_to_end|mesh_end_to_end|post|plot|bench|sweep)$'
