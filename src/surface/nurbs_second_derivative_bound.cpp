#include "surface/nurbs_second_derivative_bound.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vcrf {
namespace {

using V4 = Eigen::Vector4d;

/// As nurbs_speed_bound's: rounding in the refined net cannot take the bound below the exact one.
constexpr double kRoundingMargin = 1e-9;

/// Relative size of a jump in the first derivative at a knot that is taken for rounding (the same
/// derivative computed from two sides), not for a crease.
constexpr double kJumpTolerance = 1e-12;

/// The interior knots where S_u (along_u) or S_v may jump: of multiplicity above the degree d (which
/// NurbsPatch refuses; kept for any other caller), or of multiplicity d where the one-sided S_u may
/// differ. There the patch passes through the control points X_{s-1} (s the first index of x in t),
/// and the homogeneous derivative B-spline (degree d - 1, knots t_1..., x of multiplicity d) has the
/// limits D1_{s-2} from below and D1_{s-1} from above (D1 as in the bound below). (The homogeneous
/// derivative itself jumps at the tangent joint of two conic arcs; S_u does not.)
std::vector<double> creases(const HomogeneousNet& net, bool along_u) {
  std::vector<double> out;
  const int d = along_u ? net.degree_u : net.degree_v;
  const int n = along_u ? net.rows : net.cols, across = along_u ? net.cols : net.rows;
  const auto& t = along_u ? net.knots_u : net.knots_v;
  const auto X = [&](int i, int k) -> const V4& {
    return along_u ? net.points[static_cast<size_t>(i) * net.cols + k] : net.points[static_cast<size_t>(k) * net.cols + i];
  };
  const auto D1 = [&](int i, int k) -> V4 { return d * (X(i + 1, k) - X(i, k)) / (t[i + d + 1] - t[i + 1]); };
  const double lo = t[d], hi = t[n];
  for (int s = d + 1; s < n; ++s) {
    if (!(t[s] > lo && t[s] < hi) || t[s] == t[s - 1]) continue;  // s: the first index of an interior knot
    int multiplicity = 1;
    while (s + multiplicity < n + d + 1 && t[s + multiplicity] == t[s]) ++multiplicity;
    if (multiplicity < d) continue;
    if (multiplicity > d) {
      out.push_back(t[s]);
      continue;
    }
    // Along the knot line the patch is S = A / w with A, w the B-splines (in the other parameter) of
    // the points X_{s-1,k}, and the homogeneous derivative jumps by J(v) = sum_k N_k(v) J_k, J_k =
    // D1_{s-1,k} - D1_{s-2,k}; S_u = (A_u - w_u S) / w jumps by (J.head - J.w S) / w. It is zero for
    // every v if J_k = mu X_{s-1,k} with one mu for all k (then J = mu (A, w)); a mu per row alone is
    // not enough (each row smooth, the patch between them not). Anything else is taken for a crease.
    // Compared in a frame whose origin o is a point of the knot line (homogeneous heads less w o): the
    // condition is the same in any frame, but the tolerance must not grow with the part's distance
    // from the origin (a review found a 4 % jump passing at 1e6 mm).
    const V4& first = X(s - 1, 0);
    const Vec3 o = first.head<3>() / first.w();
    const auto local = [&](const V4& x) {
      V4 shifted = x;
      shifted.head<3>() -= x.w() * o;
      return shifted;
    };
    const double mu = (D1(s - 1, 0) - D1(s - 2, 0)).w() / first.w();
    for (int k = 0; k < across; ++k) {
      const V4 below = local(D1(s - 2, k)), above = local(D1(s - 1, k));
      const V4 off = (above - below) - mu * local(X(s - 1, k));
      // The shift's own rounding (|o| times the weights' derivative) is part of the scale: far from the
      // origin the homogeneous points carry that much rounding whatever the patch.
      const double scale = std::max(below.norm(), above.norm()) +
                           o.norm() * std::max(std::abs(D1(s - 2, k).w()), std::abs(D1(s - 1, k).w()));
      if (off.norm() > kJumpTolerance * scale) {
        out.push_back(t[s]);
        break;
      }
    }
  }
  return out;
}

}  // namespace

