// Where a toolpath has machined: the region between its first and last pass and between the first
// and last cut positions, bounded by the contacts (the rule and its reasons: docs/simulation.md).
#pragma once

#include <utility>
#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/toolpath.h"

namespace vcrf::simulate {

/// Passes run along a direction `along` (from the first pass's first cut footprint to its last) and
/// follow each other across it. A point is covered when
///   - its along coordinate lies within the contacts' along range and between the first and last cut
///     footprint of both passes on either side of it across (by their mean footprint across; beyond the
///     outermost pass, of that pass alone): a pass elsewhere that ends early (the last one, on a rim)
///     does not take the region away from the passes that run on, and
///   - its across coordinate lies between the outer contact trace of the first pass and that of the
///     last pass: per cut position the contact (p1 or p2) farthest outwards, as a piecewise-linear
///     function of the position's footprint along coordinate (held constant beyond its ends).
/// Cut positions without contacts are left out; no contacts at all: nothing is covered.
class CoveredRegion {
 public:
  explicit CoveredRegion(const Toolpath& path);
  [[nodiscard]] bool contains(double x, double y) const;

 private:
  using Trace = std::vector<std::pair<double, double>>;  // (along, across), sorted by along
  static double interpolate(const Trace& trace, double along);
  Vec2 along_{0, 1}, across_{1, 0};
  struct Span {
    double across, lo, hi;  // a pass's mean footprint across, and its along range
  };
  std::vector<Span> spans_;  // by across
  Trace low_, high_;  // outer traces of the first and last pass
};

}  // namespace vcrf::simulate
