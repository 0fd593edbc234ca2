#!/usr/bin/env bash
# Installs everything vcrf needs to build and test on a fresh Debian 12 machine (run as root).
# python3-matplotlib draws `vcrf plot`'s figures; OpenCASCADE (libocct-*) reads STEP and IGES parts.
# CMake finds them as: Eigen3, CGAL, Boost (program_options), nlohmann_json, assimp, GTest, benchmark
# (Google Benchmark, for the optional ray-kernel micro-benchmarks). clang and libclang-rt-14-dev (libFuzzer and
# the sanitizers' runtimes) build the sanitized tree and the fuzz targets (scripts/build.sh --sanitize);
# llvm-14 has llvm-symbolizer, which puts file and line into their reports.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev llvm-14 \
  libeigen3-dev libxsimd-dev libcgal-dev libgmp-dev libmpfr-dev \
  libboost-dev libboost-program-options-dev \
  nlohmann-json3-dev libassimp-dev assimp-testmodels python3 python3-matplotlib \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev libocct-foundation-dev
