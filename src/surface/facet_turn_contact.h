// The first turn at which the tool, turning about its pivot axis (the circular rays' motion), meets a
// plane, and where: the closed form of the circular-ray cost over a facet (docs/meshes.md, "Closed-form
// facets"). The tool's hull (its torus's outer half with the flat faces) clears the plane n . x = c,
// n towards the tool, exactly while
//   g(b) = n . C(b) - c - Ri - Ro sqrt(1 - (n . t(b))^2)  >  0,
// C(b) the major circle's centre and t(b) the axis after the turn b; g = 0 is a touch at the hull's
// support point. With u = tan(b / 2), g = 0 squared is a quartic in u, solved on [0, tan(max / 2)].
#pragma once

#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"

namespace vcrf {

struct FacetTurnContact {
  /// Inside: the lowest turn inside the facet, away from the excluded ball, is at `point` (on the facet's
  /// plane). NoInteriorMinimum: no point there is lower than every point of its edges (the callers
  /// search the edges) and of the ball's rim. NoClosedForm: the facet is degenerate, is touched by the
  /// tool before it turns (away from the ball) or along a whole circle (its normal on the axis): it must
  /// be searched.
  enum class Kind { Inside, NoInteriorMinimum, NoClosedForm } kind;
  Vec3 point;
  /// The facet reaches into the excluded ball: its lowest cost may also lie on the ball's rim
  /// (lowest_on_excluded_rim), which the closed form leaves to the caller.
  bool reaches_excluded = false;
};

/// The facet a, b, c (world coordinates) under the turning tool `shape`.
[[nodiscard]] FacetTurnContact facet_turn_contact(const Vec3& a, const Vec3& b, const Vec3& c,
                                                  const TurnTouchShape& shape);

struct RimLowest {
  Vec3 point;
  double value;
};

/// The lowest `cost` on the circle where the excluded ball's sphere meets the facet's plane, inside the
/// facet (just outside the ball): a scan of the circle and Brent's method about its best point, to
/// `tol_radians` of the circle's angle. +infinity where no point of it lies inside the facet.
[[nodiscard]] RimLowest lowest_on_excluded_rim(const Vec3& a, const Vec3& b, const Vec3& c, const TurnTouchShape& shape,
                                               const PointCost& cost, double tol_radians);

}  // namespace vcrf
