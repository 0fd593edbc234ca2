// The XY-parallel footprint: passes separated by the side step, positions along each pass separated
// by the forward step, with a lift position before the first and after the last cut of each pass.
#pragma once

#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/toolpath.h"

namespace vcrf {

enum class PassAxis { Y, X };  ///< the direction the passes run in

struct FootprintSpec {
  // Passes at across_start, across_start + side_step, ... below across_end, then one at across_end.
  double across_start = 0, across_end = 150, side_step = 18;
  // Cuts at along_start, along_start + forward_step, ... up to along_end (the last may fall short of
  // it by less than a step, then along_end itself is added); lifts one step outside each end.
  double along_start = 0, along_end = 150, forward_step = 2;
  PassAxis axis = PassAxis::Y;
  bool zigzag = false;  ///< reverse every other pass
  bool lifts = true;
};

struct FootprintPoint {
  int pass = 0;
  int index = 0;
  Vec2 xy{0, 0};
  PositionKind kind = PositionKind::Cut;
};

/// Stations start, start + step, ... that stay below end by more than a hundredth of a step, then end
/// itself (a station that close to end is moved onto it). Expects finite values, step > 0, end >= start.
[[nodiscard]] std::vector<double> evenly_spaced(double start, double end, double step);

/// @throw InputError for non-finite values, non-positive steps, reversed extents, or too many positions.
[[nodiscard]] std::vector<FootprintPoint> make_footprint(const FootprintSpec& spec);

/// The paper's footprint: passes at x = 0, 18, ..., 144 and 150, y = -2 (lift), 0, 2, ..., 150, 152 (lift).
[[nodiscard]] FootprintSpec paper_footprint();

/// A footprint over the XY bounds of a surface, with the paper's steps.
[[nodiscard]] FootprintSpec footprint_over(const Box3& bounds);

}  // namespace vcrf
