// The tilt limit at P from curvature, against the circular rays themselves: rays fired from points
// ever closer to P have angles that tend, direction by direction, to finite limits whose smallest is
// the analytic limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/local_tilt_limit.h"
#include "rays/circular_ray.h"

namespace vcrf {
namespace {

TEST(LocalTiltLimit, FlatPlaneUnderTorusStopsWhereTheInsertMeetsTheAxisDirectionCurvatureZero) {
  // A plane (h = 0): kappa_crit = 0, c_crit = 0: the tool may turn until P reaches mu = -90 deg, the
  // insert's lowest point, where the cross curvature is zero.
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const double lambda = -70 * std::numbers::pi / 180;
  const LocalTiltLimit l = local_tilt_limit(cutter, lambda, 0, 0, 0);
  EXPECT_NEAR(l.positive, 20 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(l.negative, 160 * std::numbers::pi / 180, 1e-12);
}

TEST(LocalTiltLimit, BullnoseStopsWhereItsFlatBottomReachesP) {
  const Cutter cutter{CutterKind::Bullnose, 6.7, 6.0};
  const double lambda = -50 * std::numbers::pi / 180;
  // A convex surface (bending away from the tool) would allow the torus further; the flat stops it at 40 deg.
  const LocalTiltLimit l = local_tilt_limit(cutter, lambda, -0.02, 0, -0.02);
  EXPECT_NEAR(l.positive, 40 * std::numbers::pi / 180, 1e-12);
}

/// A bowl (concave sphere of radius rs) touched at P by an insert whose centre O1 lies rs - Ri from
/// the bowl's centre: the surface near P is known exactly, so rays can be fired from it.
TEST(LocalTiltLimit, MatchesTheInfimumOfCircularRaysNearP) {
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const double rs = 30;
  // Pivot frame at O1: x along e, y along t, s along a. P = O1 + Ri (cos lambda, sin lambda, 0).
  const double lambda = -1.2;
  const Vec3 dir(std::cos(lambda), std::sin(lambda), 0);
  const Vec3 bowl_centre = -(rs - cutter.ri) * dir;  // the bowl's centre, seen from O1, opposite P
  // Concave sphere seen from the tool: bends towards it with curvature 1/rs in every direction.
  const LocalTiltLimit limit = local_tilt_limit(cutter, lambda, 1 / rs, 0, 1 / rs);
  ASSERT_TRUE(std::isfinite(limit.positive));
  double smallest = INFINITY;
  const double r = 1e-4;  // mm from P, along the sphere
  const Vec3 p = bowl_centre + rs * dir;
  const Vec3 m(-dir.y(), dir.x(), 0), a(0, 0, 1);
  for (int k = 0; k < 3600; ++k) {
    const double psi = 2 * std::numbers::pi * k / 3600;
    const Vec3 tangent = std::cos(psi) * m + std::sin(psi) * a;
    const Vec3 s = bowl_centre + rs * (std::cos(r / rs) * dir + std::sin(r / rs) * tangent);
    (void)p;
    const CircularRayHit hit = fire_circular_ray(cutter, {s.x(), s.y(), s.z()});
    smallest = std::min(smallest, hit.positive);
  }
  EXPECT_NEAR(smallest, limit.positive, 2e-3) << "rays: " << smallest << " analytic: " << limit.positive;
}

}  // namespace
}  // namespace vcrf
