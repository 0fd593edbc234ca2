// The simulator on parts of faces: a patch cut into four sub-patches simulates to the same heights as
// the patch (the upper envelope of the pieces is the patch), and a trimmed hole has no design surface.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/nurbs_shapes.h"
#include "support/part_shapes.h"
#include "vcrf/footprint.h"
#include "vcrf/nurbs_patch.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/simulate.h"

namespace vcrf {
namespace {

const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

Toolpath planned_on(const BezierPatch& patch) {
  const PatchSurface surface(patch, 1.0);
  const Planner planner(surface, kTorus);
  FootprintSpec spec;
  spec.across_start = 40, spec.across_end = 110, spec.side_step = 14;
  spec.along_start = 30, spec.along_end = 120, spec.forward_step = 3;
  return planner.plan(make_footprint(spec));
}

void expect_same_or_both_missing(double a, double b, double tolerance, const char* what, std::size_t k) {
  if (std::isnan(a) || std::isnan(b)) {
    EXPECT_EQ(std::isnan(a), std::isnan(b)) << what << " at grid point " << k;
    return;
  }
  EXPECT_NEAR(a, b, tolerance) << what << " at grid point " << k;
}

TEST(PartSimulate, APatchSplitInFourSimulatesToTheSameHeights) {
  const BezierPatch patch = paper_surface("saddle");
  const Toolpath path = planned_on(patch);
  SimulateOptions options;
  options.grid_mm = 1.0;
  const SimulationReport one = simulate_machining(path, patch, kTorus, options);
  const SimulationReport four =
      simulate_machining(path, test::part_of_patches(test::split_bezier(patch, 0.47, 0.53)), kTorus, options);
  ASSERT_EQ(one.map.nx, four.map.nx);
  ASSERT_EQ(one.map.ny, four.map.ny);
  EXPECT_EQ(one.surface_points, four.surface_points);
  EXPECT_EQ(one.surface_points, one.grid_points) << "a patch over the whole square";
  for (std::size_t k = 0; k < one.map.surface_z.size(); ++k) {
    expect_same_or_both_missing(one.map.surface_z[k], four.map.surface_z[k], 1e-9, "surface_z", k);
    expect_same_or_both_missing(one.map.envelope_z[k], four.map.envelope_z[k], 1e-9, "envelope_z", k);
  }
  EXPECT_NEAR(one.gouge.mm, four.gouge.mm, 1e-9);
  EXPECT_NEAR(one.scallop.mm, four.scallop.mm, 1e-9);
}

TEST(PartSimulate, AnExactNurbsCylinderHasItsClosedFormHeights) {
  // The half cylinder x^2 + z^2 = 20^2, z >= 0, 0 <= y <= 40: z = sqrt(400 - x^2) wherever |x| < 20.
  const Part cylinder = Part::of_faces(
      "cylinder", {PartFace{std::make_shared<NurbsPatch>(test::half_cylinder(20, 40)), {}, "cylinder"}});
  Toolpath path;
  ToolPosition p;
  p.kind = PositionKind::Cut, p.axis = Vec3(0, 0, 1), p.tip = Vec3(0, 20, 40);
  path.positions = {p};
  SimulateOptions options;
  options.grid_mm = 0.5;
  const SimulationReport r = simulate_machining(path, cylinder, kTorus, options);
  int checked = 0;
  for (int j = 0; j < r.map.ny; ++j)
    for (int i = 0; i < r.map.nx; ++i) {
      const double x = r.map.x(i);
      if (std::abs(x) > 19.99) continue;  // the steep flanks: the inversion's 1e-9 in x is worth more in z
      ++checked;
      EXPECT_NEAR(r.map.surface_z[r.map.at(i, j)], std::sqrt(400 - x * x), 1e-7) << "x " << x << " y " << r.map.y(j);
    }
  EXPECT_GT(checked, 6000);
}

TEST(PartSimulate, OverlappingFacesGiveTheirUpperEnvelope) {
  // z = 0 over [0, 40]^2 and z = 2 + x / 20 over [10, 30] x [0, 40] above it: the higher counts.
  const BezierPatch low({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}});
  const BezierPatch high({{Vec3(10, 0, 2.5), Vec3(10, 40, 2.5)}, {Vec3(30, 0, 3.5), Vec3(30, 40, 3.5)}});
  const Part part = Part::of_faces("sheets", {PartFace{std::make_shared<BezierPatch>(low), {}, "low"},
                                              PartFace{std::make_shared<BezierPatch>(high), {}, "high"}});
  Toolpath path;
  ToolPosition p;
  p.kind = PositionKind::Cut, p.axis = Vec3(0, 0, 1), p.tip = Vec3(20, 20, 30);
  path.positions = {p};
  SimulateOptions options;
  options.grid_mm = 1.0;
  const SimulationReport r = simulate_machining(path, part, kTorus, options);
  EXPECT_EQ(r.surface_points, r.grid_points);
  for (int j = 0; j < r.map.ny; ++j)
    for (int i = 0; i < r.map.nx; ++i) {
      const double x = r.map.x(i);
      const double expected = x >= 10 && x <= 30 ? 2 + x / 20 : 0;
      EXPECT_NEAR(r.map.surface_z[r.map.at(i, j)], expected, 1e-12) << "x " << x;
    }
}

TEST(PartSimulate, AMeshPartIsSimulatedOnItsTriangles) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(40, 40, 4), Vec3(0, 40, 4)};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  Toolpath path;
  ToolPosition p;
  p.kind = PositionKind::Cut, p.axis = Vec3(0, 0, 1), p.tip = Vec3(20, 20, 30);
  path.positions = {p};
  SimulateOptions options;
  options.grid_mm = 2.0;
  const SimulationReport a = simulate_machining(path, Part::of_mesh("m", mesh), kTorus, options);
  const SimulationReport b = simulate_machining(path, mesh, kTorus, options);
  ASSERT_EQ(a.map.surface_z.size(), b.map.surface_z.size());
  for (std::size_t k = 0; k < a.map.surface_z.size(); ++k) EXPECT_EQ(a.map.surface_z[k], b.map.surface_z[k]);
  EXPECT_NEAR(a.map.surface_z[a.map.at(a.map.nx / 2, a.map.ny / 2)], 2, 1e-12);  // z = y / 10
}

