#include "planner/local_tilt_limit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vcrf {

LocalTiltLimit local_tilt_limit(const Cutter& cutter, double lambda_p, double h_mm, double h_ma, double h_aa) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double across = 1 / cutter.ri - h_mm;
  if (!(across > 0)) return {0, 0};  // the surface bends more than the insert along it: no room at all
  const double kappa_crit = h_aa + h_ma * h_ma / across;
  // c_crit = cos(mu) at which the insert's cross curvature falls to kappa_crit (kappa_a < 1/Ri always).
  double c_crit = kappa_crit * cutter.ri >= 1 ? inf : kappa_crit * cutter.ro / (1 - kappa_crit * cutter.ri);
  if (cutter.kind == CutterKind::Bullnose) c_crit = std::max(c_crit, 0.0);  // the corner ends at the flat
  if (c_crit > 1) return {0, 0};
  if (c_crit < -1) return {inf, inf};
  const double mu_limit = std::acos(c_crit);  // the tool point at P must keep |mu| <= mu_limit
  // Positive turns move mu = lambda_p - beta down to -mu_limit; negative turns move it up to +mu_limit.
  return {std::max(lambda_p + mu_limit, 0.0), std::max(mu_limit - lambda_p, 0.0)};
}

LocalTiltLimit flat_face_limit(const Cutter& cutter, double lambda_p) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (cutter.kind != CutterKind::Bullnose) return {inf, inf};
  constexpr double quarter = std::numbers::pi / 2;
  return {std::max(lambda_p + quarter, 0.0), std::max(quarter - lambda_p, 0.0)};
}

}  // namespace vcrf
