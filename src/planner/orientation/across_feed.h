// Across the feed: the drop axis leans from the normal at P by kPolicyLean towards the side-step
// direction, so the tool touches first on that side of the pass (P lies across the feed from the
// axis) and its pivot axis e x t lies along the feed. The tilt then rolls the tool across the feed,
// lowering its other side: the second contact Q lands across the feed from P, Ro + Ro... apart (on a
// cylindrical trough of radius rho, 2 Ro rho / (rho - Ri) apart), and on a plane the roll ends with the
// axis along the normal, flat on the surface (docs/scallop.md, "Orientation policies").
#pragma once

#include "planner/orientation/orientation_rule.h"

namespace vcrf {

class AcrossFeedRule final : public OrientationRule {
 public:
  [[nodiscard]] std::optional<Vec3> drop_axis(const OrientationContext& at) const override;
};

}  // namespace vcrf
