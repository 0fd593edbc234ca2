#include "planner/orientation/curvature_matched.h"

#include <cmath>

namespace vcrf {

std::optional<Vec3> CurvatureMatchedRule::drop_axis(const OrientationContext& at) const {
  const std::optional<TangentDirections> dirs = tangent_directions(at.normal, at.feed);
  if (!dirs) return std::nullopt;
  return (std::cos(kPolicyLean) * at.normal + std::sin(kPolicyLean) * dirs->along).normalized();
}

}  // namespace vcrf
