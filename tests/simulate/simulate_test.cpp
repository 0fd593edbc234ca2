// The simulated machined surface on a flat plane, against the closed-form scallop of parallel passes
// (docs/simulation.md, "Scallops on a plane").
#include "vcrf/simulate.h"

#include <gtest/gtest.h>

#include "simulate/covered_region.h"

#include <algorithm>
#include <cmath>

#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kRo = 6.7, kRi = 6.0, kSideStep = 18.0;

BezierPatch plane() {
  return BezierPatch({{Vec3(-2, -2, 0), Vec3(-2, 40, 0)}, {Vec3(38, -2, 0), Vec3(38, 40, 0)}});
}

/// Passes at x = 0, 18, 36 along y = 0, 2, ..., 38, the axis leant by `lead` towards +y, the tool
/// resting on z = 0 (its circle's lowest point Ro sin(lead) below C), with a lift at each end.
Toolpath parallel_passes(double lead) {
  const Vec3 t(0, std::sin(lead), std::cos(lead)), w(0, std::cos(lead), -std::sin(lead));
  Toolpath path;
  for (int pass = 0; pass < 3; ++pass) {
    const double x = pass * kSideStep;
    auto lift = [&](int index, double y) {
      ToolPosition p;
      p.pass = pass, p.index = index, p.kind = PositionKind::Lift;
      p.footprint = Vec2(x, y), p.tip = Vec3(x, y, 30), p.axis = Vec3(0, 0, 1), p.status = ContactStatus::Lift;
      return p;
    };
    path.positions.push_back(lift(0, -2));
    for (int k = 0; k <= 19; ++k) {
      ToolPosition p;
      p.pass = pass, p.index = k + 1, p.footprint = Vec2(x, 2.0 * k);
      const Vec3 c(x, 2.0 * k, kRo * std::sin(lead) + kRi);
      p.tip = c - kRi * t, p.axis = t;
      p.p1 = c + kRo * w - Vec3(0, 0, kRi);
      path.positions.push_back(p);
    }
    path.positions.push_back(lift(21, 40));
  }
  return path;
}

/// Lowest z at lateral distance d of a torus (axis leant by `lead` in the feed direction) swept along
/// its feed on z = 0: the lower offset by Ri of the ellipse (Ro cos th, -Ro sin(lead) sin th), the
/// circle's projection across the feed. Vertical tool: flat for d <= Ro, then the insert's arc.
double swept_profile(double d, double lead) {
  d = std::abs(d);
  const double a = kRo, b = kRo * std::sin(lead);
  if (b == 0) return d <= a ? 0.0 : kRi - std::sqrt(kRi * kRi - (d - a) * (d - a));
  auto offset = [&](double th) {  // E(th) + Ri n(th), n the outward unit normal
    const double nx = b * std::cos(th), nz = -a * std::sin(th), n = std::hypot(nx, nz);
    return Vec2(a * std::cos(th) + kRi * nx / n, -b * std::sin(th) + kRi * nz / n);
  };
  double lo = 1e-12, hi = M_PI / 2;  // offset(th).x falls from a + Ri to 0
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (offset(mid).x() > d ? lo : hi) = mid;
  }
  return offset(0.5 * (lo + hi)).y() + b + kRi;
}

SimulationReport simulate_plane(double lead, int sub_steps) {
  SimulateOptions options;
  options.grid_mm = 0.25;
  options.sub_steps = sub_steps;
  options.edge_margin_mm = 0;
  return simulate_machining(parallel_passes(lead), plane(), Cutter{CutterKind::Torus, kRo, kRi}, options);
}

/// Largest |simulated height - closed-form profile| over the covered points away from the pass ends.
double profile_error(const SimulationReport& r, double lead) {
  double worst = 0;
  for (int j = 0; j < r.map.ny; ++j)
    for (int i = 0; i < r.map.nx; ++i) {
      const std::size_t k = r.map.at(i, j);
      const double x = r.map.x(i), y = r.map.y(j);
      if (!r.map.covered[k] || y < 14 || y > 24) continue;
      const double d = std::min({std::abs(x), std::abs(x - kSideStep), std::abs(x - 2 * kSideStep)});
      worst = std::max(worst, std::abs(r.map.height(k) - swept_profile(d, lead)));
    }
  return worst;
}

TEST(Simulate, VerticalTorusOnPlaneGivesTheClosedFormScallop) {
  const SimulationReport r = simulate_plane(0, 2);
  const double half = kSideStep / 2;
  const double expected = kRi - std::sqrt(kRi * kRi - (half - kRo) * (half - kRo));  // 0.45832...
  ASSERT_TRUE(r.scallop.found());
  EXPECT_NEAR(r.scallop.mm, expected, 1e-9);
  EXPECT_NEAR(std::fmod(r.scallop.xy.x(), kSideStep), half, 1e-9);
  EXPECT_LT(r.gouge.mm, 1e-9);
  EXPECT_LT(profile_error(r, 0), 1e-9);
  EXPECT_EQ(r.passes, 3);
  EXPECT_EQ(r.segments, 3 * 19);
}

