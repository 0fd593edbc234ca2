// The verifier's exhaustive search (docs/verifier.md, "Exhaustive search") against brute force on nearly
// conforming cases: a torus lying in a trough whose radius is within a micrometre of its insert's, with
// a micrometre ripple, so that the depth is nearly flat along a strip with many maxima. Brute force is
// a dense exact evaluation (4 um apart) refined by a fine pattern search of its own; the verifier must
// come within its slack below it and never above it, and its proved bound must hold. The same on an
// exact rational NURBS trough (NurbsPatch's proved second-derivative bounds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "support/analytic_faces.h"
#include "support/single_position.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/nurbs_patch.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

/// The deepest point of the face: a dense grid (about `step_mm` apart), then a pattern search from its
/// 32 deepest points, each with its own step halving to 1e-12 in the parameters.
double brute_force_depth(const Face& face, const Cutter& cutter, const Vec3& c, double step_mm) {
  const Vec2 lo = face.param_lo(), hi = face.param_hi(), speed = face.speed_bound();
  const int nu = static_cast<int>(std::ceil((hi.x() - lo.x()) * speed.x() / step_mm));
  const int nv = static_cast<int>(std::ceil((hi.y() - lo.y()) * speed.y() / step_mm));
  std::vector<std::pair<double, Vec2>> best;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const Vec2 uv = lo + (hi - lo).cwiseProduct(Vec2(double(i) / nu, double(j) / nv));
      const double d = test::vertical_depth(cutter, c, face.point(uv));
      if (best.size() < 32 || d > best.back().first) {
        best.emplace_back(d, uv);
        std::sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        if (best.size() > 32) best.pop_back();
      }
    }
  double deepest = best.front().first;
  const Vec2 cell = (hi - lo).cwiseQuotient(Vec2(nu, nv));
  for (auto [d, uv] : best) {
    Vec2 step = cell;
    while (step.maxCoeff() > 1e-12) {
      bool moved = false;
      for (int k = 0; k < 8; ++k) {
        static const int dir[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        const Vec2 t = (uv + Vec2(dir[k][0] * step.x(), dir[k][1] * step.y())).cwiseMax(lo).cwiseMin(hi);
        const double v = test::vertical_depth(cutter, c, face.point(t));
        if (v > d) d = v, uv = t, moved = true;
      }
      if (!moved) step *= 0.5;
    }
    deepest = std::max(deepest, d);
  }
  return deepest;
}

struct Case {
  double gap_mm;     // trough radius minus the insert's
  double ripple_mm;  // ripple amplitude
  double phase;      // shifts the ripple along x (rad)
};

class ExhaustiveSearch : public ::testing::TestWithParam<Case> {};

TEST_P(ExhaustiveSearch, MatchesBruteForceOnANearlyConformingTrough) {
  const Case k = GetParam();
  // The insert's cross-section in the plane x = 0 is the circle about (y, z) = (Ro, 0) of radius Ri:
  // a trough about the same line, of radius Ri + gap, conforms to it along its whole arc. On the outer
  // side of the bottom (t >= 0) the insert circle curves away from the straight trough along x, by
  // about sin(t) x^2 / (2 Ro): nowhere at the bottom (t = 0), so the depth is flat to fourth order there.
  const double wx = 2 * 3.14159265358979 / 1.3, wt = 2 * 3.14159265358979 / 0.17;
  const auto face = std::make_shared<test::RippledTrough>(-3 + k.phase, 3 + k.phase, 0.0, 0.7, Vec2(kTorus.ro, 0),
                                                          kTorus.ri + k.gap_mm, k.ripple_mm, wx, wt);
  const Part part = test::part_of_face(face, "trough");
  const Toolpath path = test::single_vertical_position(Vec3(k.phase, 0, -kTorus.ri));
  const VerifyOptions opt = test::positions_only();
  const VerifyReport exhaustive = verify_toolpath(path, part, kTorus, opt);
  VerifyOptions heuristic = opt;
  heuristic.depth_bound_slack_mm = 1e9;  // every cell discarded at once: the four refined maxima alone
  const VerifyReport old = verify_toolpath(path, part, kTorus, heuristic);
  const double truth = brute_force_depth(*face, kTorus, Vec3(k.phase, 0, 0), 0.004);
  const PositionCheck& c = exhaustive.checks.at(0);
  const double slack = 0.1 * opt.tolerance_mm;
  std::printf("gap %g ripple %g: brute force %.9f, exhaustive %.9f (bound %.9f, %lld cells), four maxima %.9f\n",
              k.gap_mm, k.ripple_mm, truth, c.max_penetration_mm, c.depth_bound_mm, c.bound_cells,
              old.checks.at(0).max_penetration_mm);
  EXPECT_TRUE(exhaustive.second_order_bound);
  EXPECT_FALSE(c.undecided);
  EXPECT_GE(c.max_penetration_mm, truth - slack) << "within the slack of the truth";
  EXPECT_LE(c.max_penetration_mm, truth + 1e-9) << "never deeper than a point of the surface";
  EXPECT_GE(c.depth_bound_mm, truth - 1e-9) << "the bound is proved";
  EXPECT_LE(c.depth_bound_mm, c.max_penetration_mm + slack + 1e-12);
  EXPECT_EQ(c.gouge, truth > opt.tolerance_mm) << "the verdict is the truth's (no case within the slack of it)";
  if (truth > opt.tolerance_mm + slack) {
    EXPECT_TRUE(c.gouge) << "a gouge beyond the slack is never missed";
  }
}

