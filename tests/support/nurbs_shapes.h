// NURBS test shapes and exact transformations: a Bézier patch written as a B-spline, knot insertion,
// de Casteljau subdivision, and the exact rational cylinder and sphere patches.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/nurbs_patch.h"

namespace vcrf::test {

/// The Bézier patch as a B-spline of the same degrees over [0, 1]^2: the Bernstein polynomials are
/// the B-splines of the clamped knot vector [0 (p+1 times), 1 (p+1 times)] (The NURBS Book, 2.3).
inline NurbsData bezier_as_bspline(const BezierPatch& b) {
  NurbsData d;
  d.degree_u = b.degree_u();
  d.degree_v = b.degree_v();
  d.knots_u.assign(d.degree_u + 1, 0.0);
  d.knots_u.resize(2 * (d.degree_u + 1), 1.0);
  d.knots_v.assign(d.degree_v + 1, 0.0);
  d.knots_v.resize(2 * (d.degree_v + 1), 1.0);
  d.control_points.assign(d.degree_u + 1, std::vector<Vec3>(d.degree_v + 1));
  for (int i = 0; i <= d.degree_u; ++i)
    for (int j = 0; j <= d.degree_v; ++j) d.control_points[i][j] = b.control_point(i, j);
  return d;
}

namespace detail {

/// Boehm's knot insertion on one curve of homogeneous points (w P, w) (The NURBS Book A5.1 for one
/// insertion): with t in span k (t_k <= t < t_{k+1}), Q_i = a_i P_i + (1 - a_i) P_{i-1} for
/// k - p + 1 <= i <= k, a_i = (t - t_i) / (t_{i+p} - t_i); Q_i = P_i before, Q_i = P_{i-1} after.
/// The denominators are >= t_{k+1} - t_k > 0. The curve is unchanged (the same polynomial pieces).
inline std::vector<Eigen::Vector4d> insert_into_curve(const std::vector<Eigen::Vector4d>& pts,
                                                      const std::vector<double>& t, int p, int k, double x) {
  const int n = static_cast<int>(pts.size());
  std::vector<Eigen::Vector4d> q(n + 1);
  for (int i = 0; i <= k - p; ++i) q[i] = pts[i];
  for (int i = k - p + 1; i <= k; ++i) {
    const double a = (x - t[i]) / (t[i + p] - t[i]);
    q[i] = a * pts[i] + (1 - a) * pts[i - 1];
  }
  for (int i = k + 1; i <= n; ++i) q[i] = pts[i - 1];
  return q;
}

inline int span_of(const std::vector<double>& t, int p, int n, double x) {
  if (!(t[p] < x && x < t[n])) throw std::invalid_argument("knot insertion outside the domain's interior");
  int k = p;
  while (!(t[k] <= x && x < t[k + 1])) ++k;
  return k;
}

inline Eigen::Vector4d homogeneous(const NurbsData& d, int i, int j) {
  const double w = d.weights.empty() ? 1.0 : d.weights[i][j];
  const Vec3 p = w * d.control_points[i][j];
  return Eigen::Vector4d(p.x(), p.y(), p.z(), w);
}

/// The transposed net (u and v swapped), so that one insertion routine serves both directions.
inline NurbsData transposed(const NurbsData& d) {
  NurbsData t;
  t.degree_u = d.degree_v, t.degree_v = d.degree_u;
  t.knots_u = d.knots_v, t.knots_v = d.knots_u;
  const size_t rows = d.control_points.size(), cols = d.control_points[0].size();
  t.control_points.assign(cols, std::vector<Vec3>(rows));
  if (!d.weights.empty()) t.weights.assign(cols, std::vector<double>(rows));
  for (size_t i = 0; i < rows; ++i)
    for (size_t j = 0; j < cols; ++j) {
      t.control_points[j][i] = d.control_points[i][j];
      if (!d.weights.empty()) t.weights[j][i] = d.weights[i][j];
    }
  return t;
}

}  // namespace detail

/// The same surface with the knot `t` (strictly inside the u-domain) inserted once more into knots_u.
inline NurbsData insert_knot_u(const NurbsData& d, double t) {
  const int p = d.degree_u;
  const int n = static_cast<int>(d.control_points.size());
  const int cols = static_cast<int>(d.control_points[0].size());
  const int k = detail::span_of(d.knots_u, p, n, t);
  NurbsData out = d;
  out.knots_u.insert(out.knots_u.begin() + k + 1, t);
  out.control_points.assign(n + 1, std::vector<Vec3>(cols));
  if (!d.weights.empty()) out.weights.assign(n + 1, std::vector<double>(cols));
  for (int j = 0; j < cols; ++j) {
    std::vector<Eigen::Vector4d> column(n);
    for (int i = 0; i < n; ++i) column[i] = detail::homogeneous(d, i, j);
    const auto q = detail::insert_into_curve(column, d.knots_u, p, k, t);
    for (int i = 0; i <= n; ++i) {
      out.control_points[i][j] = q[i].head<3>() / q[i].w();
      if (!d.weights.empty()) out.weights[i][j] = q[i].w();
    }
  }
  return out;
}

/// The same surface with the knot `t` (strictly inside the v-domain) inserted once more into knots_v.
inline NurbsData insert_knot_v(const NurbsData& d, double t) {
  return detail::transposed(insert_knot_u(detail::transposed(d), t));
}

/// de Casteljau subdivision of the patch at (u, v) into four patches, each reparametrised to [0, 1]^2:
/// in the order [0, u] x [0, v], [0, u] x [v, 1], [u, 1] x [0, v], [u, 1] x [v, 1]. Splitting a
/// Bézier curve at t: the left net is the first point of every level of the de Casteljau triangle,
/// the right net the last point of every level, reversed (Farin, Curves and Surfaces for CAGD, 5.4).
inline std::vector<BezierPatch> split_bezier(const BezierPatch& b, double u, double v) {
  const int m = b.degree_u(), n = b.degree_v();
  const auto split_curve = [](std::vector<Vec3> pts, double t, std::vector<Vec3>& left, std::vector<Vec3>& right) {
    const int deg = static_cast<int>(pts.size()) - 1;
    left.assign(deg + 1, Vec3::Zero());
    right.assign(deg + 1, Vec3::Zero());
    for (int level = 0; level <= deg; ++level) {
      left[level] = pts[0];
      right[deg - level] = pts[deg - level];
      for (int i = 0; i < deg - level; ++i) pts[i] = (1 - t) * pts[i] + t * pts[i + 1];
    }
  };
  // Along u: each column j of the net is a curve in u.
  std::vector<std::vector<Vec3>> low_u(m + 1, std::vector<Vec3>(n + 1)), high_u = low_u;
  for (int j = 0; j <= n; ++j) {
    std::vector<Vec3> column(m + 1), l, r;
    for (int i = 0; i <= m; ++i) column[i] = b.control_point(i, j);
    split_curve(column, u, l, r);
    for (int i = 0; i <= m; ++i) low_u[i][j] = l[i], high_u[i][j] = r[i];
  }
  std::vector<BezierPatch> out;
  for (const auto* half : {&low_u, &high_u}) {
    std::vector<std::vector<Vec3>> low_v(m + 1, std::vector<Vec3>(n + 1)), high_v = low_v;
    for (int i = 0; i <= m; ++i) {
      std::vector<Vec3> l, r;
      split_curve((*half)[i], v, l, r);
      low_v[i] = l, high_v[i] = r;
    }
    out.emplace_back(low_v);
    out.emplace_back(high_v);
  }
  return out;
}

/// A half cylinder of radius r about the y axis, z >= 0, for 0 <= y <= length: along u the upper half
/// circle from (r, 0) over (0, r) to (-r, 0) in the xz plane as two rational quadratic quarter arcs
/// joined at the double knot 1/2 (control points (r,0), (r,r), (0,r), (-r,r), (-r,0), weights 1,
/// sqrt(2)/2, 1, sqrt(2)/2, 1: The NURBS Book 7.3, eq. 7.8 with the 90-degree arc's middle weight
/// cos 45 degrees); along v a straight line of degree 1. Every point lies at distance r from the axis.
inline NurbsData half_cylinder(double r, double length) {
  const double c = std::sqrt(0.5);
  const double xs[5] = {r, r, 0, -r, -r}, zs[5] = {0, r, r, r, 0}, ws[5] = {1, c, 1, c, 1};
  NurbsData d;
  d.degree_u = 2, d.degree_v = 1;
  d.knots_u = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
  d.knots_v = {0, 0, 1, 1};
  for (int i = 0; i < 5; ++i) {
    d.control_points.push_back({Vec3(xs[i], 0, zs[i]), Vec3(xs[i], length, zs[i])});
    d.weights.push_back({ws[i], ws[i]});
  }
  return d;
}

/// The octant x, y, z >= 0 of the sphere of radius r about the origin as a rational biquadratic
/// surface of revolution (The NURBS Book 8.5, eq. 8.27): the meridian quarter circle (r, 0) .. (0, r)
/// in (radius, z), control points (r, 0), (r, r), (0, r) with weights 1, sqrt(2)/2, 1, swept along u
/// by the quarter circle of the same form about z along v; P_ij = (x_i X_j, x_i Y_j, z_i) and
/// w_ij = w_i w_j. The edge u = 1 collapses to the pole (0, 0, r).
inline NurbsData sphere_octant(double r) {
  const double c = std::sqrt(0.5);
  const double rad[3] = {r, r, 0}, zs[3] = {0, r, r}, ws[3] = {1, c, 1};
  const double cx[3] = {1, 1, 0}, cy[3] = {0, 1, 1};
  NurbsData d;
  d.degree_u = 2, d.degree_v = 2;
  d.knots_u = {0, 0, 0, 1, 1, 1};
  d.knots_v = {0, 0, 0, 1, 1, 1};
  d.control_points.assign(3, std::vector<Vec3>(3));
  d.weights.assign(3, std::vector<double>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      d.control_points[i][j] = Vec3(rad[i] * cx[j], rad[i] * cy[j], zs[i]);
      d.weights[i][j] = ws[i] * ws[j];
    }
  return d;
}

}  // namespace vcrf::test
