// The vectorised circular rays against the scalar ray, point by point, on both cutters and over
// every case the closed form distinguishes (inside the tool, circles that miss it, the torus's hits,
// a bull-nose's flat faces, turns beyond the maximum), and every batch length about the lane width.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "rays/circular_ray.h"
#include "rays/ray_atan2.h"
#include "rays/ray_batch.h"
#include "rays/vertical_ray.h"

namespace vcrf {
namespace {

void expect_batch_matches_scalar(const Cutter& cutter, double max_turn, int n, unsigned seed,
                                 RayInstructions instructions = RayInstructions::Best) {
  std::mt19937 rng(seed);
  const double reach = cutter.ro + cutter.ri;
  std::uniform_real_distribution<double> coord(-2.2 * reach, 2.2 * reach);
  std::vector<double> x(n), y(n), s(n), pos(n), neg(n);
  for (int k = 0; k < n; ++k) x[k] = coord(rng), y[k] = coord(rng), s[k] = 0.6 * coord(rng);
  if (n > 3) {  // exactly on the pivot plane, on the tool's axis, at the pivot itself
    s[0] = 0, x[1] = -cutter.ro, s[1] = 0, x[2] = y[2] = s[2] = 0;
  }
  fire_circular_rays(cutter, n, x.data(), y.data(), s.data(), max_turn, pos.data(), neg.data(), instructions);
  int finite = 0, inside = 0;
  for (int k = 0; k < n; ++k) {
    const CircularRayHit want = fire_circular_ray(cutter, PivotPoint{x[k], y[k], s[k]});
    const double wp = want.positive <= max_turn ? want.positive : INFINITY;
    const double wn = want.negative <= max_turn ? want.negative : INFINITY;
    const auto same = [](double got, double expected) {
      return std::isinf(expected) ? std::isinf(got) && got > 0 : std::abs(got - expected) <= 1e-12;
    };
    ASSERT_TRUE(same(pos[k], wp)) << "point " << k << " (" << x[k] << ", " << y[k] << ", " << s[k] << ") positive "
                                  << pos[k] << " scalar " << wp;
    ASSERT_TRUE(same(neg[k], wn)) << "point " << k << " (" << x[k] << ", " << y[k] << ", " << s[k] << ") negative "
                                  << neg[k] << " scalar " << wn;
    finite += std::isfinite(wp) && wp > 0;
    inside += wp == 0;
  }
  if (n >= 1000) {  // the random points reach every case
    EXPECT_GT(finite, n / 200);
    EXPECT_GT(inside, n / 50);
  }
}

TEST(CircularRayBatch, EqualsTheScalarRayOnATorusAndABullnose) {
  for (const CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
    const Cutter cutter{kind, 6.7, 6.0};
    expect_batch_matches_scalar(cutter, 2 * std::numbers::pi, 20000, 1);
    expect_batch_matches_scalar(cutter, 30 * std::numbers::pi / 180, 20000, 2);  // turns beyond are +infinity
  }
  expect_batch_matches_scalar(Cutter{CutterKind::Bullnose, 6.7, 6.0}, 2 * std::numbers::pi, 20000, 4,
                              RayInstructions::Sse2);  // the instance a CPU without AVX2 runs
  expect_batch_matches_scalar(Cutter{CutterKind::Torus, 6.7, 6.0}, 1.0, 20000, 5, RayInstructions::Sse2);
  const Cutter slim{CutterKind::Torus, 1.0, 4.0};  // Ri > Ro: the torus's hole closes
  expect_batch_matches_scalar(slim, 2 * std::numbers::pi, 5000, 3);
}

TEST(CircularRayBatch, EveryBatchLengthAboutTheLaneWidth) {
  const Cutter cutter{CutterKind::Bullnose, 5.0, 2.0};
  for (int n = 0; n <= 19; ++n) expect_batch_matches_scalar(cutter, 2 * std::numbers::pi, n, 10 + n);
  EXPECT_TRUE(std::string(ray_batch_instruction_set()) == "avx2" ||
              std::string(ray_batch_instruction_set()) == "sse2");
}

// touch_heights against the scalar touch_height in the tool's frame: a vertical tool, where it is
// exactly touch_height(rho, z), and a tilted one, on both cutters, both instances, every tail length.
void expect_touch_matches_scalar(const Cutter& cutter, const AxialFrame& f, int n, unsigned seed,
                                 RayInstructions instructions) {
  std::mt19937 rng(seed);
  const double reach = cutter.ro + cutter.ri;
  std::uniform_real_distribution<double> coord(-1.3 * reach, 1.3 * reach);
  std::vector<double> x(n), y(n), z(n), got(n);
  for (int k = 0; k < n; ++k) x[k] = f.centre.x() + coord(rng), y[k] = f.centre.y() + coord(rng), z[k] = coord(rng);
  touch_heights(cutter, f, n, x.data(), y.data(), z.data(), got.data(), instructions);
  int hits = 0, misses = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 d = Vec3(x[k], y[k], z[k]) - f.centre;
    const double want = touch_height(cutter, std::sqrt(d.dot(f.u) * d.dot(f.u) + d.dot(f.w) * d.dot(f.w)), d.dot(f.axis));
    if (std::isinf(want)) {
      ASSERT_TRUE(std::isinf(got[k]) && got[k] < 0) << "point " << k << " got " << got[k];
      ++misses;
    } else {
      ASSERT_NEAR(got[k], want, 1e-12) << "point " << k;
      ++hits;
    }
  }
  if (n >= 1000) {
    EXPECT_TRUE(hits > n / 20 && misses > n / 20) << hits << " hits, " << misses << " misses";
  }
}

TEST(TouchHeights, EqualTheScalarRayForAVerticalAndATiltedTool) {
  const Vec3 axis = Vec3(0.3, -0.2, 0.9).normalized();
  const Vec3 u = axis.cross(Vec3::UnitX()).normalized();
  const AxialFrame tilted{Vec3(10, -4, 30), axis, u, axis.cross(u)};
  for (const CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
    const Cutter cutter{kind, 6.7, 6.0};
    for (const RayInstructions ri : {RayInstructions::Best, RayInstructions::Sse2}) {
      expect_touch_matches_scalar(cutter, AxialFrame::vertical(Vec2(3, 4)), 10000, 1, ri);
      expect_touch_matches_scalar(cutter, tilted, 10000, 2, ri);
      for (int n = 0; n <= 11; ++n) expect_touch_matches_scalar(cutter, tilted, n, 3 + n, ri);
    }
  }
  // Vertical: the touch height is the scalar one of (rho, z) exactly as the planner's drop used it.
  const Cutter torus{CutterKind::Torus, 6.7, 6.0};
  const double x = 5.5, y = 2.0, z = -1.0;
  double h = 0;
  touch_heights(torus, AxialFrame::vertical(Vec2(1, 1)), 1, &x, &y, &z, &h);
  EXPECT_NEAR(h, touch_height(torus, std::hypot(4.5, 1.0), -1.0), 1e-14);
}

// The two instances give the same bits (no contraction into fused multiply-adds, the same operations
// in the same order): a toolpath does not depend on whether the CPU has AVX2.
TEST(RayBatch, TheAvx2AndSse2InstancesAgreeBitForBit) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> coord(-30, 30);
  constexpr int kN = 4001;
  std::vector<double> x(kN), y(kN), z(kN), a(kN), b(kN), c(kN), d(kN);
  for (int k = 0; k < kN; ++k) x[k] = coord(rng), y[k] = coord(rng), z[k] = 0.5 * coord(rng);
  const Vec3 axis = Vec3(0.2, 0.1, 1).normalized(), u = axis.cross(Vec3::UnitX()).normalized();
  const AxialFrame frame{Vec3(1, 2, 3), axis, u, axis.cross(u)};
  for (const CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
    const Cutter cutter{kind, 6.7, 6.0};
    fire_circular_rays(cutter, kN, x.data(), y.data(), z.data(), 2.0, a.data(), b.data(), RayInstructions::Best);
    fire_circular_rays(cutter, kN, x.data(), y.data(), z.data(), 2.0, c.data(), d.data(), RayInstructions::Sse2);
    for (int k = 0; k < kN; ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[k]), std::bit_cast<std::uint64_t>(c[k])) << "positive, point " << k;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(b[k]), std::bit_cast<std::uint64_t>(d[k])) << "negative, point " << k;
    }
    touch_heights(cutter, frame, kN, x.data(), y.data(), z.data(), a.data(), RayInstructions::Best);
    touch_heights(cutter, frame, kN, x.data(), y.data(), z.data(), c.data(), RayInstructions::Sse2);
    for (int k = 0; k < kN; ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[k]), std::bit_cast<std::uint64_t>(c[k])) << "touch, point " << k;
  }
}

