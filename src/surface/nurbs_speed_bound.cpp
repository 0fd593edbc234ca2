#include "surface/nurbs_speed_bound.h"

#include <algorithm>
#include <cmath>

namespace vcrf {
namespace {

using V4 = Eigen::Vector4d;

/// The refinement stops once a direction has this many non-empty spans: the bounds then lie within a
/// few per cent of the sampled maximum on the test patches (docs/nurbs.md).
constexpr int kTargetSpans = 16;
/// At most this many control points after refinement (the cost of a construction stays small).
constexpr size_t kMaxRefinedPoints = 1 << 18;
/// The refined net represents the surface up to rounding (a few ulps per insertion): the bound is
/// widened by this relative margin so that rounding cannot take it below the exact one.
constexpr double kRoundingMargin = 1e-9;

int non_empty_spans(const std::vector<double>& t, int p, int n) {
  int count = 0;
  for (int k = p; k < n; ++k) count += t[k] < t[k + 1];
  return count;
}

/// Boehm's insertion of `x` (inside the domain, ends included) into knots_u, every column at once
/// (The NURBS Book A5.1): with k the non-empty span t_k <= x <= t_{k+1},
/// Q_i = a_i P_i + (1 - a_i) P_{i-1} for k-p+1 <= i <= k, a_i = (x - t_i) / (t_{i+p} - t_i)
/// (denominators >= t_{k+1} - t_k > 0). For x = t_{k+1} this is the insertion at the span's upper end:
/// every new point is still the blossom of span k's polynomial at its p knots.
void insert_knot_u(HomogeneousNet& net, double x) {
  const int p = net.degree_u, n = net.rows, cols = net.cols;
  const auto& t = net.knots_u;
  int k = static_cast<int>(std::upper_bound(t.begin() + p, t.begin() + n, x) - t.begin()) - 1;
  while (!(t[k] < t[k + 1])) --k;
  std::vector<V4> out(static_cast<size_t>(n + 1) * cols);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < cols; ++j) {
      V4& q = out[static_cast<size_t>(i) * cols + j];
      if (i <= k - p) {
        q = net.points[static_cast<size_t>(i) * cols + j];
      } else if (i <= k) {
        const double a = (x - t[i]) / (t[i + p] - t[i]);
        const size_t here = static_cast<size_t>(i) * cols + j;
        q = a * net.points[here] + (1 - a) * net.points[here - cols];
      } else {
        q = net.points[static_cast<size_t>(i - 1) * cols + j];
      }
    }
  }
  net.knots_u.insert(net.knots_u.begin() + k + 1, x);
  net.points = std::move(out);
  net.rows = n + 1;
}

/// Raises the multiplicity of both domain ends to the degree (the patch is unchanged on its domain):
/// the control points of an unclamped net that lie beyond the domain's ends then drop out of every
/// window of the domain, and the end rows are points of the surface.
void clamp_u(HomogeneousNet& net) {
  const int p = net.degree_u;
  for (int end = 0; end < 2; ++end) {
    const double x = end == 0 ? net.knots_u[p] : net.knots_u[net.rows];
    const int multiplicity = static_cast<int>(std::count(net.knots_u.begin(), net.knots_u.end(), x));
    for (int m = multiplicity; m < p; ++m) insert_knot_u(net, x);
  }
}

HomogeneousNet transposed(const HomogeneousNet& net) {
  HomogeneousNet t;
  t.degree_u = net.degree_v, t.degree_v = net.degree_u;
  t.rows = net.cols, t.cols = net.rows;
  t.knots_u = net.knots_v, t.knots_v = net.knots_u;
  t.points.resize(net.points.size());
  for (int i = 0; i < net.rows; ++i)
    for (int j = 0; j < net.cols; ++j)
      t.points[static_cast<size_t>(j) * net.rows + i] = net.points[static_cast<size_t>(i) * net.cols + j];
  return t;
}

/// Clamps the u-domain, then halves every non-empty span of it `rounds` times.
void refine_u(HomogeneousNet& net, int rounds) {
  clamp_u(net);
  for (int r = 0; r < rounds; ++r) {
    std::vector<double> midpoints;
    const auto& t = net.knots_u;
    for (int k = net.degree_u; k < net.rows; ++k)
      if (t[k] < t[k + 1]) midpoints.push_back(0.5 * (t[k] + t[k + 1]));
    for (double x : midpoints) insert_knot_u(net, x);
  }
}

int rounds_for(int spans, int points, size_t budget) {
  int rounds = 0;
  while ((spans << rounds) < kTargetSpans && static_cast<size_t>(points + (spans << (rounds + 1))) <= budget) ++rounds;
  return rounds;
}

