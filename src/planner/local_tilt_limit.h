// How far the tool may turn about the pseudo-insert axis before it cuts in at the first contact P
// itself. Turning about that axis keeps P on the insert circle and keeps the tangent plane, but it
// brings other points of the insert to P, and with them another curvature across the insert
// (along the pivot axis a):
//   kappa_a(mu) = cos(mu) / (Ro + Ri cos(mu)),
// mu the angle on the insert circle of the tool point at P (0 at the outer equator, -pi/2 at the
// bottom); a positive turn beta puts the point mu = lambda_P - beta at P. Along the insert (m) the
// curvature stays 1/Ri. The tool stays clear of the surface near P while II_tool - II_surface is
// positive semi-definite, i.e. while
//   kappa_a(mu) >= kappa_crit = h_aa + h_ma^2 / (1/Ri - h_mm),
// with h the surface's second fundamental form in the (m, a) frame, measured towards the tool. kappa_a
// grows with cos(mu), so the limit is cos(mu) = c_crit = kappa_crit Ro / (1 - kappa_crit Ri). A
// bull-nose also stops where P reaches the edge of its flat bottom (mu = -pi/2): past it P would be
// inside the solid. Derivation: docs/method.md, "Tilt limit at P".
#pragma once

#include "vcrf/cutter.h"

namespace vcrf {

struct LocalTiltLimit {
  double positive;  ///< largest turn in the positive sense (radians), +infinity if none
  double negative;  ///< largest turn in the negative sense (radians, magnitude)
};

/// @param lambda_p angle of P - O1 in the (e, t) plane, in (-pi, 0) on the lower half of the insert.
/// @param h_mm,h_ma,h_aa the surface's second fundamental form at P in the (m, a) frame, measured along
///        the tool's inward normal (O1 - P) / Ri: positive where the surface bends towards the tool.
[[nodiscard]] LocalTiltLimit local_tilt_limit(const Cutter& cutter, double lambda_p, double h_mm, double h_ma,
                                              double h_aa);

/// The part of the limit that holds whatever the surface: a bull-nose's flat faces reaching P
/// (mu = -pi/2 turning positive, mu = +pi/2 turning negative). None for a torus.
[[nodiscard]] LocalTiltLimit flat_face_limit(const Cutter& cutter, double lambda_p);

}  // namespace vcrf
