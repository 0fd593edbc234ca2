#include "motion/raster_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "vcrf/error.h"
#include "vcrf/footprint.h"

namespace vcrf {
namespace {

constexpr int kLineSamples = 200'000;     // most points scanned along one pass line
constexpr double kEdgeTolerance = 1e-7;   // mm: where a covered stretch ends, by bisection
constexpr int kMaxStations = 50'000'000;  // keeps a mistyped step from exhausting memory

/// The point where `covered(t)` changes between t_in (covered) and t_out (not), by bisection.
template <class Covered>
double bisect_edge(double t_in, double t_out, Covered&& covered) {
  for (int it = 0; it < 200 && std::abs(t_out - t_in) > kEdgeTolerance; ++it) {
    const double mid = 0.5 * (t_in + t_out);
    (covered(mid) ? t_in : t_out) = mid;
  }
  return t_in;
}

struct Extent {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  [[nodiscard]] bool empty() const { return !(lo <= hi); }
};

}  // namespace

RasterFrame::RasterFrame(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180;
  d = Vec2(std::cos(a), std::sin(a));
  n = Vec2(std::sin(a), -std::cos(a));  // d turned clockwise: +x for passes along +y
}

namespace {

/// The part's box along the passes (along d).
Extent box_along(const PartRegion& region, const RasterFrame& frame) {
  const Box3& box = region.bounds();
  Extent box_t;
  for (double x : {box.min.x(), box.max.x()})
    for (double y : {box.min.y(), box.max.y()}) box_t.add(frame.d.dot(Vec2(x, y)));
  return box_t;
}

}  // namespace

AcrossExtent across_extent(const PartRegion& region, const RasterFrame& frame) {
  // The part's samples inside the boundary, the extreme ones bisected outwards (the true extreme lies
  // within a sample spacing of a sample).
  const SampleSet& samples = region.part().samples();
  const double reach = 2 * samples.spacing_mm + 1e-9;
  Extent across;
  Vec2 lowest(0, 0), highest(0, 0);
  for (const Vec3& p : samples.points) {
    const Vec2 xy = p.head<2>();
    if (!std::isfinite(p.z()) || !region.inside_boundary(xy)) continue;  // a sample lies on the part
    const double a = frame.n.dot(xy);
    if (a < across.lo) across.lo = a, lowest = xy;
    if (a > across.hi) across.hi = a, highest = xy;
  }
  if (!across.empty()) {
    const auto outwards = [&](const Vec2& from, double sign) {
      const auto covered = [&](double s) { return region.covers(from + s * sign * frame.n); };
      return frame.n.dot(from) + sign * bisect_edge(0.0, reach, covered);
    };
    across.lo = outwards(lowest, -1), across.hi = outwards(highest, +1);
  }
  if (across.empty()) throw InputError("the boundary lies entirely off the part: no raster pass crosses it");
  return {across.lo, across.hi};
}

std::vector<RasterStation> pass_stations(const PartRegion& region, const MotionOptions& options, double a, int pass) {
  const RasterFrame frame(options.raster_angle_deg);
  const Extent box_t = box_along(region, frame);
  const auto at = [&](double a_, double t) -> Vec2 { return a_ * frame.n + t * frame.d; };
  const double step_t = std::max({options.forward_step_mm / 4, (box_t.hi - box_t.lo) / kLineSamples, 1e-9});
  const double t_lo = box_t.lo - step_t, t_hi = box_t.hi + step_t;
  const auto covered = [&](double t) { return region.covers(at(a, t)); };
  std::vector<std::array<double, 2>> stretches;
  bool inside = false;
  double start = 0, previous = t_lo;
  // An integer counter, not t += step_t: far out (t ~ 1e9 mm) a step below the spacing of doubles would
  // leave t where it is for ever. At most (t_hi - t_lo) / step_t + 1 <= kLineSamples + 3 points.
  for (long k = 0;; ++k) {
    const double t = std::min(t_lo + static_cast<double>(k) * step_t, t_hi);
    const bool c = covered(t);
    if (c && !inside) start = bisect_edge(t, previous, covered);
    if (!c && inside) stretches.push_back({start, bisect_edge(previous, t, covered)});
    inside = c, previous = t;
    if (t >= t_hi) break;
  }
  if (inside) stretches.push_back({start, t_hi});
  // Overhang, then merge what now overlaps.
  std::vector<std::array<double, 2>> merged;
  for (auto [s0, s1] : stretches) {
    s0 -= options.overhang_mm, s1 += options.overhang_mm;
    if (s1 < s0) continue;
    if (!merged.empty() && s0 <= merged.back()[1]) merged.back()[1] = std::max(merged.back()[1], s1);
    else merged.push_back({s0, s1});
  }
  std::vector<RasterStation> line;
  for (std::size_t k = 0; k < merged.size(); ++k)
    for (const double t : evenly_spaced(merged[k][0], merged[k][1], options.forward_step_mm))
      line.push_back({pass, static_cast<int>(k), at(a, t)});
  if (options.zigzag && pass % 2 == 1) std::reverse(line.begin(), line.end());
  return line;
}

RasterLayout raster_layout(const PartRegion& region, const MotionOptions& options) {
  const RasterFrame frame(options.raster_angle_deg);
  const AcrossExtent across = across_extent(region, frame);
  RasterLayout layout;
  for (const double a : evenly_spaced(across.lo, across.hi, options.side_step_mm)) {
    std::vector<RasterStation> line = pass_stations(region, options, a, layout.passes);
    if (line.empty()) continue;
    ++layout.passes;
    layout.stations.insert(layout.stations.end(), line.begin(), line.end());
    if (layout.stations.size() > static_cast<std::size_t>(kMaxStations))
      throw InputError("the raster has more than " + std::to_string(kMaxStations) + " positions: steps too small?");
  }
  if (layout.stations.empty()) throw InputError("no raster pass crosses the part after the overhang");
  return layout;
}

}  // namespace vcrf
