// One-dimensional minimisation without derivatives, for the searches along a mesh's edges and around
// the first contact's excluded ball.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "iteration_limits.h"

namespace vcrf {

/// The minimum of f on [a, b] from its best known point x (f(x) = fx), to `tol`: Brent's method
/// (parabolic steps through the three best points, golden-section steps where a parabola would leave
/// the bracket or not shrink it; Brent, "Algorithms for Minimization without Derivatives", ch. 5). A
/// cost of +infinity (outside the tool's reach) makes the parabola undefined: those steps are golden.
template <class F>
std::pair<double, double> brent_minimum(F f, double a, double b, double x, double fx, double tol) {
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt(5)) / 2
  double w = x, v = x, fw = fx, fv = fx, d = 0, e = 0;
  const double tol1 = 0.25 * tol, tol2 = 2 * tol1;
  for (int it = 0; it < kMaxGoldenSectionSteps; ++it) {
    const double m = 0.5 * (a + b);
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;  // the bracket is within tol about x
    bool golden = true;
    if (std::abs(e) > tol1) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double last = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * last) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        if (x + d - a < tol2 || b - (x + d) < tol2) d = m > x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = x >= m ? a - x : b - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

/// The minimum of f on [0, 1]: nine samples, then Brent's method about the best, to `tol`.
template <class F>
std::pair<double, double> minimize_on_unit_interval(F f, double tol) {
  constexpr int kSeeds = 9;
  double best_t = 0, best_v = f(0.0);
  for (int k = 1; k <= kSeeds; ++k) {
    const double t = double(k) / kSeeds, v = f(t);
    if (v < best_v) best_v = v, best_t = t;
  }
  if (!std::isfinite(best_v)) return {best_t, best_v};  // no seed within reach
  const double a = std::max(0.0, best_t - 1.0 / kSeeds), b = std::min(1.0, best_t + 1.0 / kSeeds);
  const auto [t, v] = brent_minimum(f, a, b, best_t, best_v, tol);
  return v < best_v ? std::pair{t, v} : std::pair{best_t, best_v};
}

}  // namespace vcrf
