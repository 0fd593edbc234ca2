// Proved bounds of |S_uu|, |S_uv| and |S_vv| of a B-spline or NURBS patch over its whole domain, for
// the verifier's second-order depth bound (derivation in docs/nurbs.md, "Second-derivative bounds").
#pragma once

#include <optional>
#include <vector>

#include "surface/nurbs_speed_bound.h"

namespace vcrf {

struct NurbsSecondDerivativeBound {
  std::optional<Vec3> bound;            ///< of |S_uu|, |S_uv|, |S_vv| on every span (none if not finite)
  std::vector<double> creases_u, creases_v;  ///< interior knots where S_u or S_v may jump
};

/// Upper bounds of |S_uu|, |S_uv| and |S_vv| over the domain of `net` (its knots as given, the net
/// refined here), span by span, `speed` the patch's proved speed bounds (nurbs_speed_bound); and the
/// creases, where the first derivatives may jump (an interior knot of multiplicity the degree whose
/// two sides' derivatives differ, or above the degree), across which the bound says nothing. The
/// exact conics of CAD (double knots in degree 2, tangent arcs) are not creases.
[[nodiscard]] NurbsSecondDerivativeBound nurbs_second_derivative_bound(HomogeneousNet net, const Vec2& speed);

}  // namespace vcrf