// In homogeneous form X = (w S, w), translated by the window's centre c (S - c has the same
// derivatives as S): A = w (S - c) and w are polynomial on the window, and differentiating w (S - c) = A
//   w S_uu = A_uu - 2 w_u S_u - w_uu (S - c),
//   w S_uv = A_uv - w_u S_v - w_v S_u - w_uv (S - c),
// so |S_uu| <= (|A_uu| + 2 |w_u| B_u + |w_uu| r) / w_min, r the window's half diagonal (S lies in the
// window's box, weights positive), w_min its smallest weight. |A_uu|, |w_u| ... are bounded by the
// convex hull of the derivative B-splines' control points (The NURBS Book, eq. 3.8 and 3.17):
//   D1_i = p (X_{i+1} - X_i) / (t_{i+p+1} - t_{i+1}),
//   D2_i = (p - 1) (D1_{i+1} - D1_i) / (t_{i+p+1} - t_{i+2}),
//   Duv_ij = p q (X_{i+1,j+1} - X_{i+1,j} - X_{i,j+1} + X_ij) / ((t_{i+p+1} - t_{i+1}) (s_{j+q+1} - s_{j+1})),
// a zero denominator multiplying a basis function that vanishes. Only the control points of the
// window's span (rows ku-p..ku, columns kv-q..kv) act on it.
NurbsSecondDerivativeBound nurbs_second_derivative_bound(HomogeneousNet net, const Vec2& speed) {
  NurbsSecondDerivativeBound out;
  out.creases_u = creases(net, true);
  out.creases_v = creases(net, false);
  refine_for_bounds(net);
  const int p = net.degree_u, q = net.degree_v;
  const auto& tu = net.knots_u;
  const auto& tv = net.knots_v;
  const auto at = [&](int i, int j) -> const V4& { return net.points[static_cast<size_t>(i) * net.cols + j]; };
  const auto point = [&](int i, int j) -> Vec3 { return at(i, j).head<3>() / at(i, j).w(); };

  double uu = 0, uv = 0, vv = 0;
  std::vector<V4> window;  // X translated by the window's centre, rows ku-p..ku by columns kv-q..kv
  for (int ku = p; ku < net.rows; ++ku) {
    if (!(tu[ku] < tu[ku + 1])) continue;
    for (int kv = q; kv < net.cols; ++kv) {
      if (!(tv[kv] < tv[kv + 1])) continue;
      Box3 box;
      double w_min = at(ku, kv).w();
      for (int i = ku - p; i <= ku; ++i)
        for (int j = kv - q; j <= kv; ++j) {
          box.extend(point(i, j));
          w_min = std::min(w_min, at(i, j).w());
        }
      const Vec3 centre = 0.5 * (box.min + box.max);
      const double r = 0.5 * (box.max - box.min).norm();
      const int rows = p + 1, cols = q + 1;
      window.resize(static_cast<size_t>(rows) * cols);
      for (int a = 0; a < rows; ++a)
        for (int b = 0; b < cols; ++b) {
          const V4& x = at(ku - p + a, kv - q + b);
          window[static_cast<size_t>(a) * cols + b] << x.head<3>() - x.w() * centre, x.w();
        }
      const auto X = [&](int i, int j) -> const V4& {  // by the net's indices
        return window[static_cast<size_t>(i - (ku - p)) * cols + (j - (kv - q))];
      };
      // First differences along u and v, |A_u|-type bounds are not needed (B_u, B_v are the speed
      // bounds), only |w_u| and |w_v|.
      double wu = 0, wv = 0, a_uu = 0, w_uu = 0, a_vv = 0, w_vv = 0, a_uv = 0, w_uv = 0;
      const auto d1u = [&](int i, int j) -> V4 {  // D1 along u at row i (i + 1 <= ku)
        const double span = tu[i + p + 1] - tu[i + 1];
        return span > 0 ? V4(p * (X(i + 1, j) - X(i, j)) / span) : V4::Zero();
      };
      const auto d1v = [&](int i, int j) -> V4 {
        const double span = tv[j + q + 1] - tv[j + 1];
        return span > 0 ? V4(q * (X(i, j + 1) - X(i, j)) / span) : V4::Zero();
      };
      for (int i = ku - p; i < ku; ++i)
        for (int j = kv - q; j <= kv; ++j) wu = std::max(wu, std::abs(d1u(i, j).w()));
      for (int i = ku - p; i <= ku; ++i)
        for (int j = kv - q; j < kv; ++j) wv = std::max(wv, std::abs(d1v(i, j).w()));
      for (int i = ku - p; i + 1 < ku; ++i) {
        const double span = tu[i + p + 1] - tu[i + 2];
        if (!(span > 0)) continue;
        for (int j = kv - q; j <= kv; ++j) {
          const V4 d2 = (p - 1) * (d1u(i + 1, j) - d1u(i, j)) / span;
          a_uu = std::max(a_uu, d2.head<3>().norm());
          w_uu = std::max(w_uu, std::abs(d2.w()));
        }
      }
      for (int i = ku - p; i <= ku; ++i)
        for (int j = kv - q; j + 1 < kv; ++j) {
          const double span = tv[j + q + 1] - tv[j + 2];
          if (!(span > 0)) continue;
          const V4 d2 = (q - 1) * (d1v(i, j + 1) - d1v(i, j)) / span;
          a_vv = std::max(a_vv, d2.head<3>().norm());
          w_vv = std::max(w_vv, std::abs(d2.w()));
        }
      for (int i = ku - p; i < ku; ++i) {
        const double su = tu[i + p + 1] - tu[i + 1];
        if (!(su > 0)) continue;
        for (int j = kv - q; j < kv; ++j) {
          const double sv = tv[j + q + 1] - tv[j + 1];
          if (!(sv > 0)) continue;
          const V4 d = p * q * (X(i + 1, j + 1) - X(i + 1, j) - X(i, j + 1) + X(i, j)) / (su * sv);
          a_uv = std::max(a_uv, d.head<3>().norm());
          w_uv = std::max(w_uv, std::abs(d.w()));
        }
      }
      uu = std::max(uu, (a_uu + 2 * wu * speed.x() + w_uu * r) / w_min);
      vv = std::max(vv, (a_vv + 2 * wv * speed.y() + w_vv * r) / w_min);
      uv = std::max(uv, (a_uv + wu * speed.y() + wv * speed.x() + w_uv * r) / w_min);
    }
  }
  const Vec3 bound = Vec3(uu, uv, vv) * (1 + kRoundingMargin);
  if (bound.allFinite()) out.bound = bound;
  return out;
}

}  // namespace vcrf
