// Links between cutting segments: retract, rapid, approach (docs/motion.md, "Links").
#pragma once

#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/motion.h"
#include "vcrf/toolpath.h"

namespace vcrf {

/// The segments in order, joined by links, as toolpath rows (index renumbered within each pass). Every
/// link moves vertically in the part frame: up from the segment's last cut until the whole tool is
/// `options.clearance_mm` above `part_top_z` (retract), across at that height to above the next
/// segment's first cut, turning to its axis (rapid), and down to `options.approach_mm` above it
/// (approach); the cut feed then takes it down onto the first cut. A vertical move away from a pose
/// that does not enter the part never enters it (the part is an upper envelope, a height field), and
/// no tool point of the rapid comes below the clearance (its axes stay between the two ends', whose
/// tilt bounds the tool's reach below the tip). "The whole tool" includes its body, shank and holder
/// (`body`): a cylinder's lowest point, tip z + h cos(t) - r sin(t) (h its bottom height, r
/// its radius, t the tilt), only falls as the tilt grows (t + atan(r / h) < 180 deg), and the rapid's
/// axes tilt no further than the larger of its ends'. `clearance_z` receives the lowest tool z while
/// linking.
[[nodiscard]] std::vector<ToolPosition> link_segments(const std::vector<std::vector<ToolPosition>>& segments,
                                                      const Cutter& cutter, const std::vector<ToolCylinder>& body,
                                                      double part_top_z,
                                                      const MotionOptions& options, double& clearance_z);

}  // namespace vcrf
