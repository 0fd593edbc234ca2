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

/// Seconds a foreign reader may take on one input before import_mesh/import_cad refuse it as too slow:
/// well below scripts/fuzz.sh's libFuzzer -timeout (10 s), so that a library looping on a malformed
/// file is a refusal, as a user sees it (--read-time-limit), and a timeout is left to our own code.
inline constexpr double kReaderTimeLimitS = 4;

inline bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace vcrf::fuzz
