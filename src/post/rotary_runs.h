// One rotary solution per motion group: the joint path that follows the group's tool axes
// continuously (no branch flip, no 360 degree jump), the C winding and tilt branch that keep it within
// the limits for the whole group, and where no single one does, the runs the group must be split into
// (docs/post-processing.md, "One solution per segment").
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "vcrf/post/kinematics.h"
#include "vcrf/post/machine.h"

namespace vcrf {

/// Rows [begin, end) of a group posted with one continuous rotary solution: `rotaries[i]` holds the
/// tilt and C of row begin + i (x, y, z unset). Consecutive runs of a split group share a row (the
/// cut is resumed where it was left) unless no solution holds both rows of that block (`gap_before`).
struct RotaryRun {
  std::size_t begin = 0, end = 0;
  std::vector<MachineAxes> rotaries;
  bool gap_before = false;  ///< the block from row begin - 1 to row begin is not cut
};

/// The runs of a group of tool axes (part frame), preferring at each start the solution nearest to
/// `previous` (the tilt and C the machine is at). Each run is the longest that one continuous
/// solution holds within the tilt and C limits. Empty when the first axis has no solution at all; a
/// later row with none ends the runs early (the caller names the row).
[[nodiscard]] std::vector<RotaryRun> rotary_runs(const Machine& machine, std::span<const Vec3> axes,
                                                 const MachineAxes& previous);

}  // namespace vcrf
