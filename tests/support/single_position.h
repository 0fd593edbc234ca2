// What the verifier's brute-force tests share: the depth of a point inside a vertical cutter (from
// tool_distance.h, the tests' own closed form) and a toolpath of one vertical cut position, checked
// without the motion.
#pragma once

#include "support/tool_distance.h"
#include "vcrf/toolpath.h"
#include "vcrf/verifier.h"

namespace vcrf::test {

/// Depth of x inside the cutter whose insert centres' circle is about `centre`, axis z.
inline double vertical_depth(const Cutter& cutter, const Vec3& centre, const Vec3& x) {
  ToolPosition pose;
  pose.tip = centre - cutter.ri * Vec3(0, 0, 1);
  pose.axis = Vec3(0, 0, 1);
  return -signed_distance_to_tool(cutter, pose, x);
}

/// One cut position, tip at `tip`, axis z.
inline Toolpath single_vertical_position(const Vec3& tip) {
  ToolPosition pos;
  pos.tip = tip;
  pos.axis = Vec3(0, 0, 1);
  Toolpath path;
  path.positions = {pos};
  return path;
}

/// The default options without the motion check.
inline VerifyOptions positions_only() {
  VerifyOptions opt;
  opt.check_motion = false;
  return opt;
}

}  // namespace vcrf::test
