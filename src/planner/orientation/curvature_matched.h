// Curvature matched: the drop axis leans from the normal at P by kPolicyLean along the feed, so the
// tool touches first ahead of its axis and its pivot axis e x t lies across the feed. The tilt then rolls
// the lean back until the tool's own curvature across the feed at P, cos(mu) / (Ro + Ri cos(mu)) at
// insert angle mu, equals the surface's there (P's tilt limit, docs/method.md: the roll stops where
// turning further would cut in at P), unless a second contact stops it first. With the tool leant by
// lambda along the feed that curvature is sin(lambda) / (Ro + Ri sin(lambda)): on a cylindrical trough of
// radius rho across the feed the roll ends at sin(lambda) = Ro / (rho - Ri), the lean at which the swept
// cross-feed profile (the ellipse of semi-axes Ro and Ro sin(lambda) offset by Ri) has the trough's
// radius at its bottom; on a convex cross section it ends on the inner half of the insert, whose
// azimuthal curvature is negative (docs/scallop.md, "Orientation policies").
#pragma once

#include "planner/orientation/orientation_rule.h"

namespace vcrf {

class CurvatureMatchedRule final : public OrientationRule {
 public:
  [[nodiscard]] std::optional<Vec3> drop_axis(const OrientationContext& at) const override;
};

}  // namespace vcrf
