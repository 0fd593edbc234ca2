// The verifier's samples of trimmed faces: the grid points kept are exactly those PartFace::contains
// accepts, the trim's edges are sampled, and every point of the face lies within the coverage of a
// sample (checked by brute force on a fine grid).
#include "verify/face_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>
#include <utility>

#include "support/part_shapes.h"

namespace vcrf {
namespace {

/// A star of 2 n vertices about (0.45, 0.55), radii alternating 0.3 and 0.12, with a square hole in
/// its middle, on z = 0 over [0, 40]^2 (x = 40 u, y = 40 v).
Part star_part() {
  ParamLoop star;
  const int n = 23;
  for (int k = 0; k < 2 * n; ++k) {
    const double a = M_PI * k / n, r = k % 2 == 0 ? 0.3 : 0.12;
    star.push_back(Vec2(0.45, 0.55) + r * Vec2(std::cos(a), std::sin(a)));
  }
  const ParamLoop hole{Vec2(0.42, 0.52), Vec2(0.48, 0.52), Vec2(0.48, 0.58), Vec2(0.42, 0.58)};
  const BezierPatch plane({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}});
  return test::trimmed_part(plane, {star, hole});
}

TEST(FaceSamples, AGridPointIsKeptExactlyWhenTheTrimContainsIt) {
  const Part part = star_part();
  const PartFace& face = part.faces()[0];
  const verify::FaceSamples samples(part, 0.3, 2.0);
  const verify::FaceGrid& g = samples.grid(0);
  std::set<std::pair<int, int>> kept;
  int on_trim = 0;
  for (const verify::FaceSample& s : samples.samples()) {
    const Vec2 uv = g.parameter(s.t);
    const double a = s.t.x() * g.steps_u, b = s.t.y() * g.steps_v;
    const bool grid_point = std::abs(a - std::round(a)) < 1e-9 && std::abs(b - std::round(b)) < 1e-9;
    if (face.trim_distance(uv) < 1e-12) {
      ++on_trim;  // an edge sample (or a grid point on an edge)
      continue;
    }
    EXPECT_TRUE(face.contains(uv)) << "a sample outside the trim at " << uv.transpose();
    EXPECT_TRUE(grid_point);
    kept.insert({static_cast<int>(std::lround(a)), static_cast<int>(std::lround(b))});
  }
  EXPECT_GT(on_trim, 300);
  int expected = 0;
  for (int a = 0; a <= g.steps_u; ++a)
    for (int b = 0; b <= g.steps_v; ++b) {
      const Vec2 uv = g.parameter(Vec2(static_cast<double>(a) / g.steps_u, static_cast<double>(b) / g.steps_v));
      if (face.trim_distance(uv) < 1e-12 || !face.contains(uv)) continue;
      ++expected;
      EXPECT_TRUE(kept.count({a, b})) << "grid point " << a << ", " << b << " inside the trim is missing";
    }
  EXPECT_EQ(static_cast<int>(kept.size()), expected);
}

TEST(FaceSamples, EveryPointOfATrimmedFaceIsWithinTheCoverageOfASample) {
  const Part part = star_part();
  const PartFace& face = part.faces()[0];
  const double spacing = 0.5;
  const verify::FaceSamples samples(part, spacing, 2.0);
  EXPECT_DOUBLE_EQ(samples.coverage_mm(), 1.25 * spacing);
  double worst = 0;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Vec2 uv(static_cast<double>(i) / n, static_cast<double>(j) / n);
      if (!face.contains(uv)) continue;
      const Vec3 p = face.surface->point(uv);
      double nearest = 1e300;
      samples.for_each_within(Vec2(p.x(), p.y()), 2 * spacing,
                              [&](const verify::FaceSample& s) { nearest = std::min(nearest, (s.p - p).norm()); });
      worst = std::max(worst, nearest);
    }
  EXPECT_LE(worst, samples.coverage_mm());
  EXPECT_GT(worst, 0.3 * spacing) << "the bound is not vacuous";
}

}  // namespace
}  // namespace vcrf
