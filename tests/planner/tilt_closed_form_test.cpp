// Tilt in a concave cylinder (a trough along x) against its analytic two-contact position.
// The tool's contacts with a cylinder of radius Rc lie where its major circle is farthest from the
// cylinder's axis line: the two insert centres in the plane x = fx, at distance Rc - Ri from the axis.
// The vertical drop puts the outer insert centre O1 there; turning about O1 until the other insert
// centre O2 (2 Ro away) also reaches that circle makes O1 O2 a chord, so the tool axis then points at
// the cylinder's axis and beta = asin((|fy| + Ro) / (Rc - Ri)) - asin(Ro / (Rc - Ri)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/height_field_surface.h"
#include "vcrf/planner.h"

namespace vcrf {
namespace {

class TiltInTrough : public ::testing::TestWithParam<std::tuple<CutterKind, double>> {};

TEST_P(TiltInTrough, TwoContactsWhereTheAxisPointsAtTheCylinderAxis) {
  const auto [kind, fy] = GetParam();
  const Cutter cutter{kind, 6.7, 6.0};
  const double rc = 40, zc = 50;
  const test::HeightFieldSurface surface(test::cylinder_along_x(0, zc, rc, -1), Vec2(-30, -34), Vec2(30, 34), 0.7);
  PlanOptions opt;
  opt.drop_tolerance_mm = 1e-6;
  opt.tilt_tolerance_deg = 1e-5;
  const Planner planner(surface, cutter, opt);
  const PositionReport r = planner.plan_position(Vec2(2.0, fy));
  const ToolPosition& p = r.position;

  const double d = rc - cutter.ri;
  const double alpha1 = std::asin((std::abs(fy) + cutter.ro) / d);
  const double gamma = std::asin(cutter.ro / d);
  const double beta = alpha1 - gamma;
  ASSERT_EQ(p.status, ContactStatus::TwoContacts) << to_string(p.status);
  EXPECT_NEAR(std::abs(p.tilt_deg), beta * 180 / std::numbers::pi, 1e-4);
  EXPECT_GT(p.tilt_deg, 0) << "lowering the far side is the positive sense";
  // The drop: O1 on the circle of radius Rc - Ri about the cylinder's axis.
  EXPECT_NEAR(p.drop_z, zc - std::sqrt(d * d - (std::abs(fy) + cutter.ro) * (std::abs(fy) + cutter.ro)) - cutter.ri, 1e-6);
  // Final pose: centre at the chord's midpoint, axis from it towards the cylinder's axis.
  const double side = fy > 0 ? 1 : -1;
  const double mid = alpha1 - gamma;
  const Vec3 centre(2.0, side * d * std::cos(gamma) * std::sin(mid), zc - d * std::cos(gamma) * std::cos(mid));
  const Vec3 axis = (Vec3(2.0, 0, zc) - centre).normalized();
  EXPECT_NEAR((p.axis - axis).norm(), 0, 1e-6);
  EXPECT_NEAR((p.tip - (centre - cutter.ri * axis)).norm(), 0, 1e-5);
  // Both contacts on the cylinder, beyond the insert centres O1 (angle alpha1 from the bottom) and
  // O2 (alpha1 - 2 gamma).
  ASSERT_TRUE(p.p1 && p.p2);
  for (const Vec3& c : {*p.p1, *p.p2}) EXPECT_NEAR(std::hypot(c.y(), c.z() - zc), rc, 1e-9);
  const auto angle = [&](const Vec3& c) { return std::atan2(side * c.y(), zc - c.z()); };
  EXPECT_NEAR(angle(*p.p1), alpha1, 1e-6);
  EXPECT_NEAR(angle(*p.p2), alpha1 - 2 * gamma, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(BothCutters, TiltInTrough,
                         ::testing::Combine(::testing::Values(CutterKind::Torus, CutterKind::Bullnose),
                                            ::testing::Values(2.0, 5.0, -8.0)));

}  // namespace
}  // namespace vcrf
