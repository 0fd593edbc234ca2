// Proved bounds of |S_u| and |S_v| of a B-spline or NURBS patch over its whole domain, for the sample
// grids that derive their guaranteed spacing from them (derivation in docs/nurbs.md).
#pragma once

#include <vector>

#include "vcrf/geometry.h"

namespace vcrf {

/// A tensor-product net in homogeneous form: points[i * cols + j] = (w P_ij, w_ij).
struct HomogeneousNet {
  int degree_u = 0, degree_v = 0;
  int rows = 0, cols = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<Eigen::Vector4d> points;
};

/// Clamps both domains (end knots of multiplicity degree) and halves every non-empty knot span until
/// each direction has about 16 of them (within a budget of control points): the same surface, its
/// control points closer to it, so that window-wise bounds are tight (docs/nurbs.md).
void refine_for_bounds(HomogeneousNet& net);

/// Upper bounds of |S_u| and |S_v| over [knots_u[p], knots_u[rows]] x [knots_v[q], knots_v[cols]].
/// The net is first refined by knot insertion (the same surface, smaller windows), then bounded: a
/// polynomial patch by the convex hull of its hodograph's control points, a rational one by the
/// window bound of docs/nurbs.md. `rational` false: all weights are equal.
[[nodiscard]] Vec2 nurbs_speed_bound(HomogeneousNet net, bool rational);

}  // namespace vcrf
