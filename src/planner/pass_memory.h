// Warm starts along a pass: what one position hands the next. Neighbouring positions of a pass are a
// few mm apart, so their contacts are too; the next position's searches start from these first, and its
// other starts are searched only where the samples leave room for a better contact (docs/method.md,
// "Warm starts along a pass").
#pragma once

#include <optional>

#include "sampling/sample_neighbours.h"
#include "vcrf/part_surface.h"

namespace vcrf {

/// Positions farther apart than this (mm) are not neighbours along a pass: beyond a few forward steps
/// one position's contacts say little about the next one's, and it starts cold.
inline constexpr double kWarmReachMm = 5;

/// A discrete minimum whose sample lies within this many sample spacings of a contact already found
/// is in that contact's basin: the samples' lattice puts a basin's lowest sample within a cell's
/// diagonal (sqrt 2 spacings) of its bottom.
inline constexpr double kSameBasinSpacings = 1.5;

struct PassMemory {
  std::optional<Vec2> xy;         ///< footprint of the position remembered; none at a pass's start
  std::optional<SurfacePoint> q[2];  ///< its separate contact in each sense (positive, negative), if any

  /// Whether a position at `at` may start from this memory.
  [[nodiscard]] bool reaches(const Vec2& at) const { return xy && (*xy - at).norm() <= kWarmReachMm; }
};

/// Whether a start whose cost is `cost` with rise `rise` (DiscreteMinimum) may still hold a contact
/// better than `best` by more than `slack`. Its basin's bottom lies at most rise / 4 below it: in a
/// basin about quadratic along the line through a lattice neighbour, the discrete minimum is within
/// half a step h of the bottom (excess a h^2 / 8 at most) and the neighbour beyond it rises by at least
/// a h^2 / 2.
[[nodiscard]] inline bool may_improve(double cost, double rise, double best, double slack) {
  return cost - rise / 4 < best - slack;
}

}  // namespace vcrf
