#!/usr/bin/env bash
# Configures and builds vcrf in Release into ./build with two parallel jobs.
# With --sanitize: the vcrf binary and the unit tests (nothing else) with AddressSanitizer and
# UndefinedBehaviorSanitizer (-O1 -g, assertions on) into ./build-asan; scripts/test-sanitized.sh runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DVCRF_SANITIZE=ON -DVCRF_BUILD_BENCHMARKS=OFF
  cmake --build build-asan -j2 --target vcrf vcrf_tests
  exit 0
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
