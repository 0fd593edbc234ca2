// The smooth model of a mesh: it interpolates the mesh's vertices, approaches the surface the mesh was
// made from at third order in height and first order in curvature; plans on it touch the mesh without
// gouging it, and their tilt converges to the patch's as the mesh is refined (the exact mesh's does not).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "vcrf/bezier_patch.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/smoothed_mesh_surface.h"
#include "vcrf/tessellate.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

/// Largest height and curvature (|d2z/dx2| etc.) errors of the smooth model of the paper's convex surface
/// tessellated with cells x cells, at random points away from the edges.
std::pair<double, double> model_errors(int cells) {
  const BezierPatch patch = paper_surface("convex");
  const SmoothedMeshSurface model(tessellate(patch, cells, cells), 2.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uv(0.1, 0.9);
  double height = 0, curvature = 0;
  for (int k = 0; k < 400; ++k) {
    const double u = uv(rng), v = uv(rng);
    const BezierPatch::Jet j = patch.jet(u, v);  // x = 150 u, y = 150 v on the paper's surfaces
    const Vec2 xy = j.p.head<2>();
    height = std::max(height, std::abs(model.point(xy).z() - j.p.z()));
    const auto shape = model.local_shape(xy);
    EXPECT_TRUE(shape.has_value());
    if (!shape) continue;
    const double s = 1.0 / (150 * 150);  // d2/dx2 = d2/du2 / 150^2
    curvature = std::max({curvature, std::abs(shape->suu.z() - j.suu.z() * s), std::abs(shape->suv.z() - j.suv.z() * s),
                          std::abs(shape->svv.z() - j.svv.z() * s)});
  }
  return {height, curvature};
}

TEST(SmoothedMeshSurface, ItsShapeIsTheDerivativeOfItsPointsInsideAFacet) {
  const TriangleMesh mesh = tessellate(paper_surface("saddle"), 30, 30);
  const SmoothedMeshSurface model(mesh, 2.0);
  int checked = 0;
  for (size_t t = 0; t < mesh.triangles.size(); t += 37) {
    const auto& tri = mesh.triangles[t];
    const Vec2 c = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]).head<2>() / 3;
    const auto shape = model.local_shape(c);
    if (!shape) continue;
    // Central differences at a spacing far inside the facet (edges are ~5 mm): the blend is a polynomial
    // of degree 3 there, so differences of 1e-3 mm agree to ~1e-6 in slope, ~1e-5 in curvature.
    const double d = 1e-3;
    const auto z = [&](double dx, double dy) { return model.point(c + Vec2(dx, dy)).z(); };
    EXPECT_NEAR(shape->su.z(), (z(d, 0) - z(-d, 0)) / (2 * d), 1e-6);
    EXPECT_NEAR(shape->sv.z(), (z(0, d) - z(0, -d)) / (2 * d), 1e-6);
    EXPECT_NEAR(shape->suu.z(), (z(d, 0) - 2 * z(0, 0) + z(-d, 0)) / (d * d), 1e-4);
    EXPECT_NEAR(shape->svv.z(), (z(0, d) - 2 * z(0, 0) + z(0, -d)) / (d * d), 1e-4);
    EXPECT_NEAR(shape->suv.z(), (z(d, d) - z(d, -d) - z(-d, d) + z(-d, -d)) / (4 * d * d), 1e-4);
    EXPECT_NEAR(shape->normal.dot(shape->su), 0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

/// Largest jump of the model's slope across the grid edges x = const of the convex surface's
/// cells x cells mesh (the blend is continuous, its slope only nearly so: docs/meshes.md).
double largest_slope_jump(int cells) {
  const SmoothedMeshSurface model(tessellate(paper_surface("convex"), cells, cells), 2.0);
  const double cell = 150.0 / cells, e = 1e-7;
  double jump = 0;
  for (int i = cells / 4; i < 3 * cells / 4; ++i)
    for (double y = 40.3; y < 110; y += 7.1) {
      const double x = i * cell;
      const auto left = model.local_shape(Vec2(x - e, y)), right = model.local_shape(Vec2(x + e, y));
      if (left && right) jump = std::max(jump, std::abs(left->su.z() - right->su.z()));
    }
  return jump;
}

TEST(SmoothedMeshSurface, ItsSlopeJumpsAcrossEdgesByOrderHSquared) {
  const double coarse = largest_slope_jump(25), fine = largest_slope_jump(100);
  EXPECT_GT(coarse, 0);                // C0, not C1: the jump is there ...
  EXPECT_LT(fine, coarse / 8) << coarse << " -> " << fine;  // ... and falls with h^2 (16x for 4x finer)
}

TEST(SmoothedMeshSurface, InterpolatesTheVerticesAndHasNoPointOffTheMesh) {
  const TriangleMesh mesh = tessellate(paper_surface("saddle"), 20, 20);
  const SmoothedMeshSurface model(mesh, 2.0);
  for (size_t v = 0; v < mesh.vertices.size(); v += 7)
    EXPECT_NEAR(model.point(mesh.vertices[v].head<2>()).z(), mesh.vertices[v].z(), 1e-9);
  EXPECT_EQ(model.point(Vec2(-10, 50)).z(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.clearance_surface(), &model.exact());
}

TEST(SmoothedMeshSurface, ApproachesThePatchAtThirdOrderInHeightAndFirstInCurvature) {
  const auto [h_coarse, k_coarse] = model_errors(25);
  const auto [h_fine, k_fine] = model_errors(100);
  // Four times finer: height error down by at least 4^2.5 = 32, curvature error by at least 2.
  EXPECT_LT(h_fine, h_coarse / 32) << h_coarse << " -> " << h_fine;
  EXPECT_LT(k_fine, k_coarse / 2) << k_coarse << " -> " << k_fine;
  EXPECT_LT(h_fine, 1e-4);
}

/// Max |tilt difference| to the patch, and the toolpath, planned on a cells x cells mesh of the convex
/// surface (two passes of the paper's footprint).
struct MeshPlan {
  double max_tilt_difference = 0, mean_tilt_difference = 0;
  Toolpath path;
  TriangleMesh mesh;
};

MeshPlan plan_on_mesh(int cells, bool smooth) {
  FootprintSpec fp = paper_footprint();
  fp.across_start = 36, fp.across_end = 72, fp.side_step = 36, fp.forward_step = 4;
  const auto footprint = make_footprint(fp);
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const PatchSurface patch(paper_surface("convex"), 1.0);
  const Toolpath reference = Planner(patch, cutter).plan(footprint);
  MeshPlan out;
  out.mesh = tessellate(paper_surface("convex"), cells, cells);
  std::unique_ptr<PartSurface> surface;
  if (smooth) surface = std::make_unique<SmoothedMeshSurface>(out.mesh, 1.0);
  else surface = std::make_unique<MeshSurface>(out.mesh, 1.0);
  out.path = Planner(*surface, cutter).plan(footprint);
  int n = 0;
  for (size_t k = 0; k < footprint.size(); ++k) {
    if (!out.path.positions[k].p1 || !reference.positions[k].p1) continue;
    const double d = std::abs(out.path.positions[k].tilt_deg - reference.positions[k].tilt_deg);
    out.max_tilt_difference = std::max(out.max_tilt_difference, d);
    out.mean_tilt_difference += d, ++n;
  }
  out.mean_tilt_difference /= std::max(n, 1);
  return out;
}

TEST(SmoothMeshPlanning, TiltConvergesToThePatchsAndTheMeshIsNotGouged) {
  const MeshPlan coarse = plan_on_mesh(30, true), fine = plan_on_mesh(120, true);
  // Four times finer: the mean difference falls at least fourfold (first order: the model's curvature),
  // the largest (at the positions most sensitive to curvature) at least twofold.
  EXPECT_LT(fine.mean_tilt_difference, coarse.mean_tilt_difference / 4)
      << coarse.mean_tilt_difference << " -> " << fine.mean_tilt_difference;
  EXPECT_LT(fine.max_tilt_difference, coarse.max_tilt_difference / 2)
      << coarse.max_tilt_difference << " -> " << fine.max_tilt_difference;
  EXPECT_LT(fine.max_tilt_difference, 0.05);
  for (const MeshPlan* m : {&coarse, &fine}) {
    VerifyOptions vo;
    vo.check_motion = false;  // the positions are the point here (issue 9: the motion is checked once the planner refines the step)
    vo.tolerance_mm = 1e-6;          // the moved pose touches the mesh itself, exactly
    vo.contact_tolerance_mm = 0.05;  // the second contact: within the mesh's deviation from the smooth model
    const VerifyReport report = verify_toolpath(m->path, m->mesh, Cutter{CutterKind::Torus, 6.7, 6.0}, vo);
    EXPECT_EQ(report.gouging, 0) << format_verify_report(report, vo);
  }
}

TEST(SmoothMeshPlanning, TheExactMeshsTiltFollowsItsFacetsInstead) {
  // The facets' folds set the tilt on the exact mesh: refining does not bring it to the patch's
  // (docs/meshes.md). This is why the smooth model exists.
  const MeshPlan coarse = plan_on_mesh(30, false), fine = plan_on_mesh(120, false);
  EXPECT_GT(fine.max_tilt_difference, 0.2);
  EXPECT_GT(fine.mean_tilt_difference, coarse.mean_tilt_difference / 4)
      << coarse.mean_tilt_difference << " -> " << fine.mean_tilt_difference;
}

}  // namespace
}  // namespace vcrf
