// Oracle and metamorphic tests on surfaces nobody tuned for: random bicubic nets, planned and then
// checked by the independent verifier; mirroring the part mirrors the toolpath.
#include <gtest/gtest.h>

#include <random>

#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

/// A 4 x 4 net over 60 x 60 mm with heights drawn within +-amplitude of a gentle dome or bowl.
BezierPatch random_patch(unsigned seed, double amplitude) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dz(-amplitude, amplitude);
  const double bowl = seed % 2 == 0 ? 1 : -1;
  std::vector<std::vector<Vec3>> net(4, std::vector<Vec3>(4));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double centre = (i == 1 || i == 2) && (j == 1 || j == 2) ? 6 * bowl : 0;
      net[i][j] = Vec3(20.0 * i, 20.0 * j, 30 + centre + dz(rng));
    }
  return BezierPatch(net);
}

FootprintSpec small_footprint() {
  FootprintSpec f;
  f.across_start = 0, f.across_end = 60, f.side_step = 7.5;
  f.along_start = 0, f.along_end = 60, f.forward_step = 3;
  return f;
}

constexpr double kAmp = 4.0;  // mm of random height on top of the dome or bowl
class RandomPatch : public ::testing::TestWithParam<std::tuple<unsigned, CutterKind>> {};

TEST_P(RandomPatch, EveryPositionPassesTheIndependentVerifier) {
  const auto [seed, kind] = GetParam();
  const BezierPatch patch = random_patch(seed, kAmp);
  const Cutter cutter{kind, 6.7, 6.0};
  const PatchSurface surface(patch, 1.0);
  const Toolpath path = Planner(surface, cutter).plan(make_footprint(small_footprint()));
  VerifyOptions vo;
  vo.check_motion = false;  // the positions are the point here (issue 9: the motion is checked once the planner refines the step)
  vo.tolerance_mm = 1e-3;
  const VerifyReport report = verify_toolpath(path, patch, cutter, vo);
  EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
  EXPECT_EQ(report.with_p1, report.cut_positions);
  EXPECT_LT(report.worst_gouge_mm, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPatch,
                         ::testing::Combine(::testing::Range(1u, 7u),
                                            ::testing::Values(CutterKind::Torus, CutterKind::Bullnose)));

TEST(Metamorphic, MirroringThePartInYMirrorsTheToolpath) {
  const BezierPatch patch = random_patch(11, 3.0);
  std::vector<std::vector<Vec3>> mirrored(4, std::vector<Vec3>(4));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 p = patch.control_point(i, 3 - j);
      mirrored[i][j] = Vec3(p.x(), 60 - p.y(), p.z());
    }
  const Cutter cutter;
  const PatchSurface a(patch, 1.0), b(BezierPatch(mirrored), 1.0);
  const Planner pa(a, cutter), pb(b, cutter);
  for (double x : {10.0, 30.0, 47.0})
    for (double y : {8.0, 25.0, 41.0}) {
      const ToolPosition ta = pa.plan_position(Vec2(x, y)).position;
      const ToolPosition tb = pb.plan_position(Vec2(x, 60 - y)).position;
      EXPECT_NEAR(ta.drop_z, tb.drop_z, 1e-6);
      EXPECT_NEAR(std::abs(ta.tilt_deg), std::abs(tb.tilt_deg), 1e-3) << x << " " << y;
      EXPECT_NEAR(ta.tip.y(), 60 - tb.tip.y(), 1e-3);
      EXPECT_NEAR(ta.axis.y(), -tb.axis.y(), 1e-4);
      EXPECT_NEAR(ta.axis.z(), tb.axis.z(), 1e-4);
    }
}

TEST(Metamorphic, TranslatingThePartTranslatesTheToolpath) {
  const BezierPatch patch = random_patch(12, 3.0);
  std::vector<std::vector<Vec3>> moved(4, std::vector<Vec3>(4));
  const Vec3 shift(13.25, -7.5, 4.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) moved[i][j] = patch.control_point(i, j) + shift;
  const Cutter cutter;
  const PatchSurface a(patch, 1.0), b(BezierPatch(moved), 1.0);
  const Planner pa(a, cutter), pb(b, cutter);
  for (double x : {12.0, 33.0})
    for (double y : {9.0, 28.0, 44.0}) {
      const ToolPosition ta = pa.plan_position(Vec2(x, y)).position;
      const ToolPosition tb = pb.plan_position(Vec2(x + shift.x(), y + shift.y())).position;
      EXPECT_NEAR((ta.tip + shift - tb.tip).norm(), 0, 1e-4);
      EXPECT_NEAR(ta.tilt_deg, tb.tilt_deg, 1e-3);
    }
}

}  // namespace
}  // namespace vcrf
