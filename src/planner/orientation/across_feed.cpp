#include "planner/orientation/across_feed.h"

#include <cmath>

namespace vcrf {

std::optional<Vec3> AcrossFeedRule::drop_axis(const OrientationContext& at) const {
  const std::optional<TangentDirections> dirs = tangent_directions(at.normal, at.feed);
  if (!dirs) return std::nullopt;
  return (std::cos(kPolicyLean) * at.normal + std::sin(kPolicyLean) * dirs->across).normalized();
}

}  // namespace vcrf
