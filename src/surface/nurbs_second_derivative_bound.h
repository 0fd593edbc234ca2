// Proved bounds of |S_uu|, |S_uv| and |S_vv| of a B-spline or NURBS patch over its whole domain, for
// the verifier's second-order depth bound (derivation in docs/nurbs.md, "Second-derivative bounds").
#pragma once

#include <optional>

#include "surface/nurbs_speed_bound.h"

namespace vcrf {

/// Upper bounds of |S_uu|, |S_uv| and |S_vv| over the domain of `net` (its knots as given, the net
/// refined here), `speed` the patch's proved speed bounds (nurbs_speed_bound). None where the first
/// derivatives may jump (a crease: an interior knot of multiplicity the degree whose two sides'
/// derivatives differ, as where a STEP face is two faces joined at an angle), since a bound on the
/// second derivatives span by span then says nothing across it. The exact conics of CAD (double
/// knots in degree 2, tangent arcs) are not creases.
[[nodiscard]] std::optional<Vec3> nurbs_second_derivative_bound(HomogeneousNet net, const Vec2& speed);

}  // namespace vcrf
