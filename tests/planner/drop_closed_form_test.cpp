// Vertical drop against closed forms: planes, spheres and cylinders, for both cutter models.
// The torus is the set of points within Ri of its major circle, so the tool touches a surface when the
// major circle comes within Ri of it; a bull-nose is within Ri of the major disk.
#include <gtest/gtest.h>

#include <cmath>

#include "support/height_field_surface.h"
#include "vcrf/planner.h"

namespace vcrf {
namespace {

constexpr double kDropTol = 1e-6;  // mm: the planner converges far below its 1e-4 default tolerance

PlanOptions tight() {
  PlanOptions o;
  o.drop_tolerance_mm = 1e-6;
  return o;
}

class DropOnPlane : public ::testing::TestWithParam<std::tuple<CutterKind, double>> {};

TEST_P(DropOnPlane, TipHeightAndContactMatchTheClosedForm) {
  const auto [kind, slope] = GetParam();
  const Cutter cutter{kind, 6.7, 6.0};
  const double c = 10;
  const test::HeightFieldSurface surface(test::plane(slope, c), Vec2(-40, -40), Vec2(40, 40), 1.0);
  const Planner planner(surface, cutter, tight());
  const Vec2 f(3.0, -2.0);
  const PositionReport r = planner.plan_position(f);
  // Lowest point of the major circle relative to the plane: centre height h = c + m fx + Ro|m| + Ri sqrt(1+m^2).
  const double h = c + slope * f.x() + cutter.ro * std::abs(slope) + cutter.ri * std::sqrt(1 + slope * slope);
  EXPECT_NEAR(r.position.drop_z, h - cutter.ri, kDropTol);
  ASSERT_TRUE(r.position.p1.has_value());
  EXPECT_NEAR(r.position.p1->z(), c + slope * r.position.p1->x(), 1e-9);  // on the plane
  if (slope != 0) {
    // Contact below the circle point on the downhill side, offset by Ri along the plane normal.
    const Vec3 n = Vec3(-slope, 0, 1).normalized();
    const Vec3 circle_point(f.x() - cutter.ro * (slope > 0 ? -1 : 1), f.y(), h);
    const Vec3 expected = circle_point - cutter.ri * n;
    EXPECT_NEAR((*r.position.p1 - expected).norm(), 0, 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(BothCutters, DropOnPlane,
                         ::testing::Combine(::testing::Values(CutterKind::Torus, CutterKind::Bullnose),
                                            ::testing::Values(0.0, 0.3, -0.55)));

class DropOnSphere : public ::testing::TestWithParam<std::tuple<CutterKind, double>> {};

TEST_P(DropOnSphere, CentreHeightIsWhereTheMajorCircleIsRiFromTheSphere) {
  const auto [kind, offset] = GetParam();
  const Cutter cutter{kind, 6.7, 6.0};
  const Vec3 centre(0, 0, 0);
  const double rs = 40;
  const test::HeightFieldSurface surface(test::sphere(centre, rs, +1), Vec2(-30, -30), Vec2(30, 30), 0.8);
  const Planner planner(surface, cutter, tight());
  const Vec2 f(offset * 0.6, offset * 0.8);  // horizontal distance `offset` from the sphere's centre
  const PositionReport r = planner.plan_position(f);
  const double rho_c = f.norm();
  double h = 0;
  if (kind == CutterKind::Bullnose && rho_c <= cutter.ro) h = rs + cutter.ri;  // the flat bottom rests on the top
  else h = std::sqrt((rs + cutter.ri) * (rs + cutter.ri) - (rho_c - cutter.ro) * (rho_c - cutter.ro));
  EXPECT_NEAR(r.position.drop_z + cutter.ri, h, kDropTol);
  ASSERT_TRUE(r.position.p1.has_value());
  EXPECT_NEAR(r.position.p1->norm(), rs, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothCutters, DropOnSphere,
                         ::testing::Combine(::testing::Values(CutterKind::Torus, CutterKind::Bullnose),
                                            ::testing::Values(3.0, 12.0, 20.0)));

class DropOnCylinder : public ::testing::TestWithParam<std::tuple<CutterKind, double>> {};

TEST_P(DropOnCylinder, NearestMajorCirclePointIsRiFromTheCylinder) {
  const auto [kind, fy] = GetParam();
  const Cutter cutter{kind, 6.7, 6.0};
  const double rc = 35, zc = 5;
  const test::HeightFieldSurface surface(test::cylinder_along_x(0, zc, rc, +1), Vec2(-30, -30), Vec2(30, 30), 0.8);
  const Planner planner(surface, cutter, tight());
  const PositionReport r = planner.plan_position(Vec2(1.5, fy));
  const double lateral = std::max(std::abs(fy) - cutter.ro, 0.0);
  const double h = zc + std::sqrt((rc + cutter.ri) * (rc + cutter.ri) - lateral * lateral);
  EXPECT_NEAR(r.position.drop_z + cutter.ri, h, kDropTol);
}

INSTANTIATE_TEST_SUITE_P(BothCutters, DropOnCylinder,
                         ::testing::Combine(::testing::Values(CutterKind::Torus, CutterKind::Bullnose),
                                            ::testing::Values(0.0, 4.0, 11.0, -15.0)));

}  // namespace
}  // namespace vcrf