/// The same trough without its ripple as a rational NURBS patch (the face kind CAD files give): the arc
/// t in [0, 0.7] of radius r about (y, z) = (Ro, 0), straight along x from -3 to 3. `split` 0: one
/// rational quadratic segment (middle weight cos(0.35), The NURBS Book eq. 7.8); else two arcs of
/// 0.35 each joined at the double knot `split`, whose parameter speeds differ unless split = 0.5: the
/// surface is smooth, but S_v jumps there (a crease of the parametrisation, as CAD files have).
NurbsData nurbs_trough(double r, double split = 0) {
  const Vec2 axis(kTorus.ro, 0);
  const auto on = [&](double t, double scale) { return Vec2(axis + scale * r * Vec2(std::sin(t), -std::cos(t))); };
  std::vector<Vec2> yz;
  std::vector<double> w;
  NurbsData d;
  d.degree_u = 1, d.degree_v = 2;
  d.knots_u = {0, 0, 1, 1};
  if (split == 0) {
    yz = {on(0, 1), on(0.35, 1 / std::cos(0.35)), on(0.7, 1)};
    w = {1, std::cos(0.35), 1};
    d.knots_v = {0, 0, 0, 1, 1, 1};
  } else {
    const double c = std::cos(0.175);
    yz = {on(0, 1), on(0.175, 1 / c), on(0.35, 1), on(0.525, 1 / c), on(0.7, 1)};
    w = {1, c, 1, c, 1};
    d.knots_v = {0, 0, 0, split, split, 1, 1, 1};
  }
  for (double x : {-3.0, 3.0}) {
    d.control_points.emplace_back();
    for (const Vec2& p : yz) d.control_points.back().push_back(Vec3(x, p.x(), p.y()));
    d.weights.push_back(w);
  }
  return d;
}

class ExhaustiveSearchOnNurbs : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ExhaustiveSearchOnNurbs, MatchesBruteForceOnANearlyConformingRationalTrough) {
  const auto [gap, split] = GetParam();
  const auto face = std::make_shared<NurbsPatch>(nurbs_trough(kTorus.ri + gap, split));
  ASSERT_TRUE(face->second_derivative_bound().has_value());
  EXPECT_EQ(face->creased_within(face->param_lo(), face->param_hi()), split != 0 && split != 0.5);
  const Part part = test::part_of_face(face, "nurbs trough");
  const Toolpath path = test::single_vertical_position(Vec3(0.2, 0, -kTorus.ri));
  const VerifyOptions opt = test::positions_only();
  const VerifyReport report = verify_toolpath(path, part, kTorus, opt);
  const double truth = brute_force_depth(*face, kTorus, Vec3(0.2, 0, 0), 0.004);
  const PositionCheck& c = report.checks.at(0);
  const double slack = 0.1 * opt.tolerance_mm;
  std::printf("nurbs gap %g split %g: brute force %.9f, exhaustive %.9f (bound %.9f, %lld cells)\n", gap, split, truth,
              c.max_penetration_mm, c.depth_bound_mm, c.bound_cells);
  EXPECT_NEAR(truth, -gap, 1e-9) << "the exact trough: the depth is minus the gap along the whole arc";
  EXPECT_TRUE(report.second_order_bound);
  EXPECT_FALSE(c.undecided);
  EXPECT_GE(c.max_penetration_mm, truth - slack);
  EXPECT_LE(c.max_penetration_mm, truth + 1e-9);
  EXPECT_GE(c.depth_bound_mm, truth - 1e-9);
  EXPECT_LE(c.depth_bound_mm, c.max_penetration_mm + slack + 1e-12);
  EXPECT_EQ(c.gouge, truth > opt.tolerance_mm);
}

TEST(ExhaustiveSearchReach, APositionWithTheFaceInItsReachCubeButNotInReachIsSettledAtOnce) {
  // A small flat square at z = 0, 1.7 to 2.5 mm off the tool's axis in x and y, the centre 12.5 mm
  // above it: every point at least 12.729 mm from the centre, just beyond Ro + Ri = 12.7 (so within
  // the samples' margin about the reach ball).
  const auto face = std::make_shared<BezierPatch>(std::vector<std::vector<Vec3>>{
      {Vec3(1.7, 1.7, 0), Vec3(1.7, 2.5, 0)}, {Vec3(2.5, 1.7, 0), Vec3(2.5, 2.5, 0)}});
  const Part part = test::part_of_face(face, "square");
  const Toolpath path = test::single_vertical_position(Vec3(0, 0, 12.5 - kTorus.ri));
  const VerifyOptions opt = test::positions_only();
  const VerifyReport report = verify_toolpath(path, part, kTorus, opt);
  const PositionCheck& c = report.checks.at(0);
  EXPECT_FALSE(c.undecided);
  EXPECT_FALSE(c.gouge);
  EXPECT_LT(c.bound_cells, 1000) << "cells beyond reach must not be split until the budget runs out";
}

INSTANTIATE_TEST_SUITE_P(RationalTroughs, ExhaustiveSearchOnNurbs,
                         ::testing::Values(std::pair{1e-3, 0.0}, std::pair{-0.5e-3, 0.0}, std::pair{-0.95e-3, 0.0},
                                           std::pair{-1.05e-3, 0.0}, std::pair{-2e-3, 0.0},
                                           // two arcs, tangent, at a crease of the parameters
                                           std::pair{1e-3, 0.3}, std::pair{-0.95e-3, 0.3},
                                           std::pair{-1.05e-3, 0.7}, std::pair{-0.5e-3, 0.5}));

INSTANTIATE_TEST_SUITE_P(Troughs, ExhaustiveSearch,
                         ::testing::Values(Case{1e-3, 1.9e-3, 0.0}, Case{0.0, 1e-3, 0.37}, Case{-0.5e-3, 0.0, 0.0},
                                           Case{2e-3, 3.05e-3, 1.1}));

}  // namespace
}  // namespace vcrf
