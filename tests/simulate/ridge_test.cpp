// The ridge between two passes (simulate/ridge.h) against the closed form on a plane and against the
// full simulation (vcrf/simulate.h) on a paper surface.
#include "simulate/ridge.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/simulate.h"

namespace vcrf {
namespace {

constexpr double kRo = 6.7, kRi = 6.0;
const Cutter kTorus{CutterKind::Torus, kRo, kRi};

BezierPatch plane() { return BezierPatch({{Vec3(-20, -2, 0), Vec3(-20, 40, 0)}, {Vec3(40, -2, 0), Vec3(40, 40, 0)}}); }

/// One pass along y at x, y = 0, 2, ..., 38, the axis leant by `lead` towards +y, resting on z = 0.
PassSweep pass_on_plane(double x, double lead) {
  const Vec3 t(0, std::sin(lead), std::cos(lead));
  std::vector<ToolPosition> run;
  for (int k = 0; k <= 19; ++k) {
    ToolPosition p;
    p.footprint = Vec2(x, 2.0 * k);
    const Vec3 c(x, 2.0 * k, kRo * std::sin(lead) + kRi);
    p.tip = c - kRi * t, p.axis = t;
    p.p1 = c + kRo * Vec3(0, std::cos(lead), -std::sin(lead)) - Vec3(0, 0, kRi);  // the circle's lowest point
    run.push_back(p);
  }
  return {run};
}

TEST(Ridge, VerticalTorusOnPlaneIsTheInsertArcAtHalfTheStep) {
  const PatchSurface part(plane(), 1.0);
  for (const double step : {13.5, 16.0, 20.0}) {
    RidgeOptions options;
    options.end_margin_mm = 8;  // away from the pass ends, where the swept solid rounds off
    const RidgeReport r = estimate_ridge(pass_on_plane(0, 0), pass_on_plane(step, 0), Vec2(1, 0), part, kTorus, options);
    const double half = step / 2 - kRo;
    const double expected = kRi - std::sqrt(kRi * kRi - half * half);
    EXPECT_NEAR(r.max_mm, expected, 1e-7) << step;
    EXPECT_NEAR(r.mean_mm, expected, 1e-7) << step;
    EXPECT_NEAR(r.where.x(), step / 2, 1e-3) << step;
    EXPECT_GT(r.sections, 4);
    EXPECT_EQ(r.uncut_points, 0);
  }
}

TEST(Ridge, LeantTorusOnPlaneMatchesTheSimulation) {
  const double lead = 20 * M_PI / 180, step = 15;
  const PatchSurface part(plane(), 1.0);
  RidgeOptions options;
  options.end_margin_mm = 8;
  const RidgeReport r =
      estimate_ridge(pass_on_plane(0, lead), pass_on_plane(step, lead), Vec2(1, 0), part, kTorus, options);
  Toolpath path;
  for (int pass = 0; pass < 2; ++pass) {
    const PassSweep sweep = pass_on_plane(pass * step, lead);
    for (ToolPosition p : sweep[0]) p.pass = pass, path.positions.push_back(p);
  }
  SimulateOptions sim;
  sim.grid_mm = 0.125;  // the crest at x = 7.5 is a grid line
  sim.edge_margin_mm = 0;
  const SimulationReport s = simulate_machining(path, plane(), kTorus, sim);
  EXPECT_NEAR(r.max_mm, s.scallop.mm, 1e-6);
  EXPECT_GT(r.max_mm, 0.05);  // a real ridge, not the flat bottom
}

TEST(Ridge, TwoPlannedPassesOnTheConcaveSurfaceMatchTheSimulation) {
  const BezierPatch patch = paper_surface("concave");
  const PatchSurface part(patch, 1.0);
  const Planner planner(part, kTorus);
  MotionOptions motion;
  motion.side_step_mm = 12;
  motion.boundary = {Vec2(60, 50), Vec2(72, 50), Vec2(72, 80), Vec2(60, 80)};
  MotionReport report;
  const Toolpath path = plan_motion(planner, part, kTorus, motion, {}, &report);
  ASSERT_EQ(report.passes, 2);
  PassSweep a, b;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut) {
      PassSweep& pass = p.pass == 0 ? a : b;
      if (pass.empty()) pass.emplace_back();
      pass.back().push_back(p);
    }
  RidgeOptions options;
  options.section_spacing_mm = 0.5;
  options.end_margin_mm = 6;
  const RidgeReport r = estimate_ridge(a, b, Vec2(1, 0), part, kTorus, options);

