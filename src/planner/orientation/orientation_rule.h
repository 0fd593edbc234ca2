// One interface for the orientation policies (vcrf/orientation_policy.h): given where the vertical
// drop touched and the surface's normal there, the axis the tool is dropped along instead. The drop
// along that axis, the pivot frame at its contact P and the exact tilt search then run as for the
// paper's orientation (oriented_drop.h): the policy only chooses the frame, so every pose stays exact
// and gouge-free. Math: docs/scallop.md, "Orientation policies".
#pragma once

#include <memory>
#include <numbers>
#include <optional>

#include "vcrf/geometry.h"
#include "vcrf/orientation_policy.h"

namespace vcrf {

/// Where a policy is asked for an axis: a contact and the directions around it.
struct OrientationContext {
  Vec3 p;       ///< the contact the axis is chosen for
  Vec3 normal;  ///< unit surface normal there, towards the tool (z > 0 on a part cut from above)
  Vec2 feed;    ///< unit direction of the passes in XY
};

/// The feed's direction in the tangent plane at P and the direction across it there.
struct TangentDirections {
  Vec3 along;   ///< the feed projected on the tangent plane, unit
  Vec3 across;  ///< along x normal: +x for a feed along +y on a horizontal surface (the side-step direction)
};

/// None where the feed direction is (nearly) along the normal: no feed in the tangent plane.
[[nodiscard]] std::optional<TangentDirections> tangent_directions(const Vec3& normal, const Vec2& feed);

/// The lean (radians) of the drop axis from the normal at P, towards the side P is to lie on. It must
/// beat the turn of the normal across the tool's width (2 Ro times the surface's curvature: 3 deg on the
/// paper's patches, radius 250 mm) so that P lands on the chosen side, and it is what the tilt then
/// rolls back: 10 deg leaves room for both and keeps the pose close to the surface normal.
inline constexpr double kPolicyLean = 10 * std::numbers::pi / 180;

class OrientationRule {
 public:
  virtual ~OrientationRule() = default;
  /// The unit axis to drop the tool along for a contact at `at`; none: the vertical drop (the paper's).
  [[nodiscard]] virtual std::optional<Vec3> drop_axis(const OrientationContext& at) const = 0;
};

/// The rule of `policy`; nullptr for the paper's orientation (the vertical drop, no rule).
[[nodiscard]] std::unique_ptr<OrientationRule> make_orientation_rule(OrientationPolicy policy);

}  // namespace vcrf