/// A polynomial patch: S_u is the B-spline of degree (p - 1, q) with control points
/// Q_ij = p (P_{i+1,j} - P_ij) / (t_{i+p+1} - t_{i+1}) (a zero denominator multiplies a basis function
/// that vanishes), so |S_u| <= max |Q_ij| by the convex hull.
double polynomial_bound_u(const HomogeneousNet& net) {
  const int p = net.degree_u, q = net.degree_v;
  const auto& t = net.knots_u;
  // Only the rows and columns whose basis functions live on the domain's non-empty spans.
  const auto active = [](const std::vector<double>& knots, int deg, int n, int& lo, int& hi) {
    int first = deg, last = n - 1;
    while (!(knots[first] < knots[first + 1])) ++first;
    while (!(knots[last] < knots[last + 1])) --last;
    lo = first - deg, hi = last;
  };
  int i_lo, i_hi, j_lo, j_hi;
  active(t, p, net.rows, i_lo, i_hi);
  active(net.knots_v, q, net.cols, j_lo, j_hi);
  double bound = 0;
  for (int i = i_lo; i < i_hi; ++i) {
    const double span = t[i + p + 1] - t[i + 1];
    if (!(span > 0)) continue;
    for (int j = j_lo; j <= j_hi; ++j) {
      const V4& a = net.points[static_cast<size_t>(i) * net.cols + j];
      const V4& b = net.points[static_cast<size_t>(i + 1) * net.cols + j];
      bound = std::max(bound, p * (b.head<3>() / b.w() - a.head<3>() / a.w()).norm() / span);
    }
  }
  return bound;
}

/// A rational patch, window by window (span ku of u, kv of v; rows ku-p..ku, columns kv-q..kv):
///   |S_u| <= max_ij p / (t_{i+p+1} - t_{i+1}) (min(w_ij, w_{i+1,j}) |P_{i+1,j} - P_ij|
///                                              + |w_{i+1,j} - w_ij| diam) / w_min,
/// diam the window's box diagonal and w_min its smallest weight (docs/nurbs.md).
double rational_bound_u(const HomogeneousNet& net) {
  const int p = net.degree_u, q = net.degree_v;
  const auto& tu = net.knots_u;
  const auto& tv = net.knots_v;
  const auto point = [&](int i, int j) -> Vec3 {
    const V4& h = net.points[static_cast<size_t>(i) * net.cols + j];
    return h.head<3>() / h.w();
  };
  const auto weight = [&](int i, int j) { return net.points[static_cast<size_t>(i) * net.cols + j].w(); };
  double bound = 0;
  for (int ku = p; ku < net.rows; ++ku) {
    if (!(tu[ku] < tu[ku + 1])) continue;
    for (int kv = q; kv < net.cols; ++kv) {
      if (!(tv[kv] < tv[kv + 1])) continue;
      Box3 window;
      double w_min = weight(ku, kv);
      for (int i = ku - p; i <= ku; ++i)
        for (int j = kv - q; j <= kv; ++j) {
          window.extend(point(i, j));
          w_min = std::min(w_min, weight(i, j));
        }
      const double diameter = (window.max - window.min).norm();
      for (int i = ku - p; i < ku; ++i)
        for (int j = kv - q; j <= kv; ++j) {
          const double wa = weight(i, j), wb = weight(i + 1, j);
          const double term = std::min(wa, wb) * (point(i + 1, j) - point(i, j)).norm() + std::abs(wb - wa) * diameter;
          bound = std::max(bound, p / (tu[i + p + 1] - tu[i + 1]) * term / w_min);
        }
    }
  }
  return bound;
}

}  // namespace

void refine_for_bounds(HomogeneousNet& net) {
  const int spans_u = non_empty_spans(net.knots_u, net.degree_u, net.rows);
  const int spans_v = non_empty_spans(net.knots_v, net.degree_v, net.cols);
  const size_t budget_u = kMaxRefinedPoints / static_cast<size_t>(net.cols) / 2;
  refine_u(net, rounds_for(spans_u, net.rows, budget_u));
  HomogeneousNet t = transposed(net);
  const size_t budget_v = kMaxRefinedPoints / static_cast<size_t>(t.cols);
  refine_u(t, rounds_for(spans_v, t.rows, budget_v));
  net = transposed(t);
}

Vec2 nurbs_speed_bound(HomogeneousNet net, bool rational) {
  refine_for_bounds(net);
  const double bound_u = rational ? rational_bound_u(net) : polynomial_bound_u(net);
  const HomogeneousNet t = transposed(net);
  const double bound_v = rational ? rational_bound_u(t) : polynomial_bound_u(t);
  return Vec2(bound_u, bound_v) * (1 + kRoundingMargin);
}

}  // namespace vcrf
