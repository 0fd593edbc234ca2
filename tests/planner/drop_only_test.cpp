// Drop-only mode (PlanOptions::drop_only): the first contact only, the tool left vertical. Its drops
// meet the closed forms on planes, spheres and cylinders along a pass (warm starts included), and equal
// the full run's drops, which are computed before any tilt.
#include <gtest/gtest.h>

#include <cmath>

#include "support/height_field_surface.h"
#include "vcrf/error.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"

namespace vcrf {
namespace {

constexpr double kDropTol = 1e-6;  // mm: the planner converges far below its 1e-4 default tolerance

PlanOptions drop_only() {
  PlanOptions o;
  o.drop_tolerance_mm = 1e-6;
  o.drop_only = true;
  return o;
}

/// One pass along y at x, from y0 to y1 in steps of 1.5 mm.
std::vector<FootprintPoint> pass_along_y(double x, double y0, double y1) {
  std::vector<FootprintPoint> fp;
  for (double y = y0; y <= y1 + 1e-9; y += 1.5) fp.push_back({0, static_cast<int>(fp.size()), Vec2(x, y)});
  return fp;
}

/// Every position of the pass is vertical, untilted, and its tip at the closed form's height.
template <class Height>
void expect_vertical_drops(const test::HeightFieldSurface& surface, const Cutter& cutter, double x, Height centre_height) {
  const Planner planner(surface, cutter, drop_only());
  const Toolpath path = planner.plan(pass_along_y(x, -12, 12));
  for (const ToolPosition& p : path.positions) {
    ASSERT_TRUE(p.p1.has_value());
    EXPECT_TRUE(p.status == ContactStatus::SingleContact || p.status == ContactStatus::FlatContact);
    EXPECT_EQ(p.tilt_deg, 0);
    EXPECT_EQ(p.axis, Vec3(0, 0, 1));
    EXPECT_FALSE(p.p2.has_value());
    EXPECT_NEAR(p.drop_z + cutter.ri, centre_height(p.footprint), kDropTol) << "at y = " << p.footprint.y();
    EXPECT_EQ(p.tip, Vec3(p.footprint.x(), p.footprint.y(), p.drop_z));
  }
}

class DropOnly : public ::testing::TestWithParam<CutterKind> {};

TEST_P(DropOnly, PlaneDropIsTheClosedForm) {
  const Cutter cutter{GetParam(), 6.7, 6.0};
  const double m = 0.3, c = 10;
  const test::HeightFieldSurface surface(test::plane(m, c), Vec2(-40, -40), Vec2(40, 40), 1.0);
  // The lowest point of the major circle (or disk) is Ri from the plane: h = c + m x + Ro |m| + Ri sqrt(1 + m^2).
  expect_vertical_drops(surface, cutter, 3, [&](const Vec2& f) {
    return c + m * f.x() + cutter.ro * std::abs(m) + cutter.ri * std::sqrt(1 + m * m);
  });
}

TEST_P(DropOnly, SphereDropIsTheClosedForm) {
  const Cutter cutter{GetParam(), 6.7, 6.0};
  const double rs = 40;
  const test::HeightFieldSurface surface(test::sphere(Vec3::Zero(), rs, +1), Vec2(-30, -30), Vec2(30, 30), 0.8);
  expect_vertical_drops(surface, cutter, 2, [&](const Vec2& f) {
    const double rho = f.norm();
    if (cutter.kind == CutterKind::Bullnose && rho <= cutter.ro) return rs + cutter.ri;  // the flat bottom on top
    return std::sqrt((rs + cutter.ri) * (rs + cutter.ri) - (rho - cutter.ro) * (rho - cutter.ro));
  });
}

TEST_P(DropOnly, CylinderDropIsTheClosedForm) {
  const Cutter cutter{GetParam(), 6.7, 6.0};
  const double rc = 35, zc = 5;
  const test::HeightFieldSurface surface(test::cylinder_along_x(0, zc, rc, +1), Vec2(-30, -30), Vec2(30, 30), 0.8);
  expect_vertical_drops(surface, cutter, 1.5, [&](const Vec2& f) {
    const double lateral = std::max(std::abs(f.y()) - cutter.ro, 0.0);
    return zc + std::sqrt((rc + cutter.ri) * (rc + cutter.ri) - lateral * lateral);
  });
}

INSTANTIATE_TEST_SUITE_P(BothCutters, DropOnly, ::testing::Values(CutterKind::Torus, CutterKind::Bullnose));

TEST(DropOnlyAgainstFullRun, DropsAreTheFullRunsAndVerticalPosesItsPoses) {
  const PatchSurface surface(paper_surface("saddle"), 1.0);
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  FootprintSpec spec = paper_footprint();
  spec.across_start = 30, spec.across_end = 80, spec.side_step = 25;
  const std::vector<FootprintPoint> fp = make_footprint(spec);
  PlanOptions only;
  only.drop_only = true;
  const Toolpath full = Planner(surface, cutter).plan(fp);
  const Toolpath drops = Planner(surface, cutter, only).plan(fp);
  ASSERT_EQ(full.positions.size(), drops.positions.size());
  int vertical = 0, tilted = 0;
  for (std::size_t k = 0; k < fp.size(); ++k) {
    const ToolPosition &f = full.positions[k], &d = drops.positions[k];
    ASSERT_EQ(f.p1.has_value(), d.p1.has_value());
    EXPECT_EQ(d.drop_z, f.drop_z) << "the same drop, computed before the tilt";
    EXPECT_EQ(d.tilt_deg, 0);
    if (!f.p1) continue;
    EXPECT_EQ(*d.p1, *f.p1);
    if (f.tilt_deg == 0) {
      ++vertical;
      EXPECT_EQ(d.tip, f.tip);
    } else {
      ++tilted;
    }
  }
  EXPECT_GT(tilted, 0);
  EXPECT_GT(vertical + tilted, 60);
}

TEST(DropOnlyAgainstFullRun, FullGridBaselineRefusesIt) {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  PlanOptions o;
  o.drop_only = true;
  o.strategy = PlanStrategy::FullGrid;
  EXPECT_THROW({ const Planner planner(surface, Cutter{CutterKind::Torus, 6.7, 6.0}, o); }, InputError);
}

}  // namespace
}  // namespace vcrf
