#include "planner/orientation/orientation_rule.h"

#include <cmath>

#include "planner/orientation/across_feed.h"
#include "planner/orientation/curvature_matched.h"

namespace vcrf {

const char* to_string(OrientationPolicy policy) {
  switch (policy) {
    case OrientationPolicy::Paper: return "paper";
    case OrientationPolicy::AcrossFeed: return "across-feed";
    case OrientationPolicy::CurvatureMatched: return "curvature-matched";
  }
  return "unknown";
}

std::optional<TangentDirections> tangent_directions(const Vec3& normal, const Vec2& feed) {
  const Vec3 f(feed.x(), feed.y(), 0);
  const Vec3 along = f - f.dot(normal) * normal;
  constexpr double kFeedInPlane = 1e-6;  // |feed's tangential part|: below it the surface faces along the feed
  if (!(along.norm() > kFeedInPlane)) return std::nullopt;
  TangentDirections out;
  out.along = along.normalized();
  out.across = out.along.cross(normal);
  return out;
}

std::unique_ptr<OrientationRule> make_orientation_rule(OrientationPolicy policy) {
  switch (policy) {
    case OrientationPolicy::Paper: return nullptr;
    case OrientationPolicy::AcrossFeed: return std::make_unique<AcrossFeedRule>();
    case OrientationPolicy::CurvatureMatched: return std::make_unique<CurvatureMatchedRule>();
  }
  return nullptr;
}

}  // namespace vcrf
