// The ball-end mill's scallop in closed form (docs/scallop.md, "A ball-end mill in closed form") and the
// passes it needs over a part, stepped across with the surface's cross-feed curvature pass by pass.
#include "vcrf/ball_side_step.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "motion/part_region.h"
#include "motion/raster_layout.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Finite differences of height_at this far apart: on the paper's patches (curvature radii of 250 mm
/// and more) the truncation error is below 1e-5 of the curvature; on a mesh the stencil spans a few
/// facets, so it measures the facets' mean bending, not each crease.
constexpr double kCurvatureStepMm = 2.0;
/// The inverse's bisection stops when the bracket is this narrow.
constexpr double kStepToleranceMm = 1e-12;
/// Below this |x| the series of sin(x) / x (error < 1e-17).
constexpr double kSincSeries = 1e-4;
/// Pass lines this close across are the same line.
constexpr double kSameLineMm = 1e-9;

double sinc(double x) { return std::abs(x) < kSincSeries ? 1 - x * x / 6 : std::sin(x) / x; }

void check_ball(double radius, double curvature) {
  if (!(radius > 0) || !std::isfinite(radius)) throw InputError("the ball's radius must be a positive number of mm");
  if (!std::isfinite(curvature)) throw InputError("the cross section's curvature must be finite");
  if (curvature * radius <= -1)
    throw InputError("a concave cross section of radius " + std::to_string(-1 / curvature) +
                     " mm is tighter than the ball (" + std::to_string(radius) + " mm): it cannot touch it at one point");
}

/// The surface's shape across the feed at one station: the cross-feed normal curvature (convex > 0), the
/// normal's vertical component, the cross-feed unit tangent's component along n, and the ball centre.
struct CrossShape {
  double curvature = 0, normal_z = 1, across = 1;
  Vec3 centre{0, 0, 0};
};

/// The shape at `xy` from a 3 x 3 stencil of heights kCurvatureStepMm apart in the frame (n, d); where the
/// stencil leaves the part, the stencil is moved inwards by one step (the part's edges). None if no
/// stencil fits.
std::optional<CrossShape> cross_shape(const PartSurface& part, const RasterFrame& frame, const Vec2& xy, double radius) {
  const double h = kCurvatureStepMm;
  const std::optional<double> z0 = part.height_at(xy);
  if (!z0) return std::nullopt;
  for (const int su : {0, 1, -1})
    for (const int sv : {0, 1, -1}) {
      const Vec2 c = xy + h * (su * frame.n + sv * frame.d);
      std::array<double, 9> z{};
      bool complete = true;
      for (int i = -1; i <= 1 && complete; ++i)
        for (int j = -1; j <= 1 && complete; ++j) {
          const std::optional<double> zij = part.height_at(c + h * (i * frame.n + j * frame.d));
          if (!zij) complete = false;
          else z[(i + 1) * 3 + (j + 1)] = *zij;
        }
      if (!complete) continue;
      const auto at = [&](int i, int j) { return z[(i + 1) * 3 + (j + 1)]; };
      // Derivatives in the frame (u along n, v along d) at the stencil's centre; the Hessian is taken as
      // constant over the step it was moved by.
      const double fu = (at(1, 0) - at(-1, 0)) / (2 * h), fv = (at(0, 1) - at(0, -1)) / (2 * h);
      const double fuu = (at(1, 0) - 2 * at(0, 0) + at(-1, 0)) / (h * h);
      const double fvv = (at(0, 1) - 2 * at(0, 0) + at(0, -1)) / (h * h);
      const double fuv = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
      // The gradient at xy itself (moved back along the Hessian).
      const double gu = fu - su * h * fuu - sv * h * fuv, gv = fv - su * h * fuv - sv * h * fvv;
      const double w = std::sqrt(1 + gu * gu + gv * gv);
      const Vec3 normal(-gu / w, -gv / w, 1 / w);    // in (u, v, z)
      const Vec3 feed = Vec3(0, 1, gv).normalized();  // the tangent along the pass
      Vec3 t = normal.cross(feed).normalized();       // the tangent across it
      if (t.x() < 0) t = -t;
      const double second = (t.x() * t.x() * fuu + 2 * t.x() * t.y() * fuv + t.y() * t.y() * fvv) / w;
      CrossShape s;
      s.curvature = -second;  // the surface bending away from the tool (a hill) is convex
      s.normal_z = 1 / w;
      s.across = t.x();
      const Vec2 n_xy = normal.x() * frame.n + normal.y() * frame.d;
      s.centre = Vec3(xy.x(), xy.y(), *z0) + radius * Vec3(n_xy.x(), n_xy.y(), normal.z());
      return s;
    }
  return std::nullopt;
}

/// What one pass line needs: the smallest step across over its stations, the curvature that set it, and
/// the ball centre's path length.
struct LineNeed {
  bool crosses = false;
  double step = kInf, curvature = 0, length = 0;
};

