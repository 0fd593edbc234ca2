// Vertical rays (paper §4, corrected eq. 6). A ray goes up from a surface point at horizontal distance
// rho from the tool axis and meets the lower sheet of the tool in closed form. The tool touches the
// point when its insert-centre plane is `lower_sheet_depth(rho)` above it:
//   torus:    (rho - Ro)^2 + z^2 = Ri^2  =>  z = -sqrt(Ri^2 - (rho - Ro)^2),  |rho - Ro| <= Ri
//   bullnose: z = -Ri on the flat bottom (rho <= Ro), the torus corner beyond it (Ro < rho <= Ro + Ri).
// Derivation: docs/method.md, "Vertical rays".
#pragma once

#include <cmath>
#include <limits>

#include "vcrf/cutter.h"

namespace vcrf {

/// Depth of the tool's lower sheet below its insert-centre plane at distance rho from the axis;
/// NaN where the vertical ray misses the tool (outside its shadow, or through a torus's central hole).
[[nodiscard]] inline double lower_sheet_depth(const Cutter& cutter, double rho) {
  const double off = rho - cutter.ro;
  if (cutter.kind == CutterKind::Bullnose && off <= 0) return cutter.ri;
  const double d2 = cutter.ri * cutter.ri - off * off;
  return d2 >= 0 ? std::sqrt(d2) : std::numeric_limits<double>::quiet_NaN();
}

/// Height of the insert-centre plane at which the vertical tool touches the surface point (rho, z):
/// the smallest drop over the shadow is the largest of these. -infinity where the ray misses.
[[nodiscard]] inline double touch_height(const Cutter& cutter, double rho, double z) {
  const double depth = lower_sheet_depth(cutter, rho);
  return std::isnan(depth) ? -std::numeric_limits<double>::infinity() : z + depth;
}

}  // namespace vcrf
