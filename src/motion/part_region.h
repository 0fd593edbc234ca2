// The XY region to machine: where the part lies under a vertical line (its outline, holes excluded),
// within the user's boundary polygon if one is given.
#pragma once

#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"
#include "vcrf/polygon.h"

namespace vcrf {


class PartRegion {
 public:
  /// @throw InputError for a boundary of fewer than 3 vertices, with non-finite ones, or of no area.
  PartRegion(const PartSurface& part, std::vector<Vec2> boundary);

  /// The part lies under `xy` and `xy` is inside the boundary (if any).
  [[nodiscard]] bool covers(const Vec2& xy) const;

  /// `xy` is inside the boundary (always, without one).
  [[nodiscard]] bool inside_boundary(const Vec2& xy) const { return boundary_.empty() || inside_polygon(boundary_, xy); }

  /// Some point within `probe_mm` of `xy` (eight directions) is off the part: `xy` lies on the part's
  /// edge (the boundary polygon bounds where the tool goes, not where it may touch).
  [[nodiscard]] bool near_part_edge(const Vec2& xy, double probe_mm) const;

  [[nodiscard]] const PartSurface& part() const { return part_; }

  /// The part's XY bounds (not reduced by the boundary).
  [[nodiscard]] const Box3& bounds() const { return bounds_; }

 private:
  const PartSurface& part_;
  std::vector<Vec2> boundary_;
  Box3 bounds_;
};

}  // namespace vcrf
