#include "motion/part_region.h"

#include <array>
#include <cmath>

#include "vcrf/error.h"

namespace vcrf {

PartRegion::PartRegion(const PartSurface& part, std::vector<Vec2> boundary)
    : part_(part), boundary_(std::move(boundary)), bounds_(part.bounds()) {
  if (boundary_.empty()) return;
  if (boundary_.size() < 3)
    throw InputError("the boundary polygon needs at least 3 vertices, got " + std::to_string(boundary_.size()));
  double twice_area = 0;
  for (std::size_t i = 0, j = boundary_.size() - 1; i < boundary_.size(); j = i++) {
    if (!boundary_[i].allFinite()) throw InputError("boundary vertex " + std::to_string(i + 1) + " is not finite");
    twice_area += boundary_[j].x() * boundary_[i].y() - boundary_[i].x() * boundary_[j].y();
  }
  if (!(std::abs(twice_area) > 0)) throw InputError("the boundary polygon encloses no area");
}

bool PartRegion::covers(const Vec2& xy) const {
  return inside_boundary(xy) && part_.height_at(xy).has_value();
}

bool PartRegion::near_part_edge(const Vec2& xy, double probe_mm) const {
  constexpr double kDiagonal = 0.70710678118654752;
  static constexpr std::array<std::array<double, 2>, 8> kDirections{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {kDiagonal, kDiagonal}, {kDiagonal, -kDiagonal}, {-kDiagonal, kDiagonal},
       {-kDiagonal, -kDiagonal}}};
  for (const auto& d : kDirections)
    if (!part_.height_at(xy + probe_mm * Vec2(d[0], d[1]))) return true;
  return false;
}

}  // namespace vcrf
