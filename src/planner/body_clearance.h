// The planner's check of a pose against the tool's body, shank and holder (vcrf/tool_body.h): the
// closed-form cylinder-point test over the surface samples that a cylinder can reach.
//
// Reach. A sample X can only be inside a cylinder (radius r, heights [z0, z1]) at a pose (tip T, unit
// axis a, a_z = cos t > 0) if it lies below the part's top Z: the cylinder's points at height h are at
// least T_z + h cos t - r sin t high, so only heights h <= h_top = (Z - T_z + r sin t) / cos t matter,
// and those points lie within h sin t + r of the tip horizontally. Samples are gathered within
// max over cylinders of min(z1, h_top) sin t + r of the tip (all of them when a_z <= 0).
#pragma once

#include <optional>
#include <vector>

#include "sampling/shadow_index.h"
#include "vcrf/geometry.h"
#include "vcrf/sample_set.h"
#include "vcrf/tool_body.h"

namespace vcrf {

struct BodyIntrusion {
  int cylinder = -1;   ///< index into the stack
  Vec3 point{0, 0, 0}; ///< the sample deepest inside it
  double depth_mm = 0; ///< min(rho distance to the wall, distance to either end face): > 0 inside
};

/// Horizontal distance from the tip within which a sample can be inside a cylinder (see above);
/// negative: no cylinder reaches below `top_z`; +infinity: the axis does not point up.
[[nodiscard]] double body_reach_xy(const std::vector<ToolCylinder>& stack, const Vec3& tip, const Vec3& axis,
                                   double top_z);

/// The sample deepest inside any cylinder of `stack` at the pose, if one is deeper than `tolerance_mm`.
/// `ids` is scratch.
[[nodiscard]] std::optional<BodyIntrusion> deepest_body_intrusion(const std::vector<ToolCylinder>& stack,
                                                                  const Vec3& tip, const Vec3& axis,
                                                                  const SampleSet& samples, const ShadowIndex& index,
                                                                  double top_z, double tolerance_mm,
                                                                  std::vector<int>& ids);

}  // namespace vcrf
