// Planning on meshes: closed forms on meshes of planes and spheres, convergence of paper-surface
// meshes to the Bézier result, and the independent mesh verifier on the toolpaths.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/grid_mesh.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/tessellate.h"
#include "planner/axial_clearance.h"
#include "rays/vertical_ray.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

using test::grid_mesh;

TriangleMesh patch_mesh(const BezierPatch& p, int n) { return tessellate(p, n, n); }

class MeshPlane : public ::testing::TestWithParam<CutterKind> {};

TEST_P(MeshPlane, DropAndContactAreTheAnalyticOnes) {
  // A plane is exact as a mesh, so the planner must find the closed-form drop to its tolerance.
  const double m = 0.35, c = 4;
  const Cutter cutter{GetParam(), 6.7, 6.0};
  const MeshSurface surface(grid_mesh([&](double x, double) { return c + m * x; }, -30, 30, -30, 30, 7), 1.0);
  PlanOptions opt;
  opt.drop_tolerance_mm = 1e-6;
  const Planner planner(surface, cutter, opt);
  const Vec2 f(2.5, -1.0);
  const ToolPosition p = planner.plan_position(f).position;
  const double h = c + m * f.x() + cutter.ro * m + cutter.ri * std::sqrt(1 + m * m);
  EXPECT_NEAR(p.drop_z, h - cutter.ri, 1e-6);
  ASSERT_TRUE(p.p1.has_value());
  const Vec3 n = Vec3(-m, 0, 1).normalized();
  const Vec3 expected = Vec3(f.x() + cutter.ro, f.y(), h) - cutter.ri * n;  // below the uphill side
  EXPECT_NEAR((*p.p1 - expected).norm(), 0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(BothCutters, MeshPlane, ::testing::Values(CutterKind::Torus, CutterKind::Bullnose));

TEST(MeshSphere, DropMatchesTheSphereWithinTheMeshSagitta) {
  // A mesh inscribed in a sphere of radius rs with edges about e long lies within e^2 / (8 rs) of it.
  const double rs = 40;
  const auto cap = [&](double x, double y) { return std::sqrt(rs * rs - x * x - y * y); };
  const int n = 120;
  const MeshSurface surface(grid_mesh(cap, -25, 25, -25, 25, n), 0.8);
  const Cutter cutter;
  const Planner planner(surface, cutter);
  const double edge = 50.0 / n * std::sqrt(2.0);
  for (double off : {0.0, 7.0, 15.0}) {
    const ToolPosition p = planner.plan_position(Vec2(off, 0)).position;
    const double h = std::sqrt((rs + cutter.ri) * (rs + cutter.ri) - (off - cutter.ro) * (off - cutter.ro));
    EXPECT_LE(p.drop_z + cutter.ri, h + 1e-6) << "a mesh inscribed in the sphere cannot hold the tool higher";
    EXPECT_GE(p.drop_z + cutter.ri, h - edge * edge / (8 * rs) - 1e-6);
  }
}

TEST(MeshConvergence, PaperSurfaceMeshesApproachTheBezierResultQuadratically) {
  const BezierPatch patch = paper_surface("saddle");
  const PatchSurface exact(patch, 1.0);
  const Cutter cutter;
  const Planner reference(exact, cutter);
  std::vector<Vec2> points;
  for (double x : {36.0, 72.0, 108.0})
    for (double y = 30; y <= 120; y += 15) points.emplace_back(x, y);
  std::vector<double> errors;
  for (int n : {25, 50, 100}) {
    const MeshSurface mesh(patch_mesh(patch, n), 1.0);
    const Planner planner(mesh, cutter);
    double worst = 0;
    for (const Vec2& f : points)
      worst = std::max(worst, std::abs(planner.plan_position(f).position.drop_z - reference.plan_position(f).position.drop_z));
    errors.push_back(worst);
  }
  // Halving the spacing divides the error by about 4.
  EXPECT_GT(errors[0] / errors[1], 2.8) << errors[0] << " " << errors[1];
  EXPECT_GT(errors[1] / errors[2], 2.8) << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], 0.01);
}

