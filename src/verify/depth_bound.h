// Proved upper bounds of the penetration depth over a cell of a face's parameters, for the verifier's
// exhaustive search (docs/verifier.md, "Exhaustive search"). Only the face's proved bounds (speed,
// second derivatives) and the cutter's own geometry; nothing of the planner.
//
// depth(X) = Ri - D(X), D the distance to the cutter's core set K (major circle or disk). Over a cell
// [lo, hi] of parameters holding a point c whose depth is known, with a = the largest |w - c| per
// parameter over the cell (uv units) and B the face's speed bounds:
//   first order:  |S(w) - S(c)| <= B_u a_u + B_v a_v = L, and depth is 1-Lipschitz, so
//                 depth <= depth(c) + L.
//   second order: along the segment c -> w, f(t) = depth(S(c + t dw)) has
//                 f'' <= H (B_u |dw_u| + B_v |dw_v|)^2 + |dw|^T B2 |dw|
//                 with B2 the face's second-derivative bounds and H a bound of |Hess D| over the ball of
//                 radius L about S(c). D is a distance to a circle: Hess D has eigenvalues 0, 1/D and
//                 (rho - Ro) / (D rho), so H = max(1/D_min, 1/rho_min) with D_min = D - L, rho_min =
//                 rho - L (both > 0, else no bound); to a disk (bull-nose, a convex set) H = 1/D_min. Then
//                 depth <= depth(c) + |g_u| a_u + |g_v| a_v + (H L^2 + B2_uu a_u^2 + 2 B2_uv a_u a_v + B2_vv a_v^2) / 2
//                 with g = -(n . S_u, n . S_v), n the unit gradient of D at S(c).
#pragma once

#include <optional>

#include "vcrf/cutter.h"
#include "vcrf/face.h"
#include "vcrf/geometry.h"

namespace vcrf::verify {

/// A face's proved bounds, in mm per unit of its own parameters.
struct FaceBounds {
  Vec2 speed{0, 0};            ///< of |S_u|, |S_v|
  std::optional<Vec3> second;  ///< of |S_uu|, |S_uv|, |S_vv|; none: first order only
};

/// Depth, with what the second-order bound needs of the core at a point.
struct CorePoint {
  double depth = 0;           ///< Ri - D
  double distance = 0;        ///< D
  double rho = 0;             ///< distance from the tool's axis
  Vec3 gradient{0, 0, 0};     ///< unit gradient of D (from the nearest core point towards x)
};

/// The depth of x and the core's local geometry there (the same formula as penetration_depth).
[[nodiscard]] CorePoint core_point(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x);

/// First-order bound over a cell whose largest parameter offsets from c are `reach_uv` (uv units).
[[nodiscard]] inline double first_order_bound(double depth_at_c, const Vec2& reach_uv, const FaceBounds& b) {
  return depth_at_c + b.speed.x() * reach_uv.x() + b.speed.y() * reach_uv.y();
}

/// Second-order bound from the jet at c (derivatives in uv); +infinity where it does not hold (the
/// ball about S(c) reaches the core or, for a torus, the axis) or the face has no second bounds.
[[nodiscard]] double second_order_bound(const Cutter& cutter, const CorePoint& at_c, const SurfaceJet& jet,
                                        const Vec2& reach_uv, const FaceBounds& b);

/// Second-order bound over a flat triangle with corners `corners` (a mesh's triangle or a piece of
/// one), from the core at a point c of its plane: along c -> X the depth's second derivative is at most
/// H |X - c|^2 (the plane has no curvature of its own), and its first-order term is linear, so largest
/// at a corner: depth <= depth(c) + max_k (-n . (V_k - c)) + H R^2 / 2, R = max_k |V_k - c|, H as above
/// over the ball of radius R. +infinity where the ball reaches the core or, for a torus, the axis.
[[nodiscard]] double second_order_bound_over_triangle(const Cutter& cutter, const CorePoint& at_c, const Vec3& c,
                                                      const Vec3 (&corners)[3]);

}  // namespace vcrf::verify
