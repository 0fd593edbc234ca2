// Whether a point lies inside a closed polygon in the plane: the one crossing-number test that the
// part's trims (in face parameters) and the motion's boundary (in XY) both use.
#pragma once

#include <vector>

#include "vcrf/geometry.h"

namespace vcrf {

/// Even-odd rule: a horizontal ray from `p` crosses the polygon's edges an odd number of times
/// (the last vertex joins the first; either orientation).
[[nodiscard]] inline bool inside_polygon(const std::vector<Vec2>& polygon, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

}  // namespace vcrf