TEST(Simulate, LeantTorusOnPlaneGivesTheEllipseOffsetScallop) {
  const double lead = 20 * M_PI / 180;
  const SimulationReport r = simulate_plane(lead, 2);
  ASSERT_TRUE(r.scallop.found());
  EXPECT_NEAR(r.scallop.mm, swept_profile(kSideStep / 2, lead), 1e-9);
  EXPECT_LT(r.gouge.mm, 1e-9);
  EXPECT_LT(profile_error(r, lead), 1e-8);
}

TEST(Simulate, NoForwardCuspAndNoDependenceOnSubSteps) {
  // Along a pass on a plane the interpolated sweep leaves nothing: the pass lines stay at 0 whether
  // one pose per step is sampled or four, because the lowest pose is refined, not sampled.
  const double lead = 10 * M_PI / 180;
  const SimulationReport coarse = simulate_plane(lead, 1), fine = simulate_plane(lead, 4);
  EXPECT_NEAR(coarse.scallop.mm, fine.scallop.mm, 1e-10);
  for (int j = 0; j < coarse.map.ny; ++j)
    for (int i = 0; i < coarse.map.nx; ++i) {
      const std::size_t k = coarse.map.at(i, j);
      const double x = coarse.map.x(i), y = coarse.map.y(j);
      if (std::abs(x - kSideStep) > 1e-9 || y < 8 || y > 30) continue;
      EXPECT_NEAR(coarse.map.height(k), 0, 1e-9) << "y " << y;
      EXPECT_NEAR(coarse.map.height(k), fine.map.height(k), 1e-10) << "y " << y;
    }
}

TEST(Simulate, CoveredRegionStopsAtTheOuterContacts) {
  const SimulationReport r = simulate_plane(0, 2);
  auto covered = [&](double x, double y) {
    const int i = static_cast<int>(std::lround((x - r.map.x0) / r.map.step));
    const int j = static_cast<int>(std::lround((y - r.map.y0) / r.map.step));
    return r.map.covered[r.map.at(i, j)] != 0;
  };
  EXPECT_TRUE(covered(0, 20));
  EXPECT_TRUE(covered(36, 20));
  EXPECT_FALSE(covered(-1, 20));   // outside the first pass's contacts
  EXPECT_FALSE(covered(37, 20));   // and the last's
  EXPECT_FALSE(covered(20, 39.5));  // beyond the last contact along the passes
}

// Three passes along y, x = 0, 10, 20, the last one ending at y = 20 (as an outer pass stopped by a
// rim): the region between the first two runs on to y = 40; between the last two it ends at 20.
TEST(Simulate, CoveredRegionIsBoundedByThePassesOnEitherSide) {
  Toolpath path;
  for (int pass = 0; pass < 3; ++pass)
    for (int k = 0; k <= (pass == 2 ? 10 : 20); ++k) {
      ToolPosition p;
      p.pass = pass;
      p.footprint = Vec2(10.0 * pass, 2.0 * k);
      p.tip = Vec3(p.footprint.x(), p.footprint.y(), 0), p.axis = Vec3(0, 0, 1);
      p.p1 = p.tip;
      path.positions.push_back(p);
    }
  const simulate::CoveredRegion region(path);
  EXPECT_TRUE(region.contains(5, 30));    // between passes 0 and 1, beyond the last pass's end
  EXPECT_TRUE(region.contains(0, 40));
  EXPECT_TRUE(region.contains(15, 10));   // between passes 1 and 2, within both
  EXPECT_FALSE(region.contains(15, 30));  // between passes 1 and 2, beyond the last one's end
  EXPECT_FALSE(region.contains(20, 21));
  EXPECT_FALSE(region.contains(5, 40.5)); // beyond every pass's end
  EXPECT_FALSE(region.contains(-0.5, 10)); // outside the first pass's contacts
  EXPECT_FALSE(region.contains(20.5, 10)); // and the last's
}

TEST(Simulate, HeightMapCsvHasOneLinePerSurfacePoint) {
  const SimulationReport r = simulate_plane(0, 1);
  const std::string csv = height_map_to_csv(r.map);
  EXPECT_EQ(csv.rfind("x,y,surface_z,envelope_z,height,covered,pass\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), r.surface_points + 1);
}

TEST(Simulate, RefusesBadOptions) {
  SimulateOptions options;
  options.grid_mm = 0;
  EXPECT_THROW((void)simulate_machining(parallel_passes(0), plane(), Cutter{}, options), InputError);
  options = {};
  options.sub_steps = 0;
  EXPECT_THROW((void)simulate_machining(parallel_passes(0), plane(), Cutter{}, options), InputError);
}

}  // namespace
}  // namespace vcrf