TEST(MeshVerify, PlansOnAPaperMeshPassTheMeshVerifier) {
  const TriangleMesh mesh = patch_mesh(paper_surface("concave"), 60);
  for (CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
    const Cutter cutter{kind, 6.7, 6.0};
    const MeshSurface surface(mesh, 1.0);
    FootprintSpec fp;
    fp.side_step = 36;
    fp.forward_step = 6;
    const Toolpath path = Planner(surface, cutter).plan(make_footprint(fp));
    VerifyOptions vo;
    vo.check_motion = false;  // the positions are the point here (issue 9: the motion is checked once the planner refines the step)
    vo.tolerance_mm = 1e-3;
    const VerifyReport report = verify_toolpath(path, mesh, cutter, vo);
    EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
    EXPECT_LT(report.worst_gouge_mm, 1e-5);
    EXPECT_GT(report.with_p2, report.cut_positions / 2);
  }
}

TEST(MeshSurface, SamplesLieOnTheMeshAndKnowTheirTriangle) {
  const TriangleMesh mesh = patch_mesh(paper_surface("convex"), 20);
  const MeshSurface surface(mesh, 2.0);
  const SampleSet& s = surface.samples();
  ASSERT_GT(s.size(), 1000);
  ASSERT_EQ(s.source_triangles.size(), static_cast<size_t>(s.size()));
  for (int k = 0; k < s.size(); k += 37) {
    const auto& t = mesh.triangles[s.source_triangles[k]];
    const Vec3& b = s.source_barycentric[k];
    const Vec3 q = b.x() * mesh.vertices[t[0]] + b.y() * mesh.vertices[t[1]] + b.z() * mesh.vertices[t[2]];
    EXPECT_NEAR((q - s.points[k]).norm(), 0, 1e-9);
    EXPECT_NEAR(b.sum(), 1, 1e-9);
  }
  EXPECT_TRUE(std::isinf(surface.point(Vec2(500, 500)).z())) << "off the mesh there is no surface";
}

// The closed-form facet of an axial touch (the tool's support point) against a dense scan of the
// facet: random facets and tools, the tool vertical and tilted. lowest_near with the shape must find
// the facet's highest touch at least as well as the scan (and the parameter search without it), and
// where the support point falls inside the facet, lie on it.
TEST(MeshSurface, AnAxialTouchOverAFacetIsItsToolsSupportPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Cutter cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 6.7, 6.0};
    TriangleMesh mesh;
    const Vec3 a(u(rng) * 3, u(rng) * 3, u(rng)), b = a + Vec3(30 + u(rng), u(rng), 6 * u(rng)),
               c = a + Vec3(u(rng), 30 + u(rng), 6 * u(rng));
    mesh.vertices = {a, b, c};
    mesh.triangles = {{0, 1, 2}};
    const MeshSurface surface(mesh, 0.5);
    ToolPosition pose;
    pose.axis = trial < 30 ? Vec3::UnitZ() : Vec3(0.3 * u(rng), 0.3 * u(rng), 1).normalized();
    pose.tip = (a + b + c) / 3 + Vec3(4 * u(rng), 4 * u(rng), 20);
    const Vec3 centre = pose.tip + cutter.ri * pose.axis;
    const Vec3 helper = std::abs(pose.axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 pu = pose.axis.cross(helper).normalized(), pw = pose.axis.cross(pu);
    const auto cost = [&](const Vec3& s) {
      const Vec3 d = s - centre;
      return -touch_height(cutter, std::hypot(d.dot(pu), d.dot(pw)), d.dot(pose.axis));
    };
    double scan = INFINITY;
    constexpr int kN = 400;
    for (int i = 0; i <= kN; ++i)
      for (int j = 0; i + j <= kN; ++j) scan = std::min(scan, cost(a + (b - a) * (double(i) / kN) + (c - a) * (double(j) / kN)));
    if (!std::isfinite(scan)) continue;
    const AxialTouchShape shape{centre, pose.axis, cutter.ro, cutter.ri, cutter.kind};
    const SurfacePoint from{a, a.head<2>(), false, 0};
    const SurfacePoint closed = surface.lowest_near(from, cost, 50, 1e-7, &shape);
    const SurfacePoint searched = surface.lowest_near(from, cost, 50, 1e-7);
    EXPECT_LE(cost(closed.p), scan + 1e-12) << "trial " << trial;
    EXPECT_LE(cost(closed.p), cost(searched.p) + 1e-9) << "trial " << trial;
    EXPECT_GE(cost(closed.p), scan - 1e-3) << "no point of the facet is higher than the scan allows, trial " << trial;
    // Strictly inside the facet (off its edges): the closed form's answer, not an edge's.
    const Eigen::Matrix<double, 3, 2> e = (Eigen::Matrix<double, 3, 2>() << b - a, c - a).finished();
    const Vec2 bary = e.colPivHouseholderQr().solve(closed.p - a);
    if (bary.minCoeff() > 1e-6 && bary.sum() < 1 - 1e-6) ++inside;
  }
  EXPECT_GT(inside, 20);
}

