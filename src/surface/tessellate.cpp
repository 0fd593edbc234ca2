#include "vcrf/tessellate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "vcrf/error.h"

namespace vcrf {
namespace {

/// Largest |P_i+1,j - P_ij| (along u) or |P_i,j+1 - P_ij| (along v) times the degree: a bound on
/// |S_u| or |S_v| over the whole patch, since the derivative is a Bézier patch whose control points
/// are exactly these scaled differences (its values lie in their convex hull).
double speed_bound(const BezierPatch& patch, bool along_u) {
  const int rows = patch.degree_u() + 1, cols = patch.degree_v() + 1;
  double longest = 0;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      if (along_u && i + 1 < rows) longest = std::max(longest, (patch.control_point(i + 1, j) - patch.control_point(i, j)).norm());
      if (!along_u && j + 1 < cols) longest = std::max(longest, (patch.control_point(i, j + 1) - patch.control_point(i, j)).norm());
    }
  return (along_u ? patch.degree_u() : patch.degree_v()) * longest;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// z component of (b - a) x (c - a): twice the signed area of the triangle seen from +z.
double projected_area2(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace

TriangleMesh tessellate(const BezierPatch& patch, int cells_u, int cells_v) {
  if (cells_u < 1 || cells_v < 1)
    throw InputError("tessellation needs at least 1 cell in each direction, got " + std::to_string(cells_u) + " x " +
                     std::to_string(cells_v));
  const std::int64_t triangles = 2 * static_cast<std::int64_t>(cells_u) * cells_v;
  if (triangles > kMaxTessellationTriangles)
    throw InputError("tessellation " + std::to_string(cells_u) + " x " + std::to_string(cells_v) + " cells would make " +
                     std::to_string(triangles) + " triangles, more than the limit of " +
                     std::to_string(kMaxTessellationTriangles));

  TriangleMesh mesh;
  const int nu = cells_u + 1, nv = cells_v + 1;
  mesh.vertices.reserve(static_cast<size_t>(nu) * nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      mesh.vertices.push_back(patch.point(static_cast<double>(i) / cells_u, static_cast<double>(j) / cells_v));

  // Parametric order: a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1). Then
  // (b - a) x (c - a) ~ S_u x S_v du dv for both triangles (a, b, c) and (a, c, d).
  mesh.triangles.reserve(static_cast<size_t>(triangles));
  double area2 = 0;  // twice the projected area of the mesh in parametric order
  for (int i = 0; i < cells_u; ++i)
    for (int j = 0; j < cells_v; ++j) {
      const int a = i * nv + j, b = (i + 1) * nv + j, c = b + 1, d = a + 1;
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
      const Vec3 &pa = mesh.vertices[a], &pc = mesh.vertices[c];
      area2 += projected_area2(pa, mesh.vertices[b], pc) + projected_area2(pa, pc, mesh.vertices[d]);
    }
  // One orientation for the whole mesh (so neighbours agree), turned to face +z.
  if (area2 < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

TriangleMesh tessellate_to_spacing(const BezierPatch& patch, double spacing_mm) {
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("tessellation spacing must be a positive number of mm, got " + number(spacing_mm));
  const double want_u = std::max(1.0, std::ceil(speed_bound(patch, true) / spacing_mm));
  const double want_v = std::max(1.0, std::ceil(speed_bound(patch, false) / spacing_mm));
  if (!(2 * want_u * want_v <= static_cast<double>(kMaxTessellationTriangles)))
    throw InputError("tessellation spacing " + number(spacing_mm) + " mm would need more than " +
                     std::to_string(kMaxTessellationTriangles) + " triangles");
  return tessellate(patch, static_cast<int>(want_u), static_cast<int>(want_v));
}

}  // namespace vcrf
