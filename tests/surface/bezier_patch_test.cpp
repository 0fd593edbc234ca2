#include <gtest/gtest.h>

#include <cmath>

#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

TEST(BezierPatch, PaperConvexSurfaceCornersAndCentre) {
  const BezierPatch s = paper_surface("convex");
  EXPECT_NEAR((s.point(0, 0) - Vec3(0, 0, 80)).norm(), 0, 1e-12);
  EXPECT_NEAR((s.point(1, 1) - Vec3(150, 150, 80)).norm(), 0, 1e-12);
  // Centre: sum of z_ij B_i(1/2) B_j(1/2) with B = (1, 3, 3, 1) / 8.
  const double w[4] = {1 / 8.0, 3 / 8.0, 3 / 8.0, 1 / 8.0};
  const double z[4][4] = {{80, 90, 90, 80}, {90, 105, 105, 90}, {90, 105, 105, 90}, {80, 90, 90, 80}};
  double zc = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) zc += z[i][j] * w[i] * w[j];
  EXPECT_NEAR((s.point(0.5, 0.5) - Vec3(75, 75, zc)).norm(), 0, 1e-12);
}

TEST(BezierPatch, DerivativesMatchFiniteDifferencesForAnyDegrees) {
  std::vector<std::vector<Vec3>> net(3, std::vector<Vec3>(5));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 5; ++j) net[i][j] = Vec3(10 * i + 0.3 * j * j, 7 * j - i, std::sin(i + 2.0 * j));
  const BezierPatch s(net);
  EXPECT_EQ(s.degree_u(), 2);
  EXPECT_EQ(s.degree_v(), 4);
  const double u = 0.37, v = 0.61, h = 1e-5;
  const auto j = s.jet(u, v);
  EXPECT_NEAR((j.su - (s.point(u + h, v) - s.point(u - h, v)) / (2 * h)).norm(), 0, 1e-6);
  EXPECT_NEAR((j.sv - (s.point(u, v + h) - s.point(u, v - h)) / (2 * h)).norm(), 0, 1e-6);
  EXPECT_NEAR((j.suu - (s.jet(u + h, v).su - s.jet(u - h, v).su) / (2 * h)).norm(), 0, 1e-5);
  EXPECT_NEAR((j.suv - (s.jet(u, v + h).su - s.jet(u, v - h).su) / (2 * h)).norm(), 0, 1e-5);
  EXPECT_NEAR((j.svv - (s.jet(u, v + h).sv - s.jet(u, v - h).sv) / (2 * h)).norm(), 0, 1e-5);
  EXPECT_NEAR(s.normal(u, v).norm(), 1, 1e-12);
  EXPECT_GE(s.normal(u, v).z(), 0);
}

TEST(BezierPatch, RefusesBadNets) {
  EXPECT_THROW(BezierPatch({{Vec3(0, 0, 0), Vec3(1, 0, 0)}}), InputError);  // one row
  EXPECT_THROW(BezierPatch({{Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(0, 1, 0)}}), InputError);  // ragged
  EXPECT_THROW(BezierPatch({{Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(0, 1, NAN), Vec3(1, 1, 0)}}), InputError);
  EXPECT_THROW((void)paper_surface("torus"), InputError);
}

}  // namespace
}  // namespace vcrf
