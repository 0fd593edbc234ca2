// The best uniform side step (plan_best_uniform_side_step) on a plane, where the answer is closed form:
// a vertical torus leaves the insert's arc beyond its flat bottom, a ridge H at s = 2 (Ro + sqrt(Ri^2 -
// (Ri - H)^2)) (docs/scallop.md, "The swept profile across the feed").
#include <gtest/gtest.h>

#include <cmath>

#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/uniform_side_step.h"

namespace vcrf {
namespace {

constexpr double kRo = 6.7, kRi = 6.0;
const Cutter kTorus{CutterKind::Torus, kRo, kRi};

TEST(UniformSideStep, OnAPlaneTheLargestStepThatHoldsIsTheClosedFormOne) {
  const BezierPatch plane({{Vec3(-20, -10, 0), Vec3(-20, 40, 0)}, {Vec3(80, -10, 0), Vec3(80, 40, 0)}});
  const PatchSurface part(plane, 1.0);
  const Planner planner(part, kTorus);
  MotionOptions motion;
  motion.boundary = {Vec2(5, 5), Vec2(55, 5), Vec2(55, 25), Vec2(5, 25)};
  motion.forward_step_mm = 4;
  for (const double h : {0.01, 0.05}) {
    ScallopOptions scallop;
    scallop.target_mm = h;
    scallop.step_tolerance_mm = 0.05;
    UniformStepReport r;
    (void)plan_best_uniform_side_step(planner, part, kTorus, motion, scallop, 10, {}, nullptr, &r);
    const double best = 2 * (kRo + std::sqrt(kRi * kRi - (kRi - h) * (kRi - h)));  // 14.09, 14.85 mm
    ASSERT_TRUE(r.held) << h;
    EXPECT_LE(r.step_mm, best + 1e-6) << h;
    EXPECT_GE(r.failing_step_mm, best - 1e-6) << h;
    EXPECT_LE(r.failing_step_mm - r.step_mm, scallop.step_tolerance_mm + 1e-12) << h;
    EXPECT_LE(r.ridge_max_mm, h) << h;
    // 50 mm across: three full steps and the rest to the far edge.
    ASSERT_EQ(r.passes, 5) << h;
    for (int k = 0; k + 2 < r.passes; ++k) EXPECT_NEAR(r.offsets_mm[k + 1] - r.offsets_mm[k], r.step_mm, 1e-9);
    EXPECT_NEAR(r.offsets_mm.back(), 55, 1e-5);
    EXPECT_GT(r.cutting_length_mm, 5 * 19.9);
    // Every step tried is judged as the closed form says.
    for (const UniformStepTrial& t : r.trials)
      if (std::abs(t.step_mm - best) > 1e-6) {
        EXPECT_EQ(t.held, t.step_mm < best) << h << " " << t.step_mm;
      }
  }
}

TEST(UniformSideStep, BadOptionsAreRefused) {
  const BezierPatch plane({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}});
  const PatchSurface part(plane, 1.0);
  const Planner planner(part, kTorus);
  ScallopOptions scallop;
  EXPECT_THROW((void)plan_best_uniform_side_step(planner, part, kTorus, {}, scallop, -1), InputError);
  scallop.target_mm = 0;
  EXPECT_THROW((void)plan_best_uniform_side_step(planner, part, kTorus, {}, scallop), InputError);
}

}  // namespace
}  // namespace vcrf
