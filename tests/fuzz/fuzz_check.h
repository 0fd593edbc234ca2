// The checks a fuzz target makes on what a reader accepted: a violated one aborts, which libFuzzer
// reports as a crash and keeps the input.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "vcrf/geometry.h"

namespace vcrf::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "vcrf fuzz check failed: %s\n", what);
  std::abort();
}

inline void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

inline bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace vcrf::fuzz
