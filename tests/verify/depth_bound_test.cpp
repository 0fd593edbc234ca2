// The depth bounds of the verifier's exhaustive search (src/verify/depth_bound.h) against the depth
// sampled densely over what they bound: random flat triangles near a torus's and a bull-nose's core.
#include "verify/depth_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "verify/penetration.h"

namespace vcrf {
namespace {

TEST(DepthBound, SecondOrderBoundOverATriangleHoldsOnRandomTriangles) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1, 1), angle(0, 2 * 3.14159265358979);
  for (const Cutter cutter : {Cutter{CutterKind::Torus, 6.7, 6.0}, Cutter{CutterKind::Bullnose, 6.7, 6.0},
                              Cutter{CutterKind::Torus, 2.0, 5.0}}) {
    int finite = 0, cases = 0;
    double worst_gap = 0;  // bound minus the sampled maximum, over the finite bounds
    for (int k = 0; k < 300; ++k) {
      const Vec3 centre(unit(rng), unit(rng), unit(rng));
      const Vec3 axis = Vec3(0.3 * unit(rng), 0.3 * unit(rng), 1).normalized();
      // A point at depth within +-0.05 mm of the insert's surface, off the core circle, then a
      // triangle about it of size 0.01 to 1 mm.
      const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
      const double phi = angle(rng), theta = angle(rng);
      const Vec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
      const double r = cutter.ri + 0.05 * unit(rng);
      const Vec3 on = centre + cutter.ro * radial + r * (std::cos(theta) * radial + std::sin(theta) * axis);
      const double size = std::pow(10.0, -2 + 2 * (unit(rng) + 1) / 2);
      const Vec3 corners[3] = {on + size * Vec3(unit(rng), unit(rng), unit(rng)),
                               on + size * Vec3(unit(rng), unit(rng), unit(rng)),
                               on + size * Vec3(unit(rng), unit(rng), unit(rng))};
      const Vec3 c = (corners[0] + corners[1] + corners[2]) / 3;
      const double bound = verify::second_order_bound_over_triangle(
          cutter, verify::core_point(cutter, centre, axis, c), c, corners);
      ++cases;
      if (!std::isfinite(bound)) continue;
      ++finite;
      double sampled = -std::numeric_limits<double>::infinity();
      const int n = 60;
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
          const Vec3 x = corners[0] + (double(i) / n) * (corners[1] - corners[0]) + (double(j) / n) * (corners[2] - corners[0]);
          sampled = std::max(sampled, verify::penetration_depth(cutter, centre, axis, x));
        }
      EXPECT_GE(bound, sampled - 1e-12) << "case " << k << " size " << size;
      worst_gap = std::max(worst_gap, (bound - sampled) / (size * size));
    }
    EXPECT_GT(finite, cases / 2) << "the bound holds where the triangle stays clear of the core and the axis";
    // Second order: the gap shrinks with the square of the size (measured: up to 26 / mm, on the
    // small torus, whose 1 / rho term is the largest).
    EXPECT_LT(worst_gap, 60.0) << "ro " << cutter.ro;
  }
}

}  // namespace
}  // namespace vcrf
