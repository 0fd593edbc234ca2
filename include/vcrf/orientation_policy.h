// Which orientation the planner turns the tool in before its tilt search (docs/scallop.md,
// "Orientation policies"): the pose pipeline is drop along an axis -> pivot frame at P -> tilt search
// -> choice, and the policy picks the axis the drop is taken along, so the plane the tool tilts in.
#pragma once

#include "vcrf/geometry.h"

namespace vcrf {

enum class OrientationPolicy {
  /// The paper's: the tool is dropped vertically and tilts in the vertical plane through P (default).
  Paper,
  /// Leant across the feed, so that P lies to one side of the pass and the tilt rolls the tool about
  /// an axis along the feed: a second contact Q lands across the feed (a wide strip on concave ground).
  AcrossFeed,
  /// Leant along the feed, so that the tilt rolls the tool about an axis across the feed until its
  /// cross-feed curvature at P matches the surface's (P's tilt limit) or a second contact stops it.
  CurvatureMatched,
};

struct OrientationOptions {
  OrientationPolicy policy = OrientationPolicy::Paper;
  /// The direction of the passes in XY (the raster's d); the policies lean the tool relative to it.
  Vec2 feed_direction{0, 1};
};

[[nodiscard]] const char* to_string(OrientationPolicy policy);

}  // namespace vcrf
