// What both verifiers (on patches and on meshes) share: checking their inputs and adding one
// position's verdict to the report, so that format_verify_report reads both reports alike.
#pragma once

#include <string>

#include "vcrf/cutter.h"
#include "vcrf/toolpath.h"
#include "vcrf/verifier.h"

namespace vcrf::verify {

/// "(x, y, z)" for messages.
[[nodiscard]] std::string describe(const Vec3& p);

/// Validates the cutter, the options and every position (finite values, unit axes).
/// @throw InputError naming the position (its pass and index) or the option.
void check_inputs(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options);

/// Counts one position's verdict and keeps the worst gouge and contact.
void add_to_report(const PositionCheck& check, VerifyReport& report);

}  // namespace vcrf::verify
