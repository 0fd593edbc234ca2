// The mesh verifier's exhaustive search (docs/verifier.md, "Exhaustive search", on meshes) against brute
// force on nearly conforming cases: a torus lying in a faceted trough whose radius is within a
// micrometre of its insert's, so that many triangles come within the tolerance's order of the tool.
// Brute force is the test's own: every triangle sampled on a barycentric grid about 3 um apart, the
// deepest 32 samples refined by a pattern search in the triangle's plane (clamped to it).
// Gaps 0 and -0.15 um put the truth 80 nm below and 70 nm above the 1 um tolerance: within the slack,
// where the search must go on until the verdict is proved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "support/single_position.h"
#include "vcrf/triangle_mesh.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

/// The trough of radius r about the line (y, z) = (Ro, 0) for t in [0, 0.7] (angle from the bottom),
/// x from -3 to 3, as nx by nt quads of two triangles; its vertices lie on the cylinder, its facets
/// inside it (towards the axis) by up to the sagitta r (1 - cos(dt / 2)).
TriangleMesh faceted_trough(double r, int nx, int nt) {
  TriangleMesh m;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= nt; ++j) {
      const double x = -3 + 6.0 * i / nx, t = 0.7 * j / nt;
      m.vertices.emplace_back(x, kTorus.ro + r * std::sin(t), -r * std::cos(t));
    }
  const auto at = [&](int i, int j) { return i * (nt + 1) + j; };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nt; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

double brute_force_depth(const TriangleMesh& mesh, const Vec3& c, double step_mm) {
  std::vector<std::pair<double, std::pair<int, Vec2>>> best;  // depth, (triangle, (s, t))
  const auto point = [&](int k, const Vec2& st) {
    const auto& t = mesh.triangles[k];
    const Vec3& a = mesh.vertices[t[0]];
    return Vec3(a + st.x() * (mesh.vertices[t[1]] - a) + st.y() * (mesh.vertices[t[2]] - a));
  };
  for (int k = 0; k < static_cast<int>(mesh.triangles.size()); ++k) {
    const auto& t = mesh.triangles[k];
    const double edge = std::max({(mesh.vertices[t[1]] - mesh.vertices[t[0]]).norm(),
                                  (mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm(),
                                  (mesh.vertices[t[2]] - mesh.vertices[t[1]]).norm()});
    const int n = static_cast<int>(std::ceil(edge / step_mm));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec2 st(double(i) / n, double(j) / n);
        const double d = test::vertical_depth(kTorus, c, point(k, st));
        if (best.size() < 32 || d > best.back().first) {
          best.push_back({d, {k, st}});
          std::sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
          if (best.size() > 32) best.pop_back();
        }
      }
  }
  double deepest = best.front().first;
  for (auto [d, where] : best) {
    auto [k, st] = where;
    double step = 1e-2;
    while (step > 1e-12) {
      bool moved = false;
      static const int dir[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}, {1, 1}, {-1, -1}};
      for (const auto& e : dir) {
        Vec2 t = (st + step * Vec2(e[0], e[1])).cwiseMax(0.0);
        if (t.sum() > 1) t /= t.sum();
        const double v = test::vertical_depth(kTorus, c, point(k, t));
        if (v > d) d = v, st = t, moved = true;
      }
      if (!moved) step *= 0.5;
    }
    deepest = std::max(deepest, d);
  }
  return deepest;
}

class MeshExhaustiveSearch : public ::testing::TestWithParam<double> {};