// lowest_near with an axial touch skips the edges whose touch cannot rise above the best's (a bound from
// the edge's highest point and its distances from the axis). On a coarse, ridged grid mesh, where the
// highest touch often lies on an edge or a vertex, it must find the same touch as the search of every
// edge without the shape, for both cutters and tilted tools.
TEST(MeshSurface, SkippingEdgesThatCannotRiseAboveTheBestTouchLosesNoTouch) {
  const TriangleMesh mesh = grid_mesh([](double x, double y) { return 2 * std::abs(std::sin(0.4 * x)) + 0.3 * std::cos(0.7 * y); },
                                      -20, 20, -20, 20, 16);
  const MeshSurface surface(mesh, 0.5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int on_edges = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Cutter cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 4 + 3 * std::abs(u(rng)), 1 + 3 * std::abs(u(rng))};
    ToolPosition pose;
    pose.axis = trial < 40 ? Vec3::UnitZ() : Vec3(0.4 * u(rng), 0.4 * u(rng), 1).normalized();
    pose.tip = Vec3(10 * u(rng), 10 * u(rng), 3 + u(rng));
    const ToolFrame frame(cutter, pose);
    const auto cost = [&](const Vec3& s) { return -frame.touch(cutter, s); };
    const AxialTouchShape shape = frame.shape(cutter);
    const SurfacePoint from{surface.point(pose.tip.head<2>()), pose.tip.head<2>(), false, 0};
    const SurfacePoint pruned = surface.lowest_near(from, cost, cutter.ro + cutter.ri, 1e-7, &shape);
    const SurfacePoint every = surface.lowest_near(from, cost, cutter.ro + cutter.ri, 1e-7);
    EXPECT_LE(cost(pruned.p), cost(every.p) + 1e-9) << "trial " << trial;
    // The highest touch on an edge (off every facet's inside): the case the skipping decides.
    const int under = surface.triangle_under(every.p.head<2>());
    if (under >= 0) {
      const auto& t = mesh.triangles[under];
      const Eigen::Matrix<double, 3, 2> e =
          (Eigen::Matrix<double, 3, 2>() << mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]).finished();
      const Vec2 bary = e.colPivHouseholderQr().solve(every.p - mesh.vertices[t[0]]);
      if (bary.minCoeff() < 1e-6 || bary.sum() > 1 - 1e-6) ++on_edges;
    }
  }
  EXPECT_GT(on_edges, 20);
}

}  // namespace
}  // namespace vcrf
