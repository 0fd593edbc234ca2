// Exact depth of a point inside the cutter solid, for the independent gouge verifier. Depends only on
// the cutter's shape, never on the planner's ray code.
//
// Frame: C is the centre of the major circle, t the unit tool axis (tip -> spindle). For a point X,
//   d   = X - C,
//   h   = d . t                 (height along the axis),
//   rho = |d - h t|             (distance from the axis).
// Distance from X to the cutter's core set K:
//   torus    (K = major circle, radius Ro in the plane h = 0):  D = sqrt((rho - Ro)^2 + h^2)
//   bullnose (K = flat disk rho <= Ro in the plane h = 0):      D = sqrt(max(rho - Ro, 0)^2 + h^2)
// On the axis (rho = 0) the torus formula gives D = sqrt(Ro^2 + h^2): every point of the circle is
// equally near, so no radial direction is needed. The cutter solid is { D <= Ri }, hence
//   penetration depth          = Ri - D    (> 0 inside the solid, i.e. a gouge; < 0 clearance),
//   distance to the tool surface = |D - Ri|.
// Outside the solid D - Ri is the exact Euclidean distance to it. Inside, Ri - D is the exact distance
// to its boundary for a bullnose (convex solid) and for a torus with Ri <= Ro; for Ri > Ro the tube
// overlaps itself near the axis and Ri - D is then a lower bound of the depth. Gouge test: depth > tol.
#pragma once

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"

namespace vcrf::verify {

/// Distance D from x to the core set of the cutter (major circle for a torus, flat disk for a bullnose).
/// `axis` must be unit.
[[nodiscard]] double distance_to_cutter_core(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x);

/// Ri - D: positive when x is inside the cutter solid (by how much), negative when clear.
[[nodiscard]] double penetration_depth(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x);

/// |D - Ri|: how far x is from the cutter's surface, on either side.
[[nodiscard]] double distance_to_tool_surface(const Cutter& cutter, const Vec3& centre, const Vec3& axis,
                                              const Vec3& x);

/// Largest distance from C of any point of the cutter solid: Ro + Ri for both kinds.
[[nodiscard]] inline double cutter_reach(const Cutter& cutter) { return cutter.ro + cutter.ri; }

}  // namespace vcrf::verify
