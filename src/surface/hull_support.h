// The tool's hull (its torus's outer half with the flat faces) against a facet's plane: the two pieces
// both closed forms of a mesh's facets use, the axial touch's (mesh_surface.cpp) and the circular
// ray's turn (facet_turn_contact.cpp); docs/meshes.md, "Closed-form facets".
#pragma once

#include "vcrf/geometry.h"

namespace vcrf {

/// The hull's support point towards -n (n unit, towards the tool): the point of the major circle
/// (`centre`, `axis`, radius ro) farthest across the axis along -n, moved ri along -n. False, `out`
/// untouched, where n's part across the axis is no longer than `min_across` (the whole bottom circle
/// touches at once).
inline bool hull_support_point(const Vec3& centre, const Vec3& axis, double ro, double ri, const Vec3& n,
                               double min_across, Vec3& out) {
  const Vec3 across = n - n.dot(axis) * axis;
  const double length = across.norm();
  if (!(length > min_across)) return false;
  out = centre - (ro / length) * across - ri * n;
  return true;
}

/// Barycentric coordinates of a point s of the plane of a, b, c (v along b - a, w along c - a), and the
/// determinant of their equations (not positive: a degenerate facet).
struct FacetCoordinates {
  double v, w, det;
  /// Inside the closed facet, to `slack` in the coordinates.
  [[nodiscard]] bool inside(double slack) const { return v >= -slack && w >= -slack && v + w <= 1 + slack; }
};

inline FacetCoordinates facet_coordinates(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& s) {
  const Vec3 e0 = b - a, e1 = c - a, e2 = s - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = e2.dot(e0), d21 = e2.dot(e1);
  const double det = d00 * d11 - d01 * d01;
  return {(d11 * d20 - d01 * d21) / det, (d00 * d21 - d01 * d20) / det, det};
}

}  // namespace vcrf