  // The region every section's interval spans: from pass a's farthest contact towards b (over all its
  // stations) to b's nearest contact, along the stretch the sections cover.
  double inner_from = -1e9, inner_to = 1e9, t_lo = -1e9, t_hi = 1e9;
  for (const PassSweep* pass : {&a, &b}) {
    double lo = 1e9, hi = -1e9;
    for (const ToolPosition& p : pass->front()) {
      lo = std::min({lo, p.footprint.y(), p.p1->y()}), hi = std::max({hi, p.footprint.y(), p.p1->y()});
      const double far = p.p2 ? std::max(p.p1->x(), p.p2->x()) : p.p1->x();
      const double near = p.p2 ? std::min(p.p1->x(), p.p2->x()) : p.p1->x();
      if (pass == &a) inner_from = std::max(inner_from, far);
      else inner_to = std::min(inner_to, near);
    }
    t_lo = std::max(t_lo, lo), t_hi = std::min(t_hi, hi);
  }
  SimulateOptions sim;
  sim.grid_mm = 0.1;
  const SimulationReport s = simulate_machining(path, patch, kTorus, sim);
  double inner = 0, near_crest = 0;
  for (int j = 0; j < s.map.ny; ++j)
    for (int i = 0; i < s.map.nx; ++i) {
      const double x = s.map.x(i), y = s.map.y(j), h = s.map.height(s.map.at(i, j));
      if (x >= inner_from && x <= inner_to && y >= t_lo + 6 && y <= t_hi - 6) inner = std::max(inner, h);
      if ((Vec2(x, y) - r.where).norm() <= 0.25) near_crest = std::max(near_crest, h);
    }
  ASSERT_GT(r.max_mm, 1e-3);
  // The sections are 0.5 mm apart and the grid 0.1 mm: each misses a little of the other's crest.
  const double tolerance = 0.05 * r.max_mm + 2e-4;
  EXPECT_LE(inner, r.max_mm + tolerance);
  EXPECT_NEAR(near_crest, r.max_mm, tolerance);
}

/// A ridge peaking between the sections: pass b bulges away from a, most at y = 18 (a smooth bump of
/// 2 mm), so the step there is 16 mm against 14 elsewhere. With the sections 3.9 mm apart the peak lies
/// between two of them; refined, the largest ridge is the one densely spaced sections find.
TEST(Ridge, APeakBetweenTheSectionsIsRefinedToTheDenseSectionsAnswer) {
  const PatchSurface part(plane(), 1.0);
  const double step = 14;
  PassSweep b = pass_on_plane(step, 0);
  for (ToolPosition& p : b[0]) {
    const double bump = 2 * std::exp(-std::pow((p.footprint.y() - 18) / 4, 2));
    p.footprint.x() += bump, p.tip.x() += bump, p.p1->x() += bump;
  }
  const auto ridge = [&](double sections, double refine) {
    RidgeOptions options;
    options.end_margin_mm = 6;
    options.section_spacing_mm = sections;
    options.refine_spacing_mm = refine;
    return estimate_ridge(pass_on_plane(0, 0), b, Vec2(1, 0), part, kTorus, options);
  };
  const RidgeReport dense = ridge(0.05, 0), coarse = ridge(4, 0), refined = ridge(4, 0.05);
  // The peak's ridge lies between the straight passes' at 14 and 16 mm (0.0075 and 0.1425 mm).
  EXPECT_GT(dense.max_mm, 0.08);
  EXPECT_LT(dense.max_mm, 0.1425);
  EXPECT_LT(coarse.max_mm, dense.max_mm - 0.01);  // the sections alone miss it
  // The pass is linear between its stations, so the ridge has a kink at y = 18 (sloping by ~0.04 mm per
  // mm): the refinement's last spacing (~0.06 mm) decides how near it gets.
  EXPECT_NEAR(refined.max_mm, dense.max_mm, 0.04 * 0.06);
  EXPECT_NEAR(refined.where.y(), dense.where.y(), 0.1);
  EXPECT_GT(refined.refined_sections, 0);
  EXPECT_EQ(refined.sections, coarse.sections);  // the mean is over the evenly spaced sections
  EXPECT_DOUBLE_EQ(refined.mean_mm, coarse.mean_mm);
}

/// With a target, a ridge already over it is not refined (the answer is known) and peaks well below
/// half of it are left alone.
TEST(Ridge, RefinementStopsWhereTheTargetDecides) {
  const PatchSurface part(plane(), 1.0);
  RidgeOptions options;
  options.end_margin_mm = 6;
  options.target_mm = 0.001;  // the straight passes 16 mm apart leave 0.1425 mm
  const RidgeReport over = estimate_ridge(pass_on_plane(0, 0), pass_on_plane(16, 0), Vec2(1, 0), part, kTorus, options);
  EXPECT_EQ(over.refined_sections, 0);
  EXPECT_NEAR(over.max_mm, 0.1425, 1e-3);
  options.target_mm = 10;  // far above: the peaks are below half of it
  const RidgeReport under = estimate_ridge(pass_on_plane(0, 0), pass_on_plane(16, 0), Vec2(1, 0), part, kTorus, options);
  EXPECT_EQ(under.refined_sections, 0);
  options.refine_spacing_mm = -1;
  EXPECT_THROW((void)estimate_ridge(pass_on_plane(0, 0), pass_on_plane(16, 0), Vec2(1, 0), part, kTorus, options), InputError);
}

/// A peak between the samples across that is no crossing of the two passes' envelopes: pass a is two
/// runs 16 mm apart (a vertical torus on a plane leaves the insert arc's 0.1425 mm between them), pass
/// b 13 mm beyond (flat bottoms overlapping: nothing). Samples 3 mm apart across land beside the peak
/// (0 and 0.0075 mm at x = 6 and 9); the highest local maximum is refined to the closed form.
TEST(Ridge, APeakAcrossBetweenTheSamplesIsRefined) {
  const PatchSurface part(plane(), 1.0);
  PassSweep a = pass_on_plane(0, 0);
  a.push_back(pass_on_plane(16, 0)[0]);
  RidgeOptions options;
  options.end_margin_mm = 8;
  options.across_spacing_mm = 3;
  const RidgeReport r = estimate_ridge(a, pass_on_plane(29, 0), Vec2(1, 0), part, kTorus, options);
  const double half = 16.0 / 2 - kRo;
  const double expected = kRi - std::sqrt(kRi * kRi - half * half);
  // Refined to 0.01 mm across where the arcs meet at a kink (slope 0.22): within 0.0025 mm.
  EXPECT_NEAR(r.max_mm, expected, 0.0025);
  EXPECT_LE(r.max_mm, expected + 1e-9);
  EXPECT_NEAR(r.where.x(), 8, 0.02);
}

/// Only points Ro + Ri (here 10 mm) inside the part's XY bounds are judged, the box's edge included,
/// also when the direction across is (1, 0) only to rounding, as the raster's frame gives it for passes
/// along y. Pass b runs away from a towards -y, so the ridge is largest on the box's edge y = 8.
TEST(Ridge, TheJudgedBoxEdgeIsASectionWhateverTheRounding) {
  const PatchSurface part(plane(), 1.0);  // y from -2 to 40
  PassSweep b = pass_on_plane(14, 0);
  for (ToolPosition& p : b[0]) {
    const double shift = 0.1 * (30 - p.footprint.y());
    p.footprint.x() += shift, p.tip.x() += shift, p.p1->x() += shift;
  }
  for (const Vec2& across : {Vec2(1, 0), Vec2(1, -6.123233995736766e-17)}) {
    RidgeOptions options;
    options.edge_margin_mm = 10;
    const RidgeReport r = estimate_ridge(pass_on_plane(0, 0), b, across, part, kTorus, options);
    EXPECT_NEAR(r.where.y(), 8, 1e-6) << across.y();
    // Between the insert arcs of straight passes 16.2 mm apart (the section's width there) and as far
    // apart as the lines are at right angles to b (16.2 cos(atan 0.1)).
    const auto arc = [](double step) {
      const double half = step / 2 - kRo;
      return kRi - std::sqrt(kRi * kRi - half * half);
    };
    EXPECT_LE(r.max_mm, arc(16.2)) << across.y();
    EXPECT_GE(r.max_mm, arc(16.2 / std::sqrt(1.01))) << across.y();
  }
}

}  // namespace
}  // namespace vcrf