LineNeed line_need(const PartSurface& part, const PartRegion& region, const RasterFrame& frame,
                   const MotionOptions& options, double a, double radius, double target) {
  LineNeed need;
  const std::vector<RasterStation> stations = pass_stations(region, options, a, 0);
  need.crosses = !stations.empty();
  Vec3 previous(0, 0, 0);
  bool have_previous = false;
  int previous_interval = -1;
  for (const RasterStation& st : stations) {
    const std::optional<CrossShape> s = cross_shape(part, frame, st.xy, radius);
    if (!s) {
      have_previous = false;
      continue;
    }
    const double step = ball_side_step_mm(radius, s->curvature, target * s->normal_z) * s->across;
    if (step < need.step) need.step = step, need.curvature = s->curvature;
    if (have_previous && st.interval == previous_interval) need.length += (s->centre - previous).norm();
    previous = s->centre, have_previous = true, previous_interval = st.interval;
  }
  return need;
}

}  // namespace

double ball_ridge_mm(double radius, double curvature, double step_mm) {
  check_ball(radius, curvature);
  if (!(step_mm > 0) || !std::isfinite(step_mm)) throw InputError("the ball's step must be a positive number of mm");
  const double r = radius, k = curvature, s = step_mm;
  if (s * std::abs(k) >= std::numbers::pi) return kInf;  // contacts half a circle apart or more
  // Ball centres on the offset circle of radius a = 1/k + R (a line for k = 0), 2 a sin(phi/2) apart,
  // phi = s |k|; the crest is where the two balls' sections meet, on the bisector (docs/scallop.md).
  const double half_chord = (1 + r * k) * (s / 2) * sinc(s * k / 2);  // a sin(phi / 2)
  const double q = half_chord * half_chord;
  if (q > r * r) return kInf;  // the balls' sections no longer meet
  const double sag = (1 + r * k) * k * s * s / 8 * std::pow(sinc(s * k / 4), 2);  // 2 a sin^2(phi / 4)
  return q / (r + std::sqrt(r * r - q)) - sag;  // R - sqrt(R^2 - q) - sag, without the cancellation
}

double ball_side_step_mm(double radius, double curvature, double target_mm) {
  check_ball(radius, curvature);
  if (!(target_mm > 0) || !std::isfinite(target_mm)) throw InputError("the scallop target must be a positive number of mm");
  double lo = 0, hi = radius;
  while (ball_ridge_mm(radius, curvature, hi) < target_mm) lo = hi, hi *= 2;  // ends: +inf beyond the domain
  while (hi - lo > kStepToleranceMm) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (ball_ridge_mm(radius, curvature, mid) <= target_mm ? lo : hi) = mid;
  }
  return lo;
}

BallStepReport ball_side_steps(const PartSurface& part, const MotionOptions& options, double radius, double target_mm,
                               int max_passes) {
  options.validate();
  check_ball(radius, 0);
  if (!(target_mm > 0) || !std::isfinite(target_mm)) throw InputError("the scallop target must be a positive number of mm");
  const PartRegion region(part, options.boundary);
  const RasterFrame frame(options.raster_angle_deg);
  AcrossExtent extent = across_extent(region, frame);
  constexpr double kEdgeInsetMm = 1e-6;  // as the scallop search: a line on a straight edge is in or out by rounding
  if (extent.hi - extent.lo > 4 * kEdgeInsetMm) extent.lo += kEdgeInsetMm, extent.hi -= kEdgeInsetMm;

  BallStepReport out;
  double a = extent.lo;
  LineNeed here = line_need(part, region, frame, options, a, radius, target_mm);
  for (;;) {
    if (here.crosses) {
      out.offsets_mm.push_back(a);
      out.cutting_length_mm += here.length;
    }
    if (a >= extent.hi - kSameLineMm) break;
    if (static_cast<int>(out.offsets_mm.size()) >= max_passes)
      throw InputError("the ball needs more than " + std::to_string(max_passes) + " passes over this part");
    if (!std::isfinite(here.step)) here.step = ball_side_step_mm(radius, 0, target_mm);  // no stencil fits: a plane
    // Sized by this line's worst station and, if the next line's is worse, by that one.
    double step = here.step, curvature = here.curvature;
    double next = std::min(extent.hi, a + step);
    LineNeed there = line_need(part, region, frame, options, next, radius, target_mm);
    if (there.step < step) {
      step = there.step, curvature = there.curvature;
      next = std::min(extent.hi, a + step);
      there = line_need(part, region, frame, options, next, radius, target_mm);
    }
    out.curvatures.push_back(curvature);
    a = next;
    here = there;
  }
  out.passes = static_cast<int>(out.offsets_mm.size());
  if (out.passes == 0) throw InputError("no pass line crosses the part");
  return out;
}

}  // namespace vcrf
