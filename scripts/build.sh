#!/usr/bin/env bash
# Configures and builds vcrf in Release into ./build with two parallel jobs.
# With --sanitize: into ./build-asan with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# (-O1 -gline-tables-only, assertions on): the vcrf binary, the unit tests (vcrf_tests, the property and
# hostile-geometry tests, the STEP/IGES import tests) and the libFuzzer targets of tests/fuzz. The CGAL-heavy translation units are
# compiled without instrumentation (VCRF_SANITIZE_CGAL_SOURCES=OFF, docs/hostile-inputs.md); pass
# --sanitize-all to instrument them too. scripts/test-sanitized.sh and scripts/fuzz.sh run the result.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ] || [ "${1:-}" = "--sanitize-all" ]; then
  cgal=OFF
  [ "$1" = "--sanitize-all" ] && cgal=ON
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DVCRF_SANITIZE=ON -DVCRF_SANITIZE_CGAL_SOURCES=$cgal \
    -DVCRF_BUILD_FUZZERS=ON -DVCRF_BUILD_BENCHMARKS=OFF -DVCRF_WARNINGS_AS_ERRORS=OFF
  cmake --build build-asan -j2 --target vcrf vcrf_tests vcrf_geometry_tests vcrf_cad_import_tests \
    fuzz_surface_json fuzz_toolpath fuzz_machine fuzz_sweep_grid fuzz_mesh_ply fuzz_mesh_off fuzz_mesh_stl \
    fuzz_mesh_obj fuzz_cad_step fuzz_cad_iges
  exit 0
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
