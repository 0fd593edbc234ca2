// The scallop-driven side step (plan_motion_for_scallop): the closed-form step on a plane, and on a
// paper surface the target held in the simulated surface with no more passes than any uniform step.
#include <gtest/gtest.h>

#include <cmath>

#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/simulate.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kRo = 6.7, kRi = 6.0;
const Cutter kTorus{CutterKind::Torus, kRo, kRi};

std::vector<Vec2> rectangle(double x0, double x1, double y0, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

/// The largest simulated height over the points with x in [x0, x1], y in [y0, y1].
double simulated_ridge(const Toolpath& path, const BezierPatch& patch, double x0, double x1, double y0, double y1) {
  SimulateOptions sim;
  sim.grid_mm = 0.25;
  const SimulationReport s = simulate_machining(path, patch, kTorus, sim);
  double worst = 0;
  for (int j = 0; j < s.map.ny; ++j)
    for (int i = 0; i < s.map.nx; ++i) {
      const double x = s.map.x(i), y = s.map.y(j);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) worst = std::max(worst, s.map.height(s.map.at(i, j)));
    }
  return worst;
}

TEST(AdaptiveSideStep, OnAPlaneEveryStepIsTheClosedFormOne) {
  // A vertical torus on a plane leaves the insert's arc beyond its flat bottom: a ridge h at the step
  // s = 2 (Ro + sqrt(Ri^2 - (Ri - h)^2)).
  const BezierPatch plane({{Vec3(-20, -10, 0), Vec3(-20, 40, 0)}, {Vec3(80, -10, 0), Vec3(80, 40, 0)}});
  const PatchSurface part(plane, 1.0);
  const Planner planner(part, kTorus);
  MotionOptions motion;
  motion.boundary = rectangle(5, 55, 5, 25);
  ScallopOptions scallop;
  scallop.target_mm = 0.01;
  ScallopReport report;
  const Toolpath path = plan_motion_for_scallop(planner, part, kTorus, motion, scallop, {}, nullptr, &report);
  const double h = scallop.target_mm;
  const double best = 2 * (kRo + std::sqrt(kRi * kRi - (kRi - h) * (kRi - h)));  // 14.093 mm
  ASSERT_EQ(report.passes, 5);  // 50 mm: three full steps and what is left
  for (int k = 0; k + 2 < report.passes; ++k) {
    const double step = report.offsets_mm[k + 1] - report.offsets_mm[k];
    EXPECT_LE(step, best + 1e-6) << k;
    EXPECT_GE(step, best - scallop.step_tolerance_mm - 1e-6) << k;
  }
  EXPECT_NEAR(report.offsets_mm.back(), 55, 1e-5);
  EXPECT_LE(report.ridge_max_mm, h);
  EXPECT_GT(report.ridge_max_mm, 0.5 * h);
  EXPECT_GT(report.cutting_length_mm, 5 * 19.9);
}

TEST(AdaptiveSideStep, OnTheConvexSurfaceTheTargetHoldsWithFewerPassesThanAnyUniformStep) {
  const BezierPatch patch = paper_surface("convex");
  const PatchSurface part(patch, 1.0);
  const Planner planner(part, kTorus);
  MotionOptions motion;
  motion.boundary = rectangle(40, 80, 60, 74);
  ScallopOptions scallop;
  scallop.target_mm = 0.02;
  scallop.section_spacing_mm = 2;
  ScallopReport report;
  const Toolpath path = plan_motion_for_scallop(planner, part, kTorus, motion, scallop, {}, nullptr, &report);
  ASSERT_GE(report.passes, 3);
  EXPECT_TRUE(report.target_held);
  EXPECT_LE(report.ridge_max_mm, scallop.target_mm);
  const double lo = report.offsets_mm.front(), hi = report.offsets_mm.back();
  // Held in the simulated surface away from the pass ends (the sections are 2 mm apart: allow 5 %).
  EXPECT_LE(simulated_ridge(path, patch, lo, hi, 63, 71), 1.05 * scallop.target_mm);
  // The positions and the motion pass the independent verifier.
  EXPECT_TRUE(verify_toolpath(path, patch, kTorus, VerifyOptions{}).passed);

  // One pass fewer at a uniform step over the same extent does not hold the target.
  MotionOptions uniform = motion;
  uniform.side_step_mm = (hi - lo) / (report.passes - 2);
  MotionReport uniform_report;
  const Toolpath fewer = plan_motion(planner, part, kTorus, uniform, {}, &uniform_report);
  ASSERT_EQ(uniform_report.passes, report.passes - 1);
  EXPECT_GT(simulated_ridge(fewer, patch, lo, hi, 63, 71), scallop.target_mm);
}

// Several planners (the paper and the curvature-matched orientation, as --orientation widest-strip):
// the plan kept is the one with the fewest passes, identical to that planner's own plan, and what each
// reached is reported in the planners' order.
TEST(AdaptiveSideStep, OfSeveralPlannersThePlanWithTheFewestPassesIsKept) {
  const BezierPatch patch = paper_surface("concave");
  const PatchSurface part(patch, 1.0);
  const Planner paper(part, kTorus);
  PlanOptions matched_options;
  matched_options.orientation.policy = OrientationPolicy::CurvatureMatched;
  const Planner matched(part, kTorus, matched_options);
  MotionOptions motion;
  motion.boundary = rectangle(40, 100, 60, 74);
  ScallopOptions scallop;
  scallop.target_mm = 0.01;
  scallop.section_spacing_mm = 3;
  ScallopReport alone_paper, alone_matched, kept;
  const Toolpath by_paper = plan_motion_for_scallop(paper, part, kTorus, motion, scallop, {}, nullptr, &alone_paper);
  const Toolpath by_matched = plan_motion_for_scallop(matched, part, kTorus, motion, scallop, {}, nullptr, &alone_matched);
  std::vector<ScallopCandidate> candidates;
  const Toolpath path = plan_motion_for_scallop(std::vector<const Planner*>{&paper, &matched}, part, kTorus, motion,
                                                scallop, {}, nullptr, &kept, &candidates);
  ASSERT_EQ(candidates.size(), 2u);
  EXPECT_EQ(candidates[0].passes, alone_paper.passes);
  EXPECT_EQ(candidates[1].passes, alone_matched.passes);
  EXPECT_DOUBLE_EQ(candidates[1].cutting_length_mm, alone_matched.cutting_length_mm);
  EXPECT_EQ(kept.passes, std::min(alone_paper.passes, alone_matched.passes));
  // On the concave surface the curvature-matched orientation needs fewer passes at 0.01 mm.
  EXPECT_LT(alone_matched.passes, alone_paper.passes);
  EXPECT_EQ(kept.planner, 1);
  const Toolpath& expected = kept.planner == 1 ? by_matched : by_paper;
  ASSERT_EQ(path.positions.size(), expected.positions.size());
  for (std::size_t k = 0; k < path.positions.size(); ++k)
    EXPECT_EQ(path.positions[k].tip, expected.positions[k].tip) << k;
  EXPECT_THROW((void)plan_motion_for_scallop(std::vector<const Planner*>{}, part, kTorus, motion, scallop), InputError);
}

}  // namespace
}  // namespace vcrf