// A point exactly on the tool whose only hit is itself: turn 0, as the scalar ray (xsimd's atan2(0, 0)
// alone would give NaN).
TEST(RayBatch, APointOnTheToolAtItsOwnHitTurnsZero) {
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const double x = 0, y = 0, s = std::sqrt(cutter.ri * cutter.ri + 2 * cutter.ro * cutter.ri);
  for (const RayInstructions ri : {RayInstructions::Best, RayInstructions::Sse2}) {
    double p = -1, n = -1;
    fire_circular_rays(cutter, 1, &x, &y, &s, 1.0, &p, &n, ri);
    const CircularRayHit want = fire_circular_ray(cutter, PivotPoint{x, y, s});
    EXPECT_EQ(p, want.positive);
    EXPECT_EQ(n, want.negative);
  }
}

// The rays' atan2 against std::atan2 over every octant, the axes, tiny and huge ratios.
TEST(RayAtan2, AgreesWithStdAtan2ToAFewUlp) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-1, 1), exponent(-30, 30);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const double y = coord(rng) * std::pow(10.0, exponent(rng) * (k % 3 == 0)), x = coord(rng);
    const double want = std::atan2(y, x), got = ray_atan2(y, x);
    worst = std::max(worst, std::abs(got - want) / std::max(std::abs(want), 1e-300));
    ASSERT_NEAR(got, want, 4e-16 * std::max(1.0, std::abs(want))) << "y " << y << " x " << x;
  }
  for (const double a : {0.0, 1.0, -1.0}) {
    for (const double b : {1.0, -1.0, 1e-300, -1e-300, 1e300}) {
      if (a == 0) {
        EXPECT_EQ(ray_atan2(a, b), std::atan2(a, b) == 0 || b < 0 ? std::atan2(a, b) : 0.0) << a << " " << b;
      } else {
        EXPECT_NEAR(ray_atan2(a, b), std::atan2(a, b), 4e-16 * std::abs(std::atan2(a, b))) << a << " " << b;
        EXPECT_NEAR(ray_atan2(b, a), std::atan2(b, a), 4e-16 * std::max(1e-300, std::abs(std::atan2(b, a)))) << b << " " << a;
      }
    }
  }
  EXPECT_EQ(ray_atan2(0.0, 0.0), 0.0);
  EXPECT_EQ(ray_atan2(-0.0, -0.0), 0.0);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

}  // namespace
}  // namespace vcrf
