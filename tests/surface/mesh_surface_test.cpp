// Planning on meshes: closed forms on meshes of planes and spheres, convergence of paper-surface
// meshes to the Bézier result, and the independent mesh verifier on the toolpaths.
#include <gtest/gtest.h>

#include <cmath>

#include "support/grid_mesh.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/tessellate.h"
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

}  // namespace
}  // namespace vcrf
