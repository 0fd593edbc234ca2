// B-spline basis functions and their derivatives on one knot span, after The NURBS Book (Piegl and
// Tiller, 2nd ed.): find_span is A2.1, basis_functions A2.2, basis_function_derivatives A2.3.
// Everything lives in fixed-size stack arrays (degree at most kMaxBsplineDegree): no allocation.
#pragma once

#include <algorithm>
#include <array>

namespace vcrf {

/// The largest degree a B-spline or NURBS patch may have in each direction (the basis of one span
/// then fits in the arrays below, on the stack of every evaluation).
inline constexpr int kMaxBsplineDegree = 15;

/// Values of the p + 1 basis functions that are non-zero on one span: entry r is N_{k-p+r, p}.
using SpanBasis = std::array<double, kMaxBsplineDegree + 1>;

/// The basis and its first and second derivatives: row d holds the d-th derivatives.
using SpanBasisDerivatives = std::array<SpanBasis, 3>;

/// The non-empty span [t_k, t_{k+1}) of the domain [t_p, t_n] that holds `u` (A2.1 by bisection),
/// with `first_span` and `last_span` the first and last non-empty spans of the domain: below the
/// domain the first span, at or above its upper end the last one (so that S(t_n) is the limit from
/// inside), and for a NaN the last one too (the evaluation then yields NaN, never an index out of
/// range).
[[nodiscard]] inline int find_span(const double* t, int p, int n, int first_span, int last_span, double u) {
  if (u < t[first_span + 1]) return first_span;
  if (!(u < t[last_span])) return last_span;
  // t[first_span + 1] <= u < t[last_span]: the first knot above u lies in (first_span + 1, last_span].
  const double* above = std::upper_bound(t + p, t + n + 1, u);
  return static_cast<int>(above - t) - 1;
}

/// A2.2: N_{k-p, p}(u) .. N_{k, p}(u) by the Cox-de Boor triangle, for `u` in span k (or beyond it:
/// the same polynomial piece, extended). The denominators right[r+1] + left[j-r] are
/// t_{k+r+1} - t_{k+1-j+r} >= t_{k+1} - t_k > 0 for a non-empty span.
inline void basis_functions(const double* t, int p, int k, double u, SpanBasis& n) {
  // Written before they are read (left[j], right[j] at step j): no zeroing, which costs as much as the sums.
  std::array<double, kMaxBsplineDegree + 1> left, right;
  n[0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - t[k + 1 - j];
    right[j] = t[k + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
}

/// The reciprocals 1 / (t_{k+r+1} - t_{k+1-j+r}) of basis_functions' denominators on span k, for
/// j = 1..p and r = 0..j-1 at index j (j - 1) / 2 + r: they depend on the knots alone, so a patch
/// computes them once per span.
inline constexpr int span_reciprocal_count(int p) { return p * (p + 1) / 2; }

inline void span_reciprocals(const double* t, int p, int k, double* out) {
  for (int j = 1; j <= p; ++j)
    for (int r = 0; r < j; ++r) out[j * (j - 1) / 2 + r] = 1.0 / (t[k + r + 1] - t[k + 1 - j + r]);
}

/// basis_functions with the span's reciprocals precomputed (no division: a division's latency is
/// most of the triangle's cost).
inline void basis_functions(const double* t, int p, int k, double u, const double* reciprocals, SpanBasis& n) {
  std::array<double, kMaxBsplineDegree + 1> left, right;  // written before they are read
  n[0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - t[k + 1 - j];
    right[j] = t[k + j] - u;
    const double* inverse = reciprocals + j * (j - 1) / 2;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] * inverse[r];
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
}

/// A2.3: the basis of span k and its derivatives up to order min(2, p) (the second derivatives of a
/// degree-1 basis are zero). ders[d][r] = d^d N_{k-p+r, p} / du^d.
inline void basis_function_derivatives(const double* t, int p, int k, double u, SpanBasisDerivatives& ders) {
  constexpr int kN = kMaxBsplineDegree + 1;
  std::array<std::array<double, kN>, kN> ndu;  // upper triangle: basis of degree j; lower: knot differences
  std::array<double, kN> left, right;  // written before they are read
  ndu[0][0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - t[k + 1 - j];
    right[j] = t[k + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  const int order = std::min(2, p);
  for (int d = order + 1; d <= 2; ++d) std::fill(ders[d].begin(), ders[d].begin() + p + 1, 0.0);

  // The derivatives as differences of the lower-degree basis (The NURBS Book eq. 2.10), the
  // coefficients a_{d,j} kept in two alternating rows.
  std::array<std::array<double, kN>, 2> a;
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1;
    for (int d = 1; d <= order; ++d) {
      double sum = 0;
      const int rk = r - d, pk = p - d;
      if (r >= d) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        sum = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? d - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        sum += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][d] = -a[s1][d - 1] / ndu[pk + 1][r];
        sum += a[s2][d] * ndu[r][pk];
      }
      ders[d][r] = sum;
      std::swap(s1, s2);
    }
  }
  double factor = p;  // p! / (p - d)!
  for (int d = 1; d <= order; ++d) {
    for (int j = 0; j <= p; ++j) ders[d][j] *= factor;
    factor *= p - d;
  }
}

}  // namespace vcrf
