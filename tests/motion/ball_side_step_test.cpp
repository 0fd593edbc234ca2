// The ball-end mill's scallop in closed form (ball_ridge_mm) against the simulation of a ball (a torus of
// Ro = 1e-9: a sphere to 1e-9 mm) on a plane and on convex and concave cylinders; and the passes
// ball_side_steps lays on a sloped plane and on a cylinder.
#include <gtest/gtest.h>

#include <cmath>

#include "support/height_field_surface.h"
#include "vcrf/ball_side_step.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/simulate.h"

namespace vcrf {
namespace {

constexpr double kR = 12.7;
const Cutter kBall{CutterKind::Torus, 1e-9, kR};

/// Two straight vertical passes of the ball along y (y 0..20), centres at (+-x, z) in the section y = const;
/// the simulated envelope's height at x = 0, y = 10 (a grid point).
double simulated_crest_z(double x, double z) {
  Toolpath path;
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k <= 10; ++k) {
      ToolPosition p;
      p.pass = pass;
      p.kind = PositionKind::Cut;
      p.tip = Vec3(pass == 0 ? -x : x, 2.0 * k, z - kR);  // the tip: the ball's lowest point
      p.axis = Vec3(0, 0, 1);
      p.footprint = p.tip.head<2>();
      path.positions.push_back(p);
    }
  const BezierPatch floor({{Vec3(-40, -10, -50), Vec3(-40, 30, -50)}, {Vec3(40, -10, -50), Vec3(40, 30, -50)}});
  SimulateOptions options;
  options.grid_mm = 0.5;
  options.parameter_tolerance = 1e-12;
  const SimulationReport s = simulate_machining(path, floor, kBall, options);
  for (int j = 0; j < s.map.ny; ++j)
    for (int i = 0; i < s.map.nx; ++i)
      if (std::abs(s.map.x(i)) < 1e-9 && std::abs(s.map.y(j) - 10) < 1e-9) return s.map.envelope_z[s.map.at(i, j)];
  ADD_FAILURE() << "no grid point at (0, 10)";
  return NAN;
}

TEST(BallRidge, OnAPlaneItIsTheSimulatedBallsCrest) {
  for (const double step : {0.5, 2.0, 6.0, 15.0}) {
    // Contacts `step` apart on z = 0: centres at (+-step / 2, R).
    const double simulated = simulated_crest_z(step / 2, kR);
    EXPECT_NEAR(ball_ridge_mm(kR, 0, step), simulated, 1e-6) << step;
    EXPECT_NEAR(ball_ridge_mm(kR, 0, step), kR - std::sqrt(kR * kR - step * step / 4), 1e-12) << step;
  }
}

TEST(BallRidge, OnConvexAndConcaveCylindersItIsTheSimulatedBallsCrest) {
  // A cylinder of radius rho along the feed, its top (convex) or bottom (concave) at z = 0: contacts at
  // arc length +-step / 2 from x = 0, ball centres R along the normal there; the crest is on x = 0,
  // where the normal is vertical.
  for (const double rho : {40.0, 250.0}) {
    for (const double step : {1.0, 4.0, 12.0}) {
      const double phi = step / rho;
      const double a = rho + kR;  // convex: centres on the circle of radius rho + R about (0, -rho)
      const double convex = simulated_crest_z(a * std::sin(phi / 2), a * std::cos(phi / 2) - rho);
      EXPECT_NEAR(ball_ridge_mm(kR, 1 / rho, step), convex, 1e-6) << rho << " " << step;
      const double b = rho - kR;  // concave: centres on the circle of radius rho - R about (0, rho)
      const double concave = simulated_crest_z(b * std::sin(phi / 2), rho - b * std::cos(phi / 2));
      EXPECT_NEAR(ball_ridge_mm(kR, -1 / rho, step), concave, 1e-6) << rho << " " << step;
      EXPECT_LT(ball_ridge_mm(kR, -1 / rho, step), ball_ridge_mm(kR, 0, step));
      EXPECT_GT(ball_ridge_mm(kR, 1 / rho, step), ball_ridge_mm(kR, 0, step));
    }
  }
}

TEST(BallRidge, TheStepIsTheInverseAndSmallStepsFollowTheParabola) {
  for (const double k : {-0.05, -0.004, 0.0, 0.004, 0.05})
    for (const double h : {1e-4, 0.01, 0.05, 0.5}) {
      const double s = ball_side_step_mm(kR, k, h);
      EXPECT_NEAR(ball_ridge_mm(kR, k, s), h, 1e-10) << k << " " << h;
    }
  // h ~ s^2 (1/R + k) / 8 for small steps.
  const double s = 0.05, k = 0.01;
  EXPECT_NEAR(ball_ridge_mm(kR, k, s) / (s * s * (1 / kR + k) / 8), 1, 1e-3);
  EXPECT_THROW((void)ball_ridge_mm(kR, -1.01 / kR, 1), InputError);  // a trough tighter than the ball
  EXPECT_THROW((void)ball_side_step_mm(kR, 0, 0), InputError);
}

TEST(BallSideSteps, OnASlopedPlaneTheStepIsTheClosedFormOneProjected) {
  // z = 0.3 x, passes along y: the normal target is H / sqrt(1 + m^2), the arc step projects by the same.
  const double m = 0.3, h = 0.01, w = std::sqrt(1 + m * m);
  const test::HeightFieldSurface plane(test::plane(m, 0), Vec2(0, 0), Vec2(100, 40), 1.0);
  MotionOptions options;
  const BallStepReport r = ball_side_steps(plane, options, kR, h);
  const double step = 2 * std::sqrt(kR * kR - (kR - h / w) * (kR - h / w)) / w;
  ASSERT_GE(r.passes, 3);
  for (int k = 0; k + 2 < r.passes; ++k) EXPECT_NEAR(r.offsets_mm[k + 1] - r.offsets_mm[k], step, 1e-6) << k;
  EXPECT_EQ(r.passes, static_cast<int>(std::ceil((100 - 2e-6) / step - 1e-9)) + 1);
  EXPECT_NEAR(r.offsets_mm.back(), 100, 1e-5);
  // Each pass runs 40 mm on the part; the ball centre's path is as long.
  EXPECT_NEAR(r.cutting_length_mm, 40.0 * r.passes, 1e-6 * r.passes);
  for (const double k : r.curvatures) EXPECT_NEAR(k, 0, 1e-9);
}

TEST(BallSideSteps, OnACylinderTheCurvatureAcrossTheFeedIsItsOwn) {
  // Passes along x over a cylinder along x (radius 60, its top at y = 20): every cross-feed curvature 1/60.
  const double r = 60;
  const test::HeightFieldSurface cylinder(test::cylinder_along_x(20, 0, r, +1), Vec2(0, 0), Vec2(60, 40), 1.0);
  MotionOptions options;
  options.raster_angle_deg = 0;
  const BallStepReport report = ball_side_steps(cylinder, options, kR, 0.01);
  ASSERT_GE(report.passes, 10);
  // Lines within the stencil's 2 mm of an edge take it moved inwards (its Hessian 2 mm off: 3 % here).
  ASSERT_EQ(report.curvatures.size() + 1, report.offsets_mm.size());
  for (std::size_t k = 0; k < report.curvatures.size(); ++k) {
    const double y0 = -report.offsets_mm[k], y1 = -report.offsets_mm[k + 1];  // n = -y
    const bool inside = std::min(y0, y1) > 2 && std::max(y0, y1) < 38;
    EXPECT_NEAR(report.curvatures[k], 1 / r, inside ? 1e-5 : 0.05 / r) << k;
  }
  // Steeper away from the top: the steps there are shorter than at the top, which holds the closed form's.
  const double top = ball_side_step_mm(kR, 1 / r, 0.01);
  for (int k = 0; k + 2 < report.passes; ++k) EXPECT_LE(report.offsets_mm[k + 1] - report.offsets_mm[k], top + 1e-9);
}

}  // namespace
}  // namespace vcrf