TEST_P(MeshExhaustiveSearch, MatchesBruteForceOnANearlyConformingFacetedTrough) {
  const double gap = GetParam();
  const TriangleMesh mesh = faceted_trough(kTorus.ri + gap, 24, 20);
  const Toolpath path = test::single_vertical_position(Vec3(0.2, 0, -kTorus.ri));
  const VerifyOptions opt = test::positions_only();
  const VerifyReport report = verify_toolpath(path, mesh, kTorus, opt);
  const double truth = brute_force_depth(mesh, Vec3(0.2, 0, 0), 0.003);
  const PositionCheck& c = report.checks.at(0);
  const double slack = 0.1 * opt.tolerance_mm;
  std::printf("mesh gap %g: brute force %.9f, exhaustive %.9f (bound %.9f, %lld pieces)\n", gap, truth,
              c.max_penetration_mm, c.depth_bound_mm, c.bound_cells);
  EXPECT_TRUE(report.second_order_bound);
  EXPECT_FALSE(c.undecided);
  EXPECT_GE(c.max_penetration_mm, truth - slack) << "within the slack of the truth";
  EXPECT_LE(c.max_penetration_mm, truth + 1e-9) << "never deeper than a point of the mesh";
  EXPECT_GE(c.depth_bound_mm, truth - 1e-9) << "the bound is proved";
  EXPECT_LE(c.depth_bound_mm, std::max(c.max_penetration_mm + slack, opt.tolerance_mm) + 1e-12);
  EXPECT_EQ(c.gouge, truth > opt.tolerance_mm) << "the verdict is the truth's (no case within the slack of it)";
}

TEST(MeshExhaustiveSearchReach, APositionWithTheMeshInItsReachCubeButNotInReachIsSettledAtOnce) {
  // A small square at z = 0, 1.7 to 2.5 mm off the tool's axis in x and y, the centre 12.5 mm above
  // it: inside the cube of half-side Ro + Ri = 12.7 about the centre, but every point at least
  // 12.729 mm from it.
  TriangleMesh m;
  m.vertices = {Vec3(1.7, 1.7, 0), Vec3(2.5, 1.7, 0), Vec3(2.5, 2.5, 0), Vec3(1.7, 2.5, 0)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Toolpath path = test::single_vertical_position(Vec3(0, 0, 12.5 - kTorus.ri));
  const VerifyOptions opt = test::positions_only();
  const VerifyReport report = verify_toolpath(path, m, kTorus, opt);
  const PositionCheck& c = report.checks.at(0);
  EXPECT_FALSE(c.undecided);
  EXPECT_FALSE(c.gouge);
  EXPECT_LT(c.bound_cells, 1000) << "pieces beyond reach must not be split until the budget runs out";
  EXPECT_LE(c.depth_bound_mm, 0.0);
}

TEST(MeshExhaustiveSearchReach, AShallowerTriangleJustBeyondReachDoesNotLoosenTheBound) {
  // A plane 0.5 mm below the tip (deepest in reach -0.5 mm) and a small triangle at the core's height
  // just beyond reach (12.74 to 12.76 mm from the centre: depth about -0.05 mm, shallower than the plane).
  TriangleMesh m;
  m.vertices = {Vec3(-30, -30, -0.5), Vec3(30, -30, -0.5), Vec3(30, 30, -0.5), Vec3(-30, 30, -0.5),
                Vec3(12.74, -0.01, kTorus.ri), Vec3(12.76, -0.01, kTorus.ri), Vec3(12.75, 0.01, kTorus.ri)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
  const VerifyOptions opt = test::positions_only();
  const VerifyReport report = verify_toolpath(test::single_vertical_position(Vec3(0, 0, 0)), m, kTorus, opt);
  const PositionCheck& c = report.checks.at(0);
  EXPECT_NEAR(c.max_penetration_mm, -0.5, 1e-9);
  EXPECT_LE(c.depth_bound_mm, c.max_penetration_mm + 0.1 * opt.tolerance_mm + 1e-12)
      << "the bound is the in-reach deepest's, not the nearer triangle's beyond reach";
}

INSTANTIATE_TEST_SUITE_P(FacetedTroughs, MeshExhaustiveSearch, ::testing::Values(2e-3, 0.3e-3, 0.0, -0.15e-3, -0.5e-3, -1.5e-3));

}  // namespace
}  // namespace vcrf