TEST(PartSimulate, ATrimmedHoleHasNoDesignSurface) {
  // z = 0 over [0, 40]^2 with the hole of radius 8 about (20, 20) (a 64-gon inscribed in the circle, in
  // parameters: x = 40 u, y = 40 v); one pass of a vertical tool along y = 20 at z = 0.
  const BezierPatch plane({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}});
  const int n = 64;
  const Part part = test::trimmed_part(
      plane, {{Vec2(-0.1, -0.1), Vec2(1.1, -0.1), Vec2(1.1, 1.1), Vec2(-0.1, 1.1)}, test::circle_loop(Vec2(0.5, 0.5), 0.2, n)});
  Toolpath path;
  for (int k = 0; k <= 20; ++k) {
    ToolPosition p;
    p.index = k, p.kind = PositionKind::Cut, p.axis = Vec3(0, 0, 1);
    p.tip = Vec3(2.0 * k, 20, 0), p.footprint = Vec2(p.tip.x(), p.tip.y());
    path.positions.push_back(p);
  }
  SimulateOptions options;
  options.grid_mm = 0.5;
  const SimulationReport r = simulate_machining(path, part, kTorus, options);
  const double inradius = 8 * std::cos(M_PI / n);
  int in_hole = 0, on_face = 0;
  for (int j = 0; j < r.map.ny; ++j)
    for (int i = 0; i < r.map.nx; ++i) {
      const std::size_t k = r.map.at(i, j);
      const double d = std::hypot(r.map.x(i) - 20, r.map.y(j) - 20);
      if (d < inradius - 1e-6) {
        ++in_hole;
        EXPECT_TRUE(std::isnan(r.map.surface_z[k])) << "(" << r.map.x(i) << ", " << r.map.y(j) << ") is in the hole";
      } else if (d > 8 + 1e-6) {
        ++on_face;
        EXPECT_NEAR(r.map.surface_z[k], 0, 1e-12) << "(" << r.map.x(i) << ", " << r.map.y(j) << ")";
      }
    }
  EXPECT_GT(in_hole, 700);  // about pi 8^2 / 0.25
  EXPECT_GT(on_face, 5000);
  // Exactly the grid points outside the face (in the 64-gon) have no surface.
  const PartFace& face = part.faces()[0];
  for (int j = 0; j < r.map.ny; ++j)
    for (int i = 0; i < r.map.nx; ++i) {
      const Vec2 uv = Vec2(r.map.x(i), r.map.y(j)) / 40;
      if (face.trim_distance(uv) < 1e-9) continue;  // on the trim: either side is right
      EXPECT_EQ(std::isnan(r.map.surface_z[r.map.at(i, j)]), !face.contains(uv))
          << "(" << r.map.x(i) << ", " << r.map.y(j) << ")";
    }
  EXPECT_LT(r.gouge.mm, 1e-9) << "the tool rests on the plane; over the hole nothing can be gouged";
}

}  // namespace
}  // namespace vcrf
