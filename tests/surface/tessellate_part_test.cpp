// Tessellating a part: faces on grids from their speed bounds, trims followed by clipping the grid's
// triangles, a mesh part as it is.
#include "vcrf/tessellate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/nurbs_shapes.h"
#include "support/part_shapes.h"

namespace vcrf {
namespace {

double area(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec3& a = m.vertices[t[0]];
  return 0.5 * (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).norm();
}

/// z = 0 over [0, 40]^2: x = 40 u, y = 40 v.
BezierPatch plane40() { return BezierPatch({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}}); }

TEST(TessellatePart, ATrimmedHoleHasNoTriangleAndTheAreaFollowsTheTrim) {
  const int n = 64;
  const double radius = 0.2;  // in parameters: 8 mm
  const ParamLoop hole = test::circle_loop(Vec2(0.5, 0.5), radius, n);
  const Part part = test::trimmed_part(plane40(), {{Vec2(-0.1, -0.1), Vec2(1.1, -0.1), Vec2(1.1, 1.1), Vec2(-0.1, 1.1)}, hole});
  const PartFace& face = part.faces()[0];
  const double cell = 1.0;
  const TriangleMesh mesh = tessellate(part, cell);
  ASSERT_FALSE(mesh.triangles.empty());
  const double inradius = 8 * std::cos(M_PI / n);
  for (const Vec3& v : mesh.vertices) EXPECT_GE(std::hypot(v.x() - 20, v.y() - 20), inradius - 1e-9);
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
    // Inside the trim, or within the sagitta of a chord across one cell (at most a cell's diagonal
    // sqrt(2) cell long) of the trim's circle: (sqrt(2) cell)^2 / (8 R) = cell^2 / (4 R).
    const Vec2 uv = Vec2(c.x(), c.y()) / 40;
    EXPECT_TRUE(face.contains(uv) || 40 * face.trim_distance(uv) <= cell * cell / (4 * 8))
        << "a triangle in the hole, centroid (" << c.x() << ", " << c.y() << ")";
    const Vec3 normal = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GE(normal.z(), 0) << "faces +z";
    total += area(mesh, t);
  }
  // The 64-gon's area is n/2 R^2 sin(2 pi / n). Clipping follows its edges exactly and cuts its corners
  // by chords inside one cell; keeping only whole cells would miss about half a cell along the
  // perimeter (about 25 mm^2 here).
  const double hole_area = 0.5 * n * 64 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(total, 1600 - hole_area, 0.5);
}

TEST(TessellatePart, AnUntrimmedFaceIsTheSpacingTessellationOfThePatch) {
  const BezierPatch patch = paper_surface("saddle");
  const Part part = Part::of_faces("one", {PartFace{std::make_shared<BezierPatch>(patch), {}, "patch"}});
  const TriangleMesh a = tessellate(part, 3.0), b = tessellate_to_spacing(patch, 3.0);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t k = 0; k < a.vertices.size(); ++k) EXPECT_EQ(a.vertices[k], b.vertices[k]);
  for (std::size_t k = 0; k < a.triangles.size(); ++k) EXPECT_EQ(a.triangles[k], b.triangles[k]);
}

TEST(TessellatePart, FourSubPatchesCoverThePatch) {
  const BezierPatch patch = paper_surface("convex");
  const Part four = test::part_of_patches(test::split_bezier(patch, 0.47, 0.53));
  const TriangleMesh split = tessellate(four, 2.0), whole = tessellate_to_spacing(patch, 2.0);
  double a_split = 0, a_whole = 0;
  for (const auto& t : split.triangles) a_split += area(split, t);
  for (const auto& t : whole.triangles) a_whole += area(whole, t);
  EXPECT_NEAR(a_split, a_whole, 1e-3 * a_whole) << "both converge to the patch's area";
  // Every vertex lies on the patch: over (x, y) = 150 (u, v) the patch's z.
  for (const Vec3& v : split.vertices) EXPECT_NEAR(v.z(), patch.point(v.x() / 150, v.y() / 150).z(), 1e-9);
}

TEST(TessellatePart, AMeshPartIsReturnedAsItIs) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1)};
  m.triangles = {{0, 1, 2}};
  const TriangleMesh out = tessellate(Part::of_mesh("m", m), 0.1);
  EXPECT_EQ(out.vertices, m.vertices);
  EXPECT_EQ(out.triangles, m.triangles);
}

}  // namespace
}  // namespace vcrf
