#include "vcrf/bezier_patch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {
namespace {

/// Largest degree accepted in each direction: the basis then fits on the stack of every evaluation.
constexpr int kMaxDegree = 63;
using BasisArray = std::array<double, kMaxDegree + 1>;

/// Bernstein basis of degree n at t by the recurrence B_i^k = (1 - t) B_i^{k-1} + t B_{i-1}^{k-1},
/// evaluated in place from high i to low so that B_{i-1}^{k-1} is still the old value.
void raise_degree(BasisArray& b, int from, int to, double t) {
  for (int k = from + 1; k <= to; ++k) {
    b[k] = t * b[k - 1];
    for (int i = k - 1; i > 0; --i) b[i] = (1 - t) * b[i] + t * b[i - 1];
    b[0] = (1 - t) * b[0];
  }
}

void bernstein(int n, double t, BasisArray& b) {
  b[0] = 1;
  raise_degree(b, 0, n, t);
}

/// Basis with first and second derivatives:
///   B_i^n'  = n (B_{i-1}^{n-1} - B_i^{n-1}),
///   B_i^n'' = n (n - 1) (B_{i-2}^{n-2} - 2 B_{i-1}^{n-2} + B_i^{n-2}).
void bernstein_jet(int n, double t, BasisArray& b, BasisArray& d1, BasisArray& d2) {
  BasisArray low{};  // degree n - 2, then n - 1
  low[0] = 1;
  auto at = [&](int i, int k) { return (i >= 0 && i <= k) ? low[i] : 0.0; };
  d2.fill(0);
  d1.fill(0);
  if (n >= 2) {
    raise_degree(low, 0, n - 2, t);
    for (int i = 0; i <= n; ++i) d2[i] = n * (n - 1) * (at(i - 2, n - 2) - 2 * at(i - 1, n - 2) + at(i, n - 2));
    raise_degree(low, n - 2, n - 1, t);
  }
  if (n >= 1) {
    for (int i = 0; i <= n; ++i) d1[i] = n * (at(i - 1, n - 1) - at(i, n - 1));
  }
  b = low;
  raise_degree(b, n - 1, n, t);
}

}  // namespace

BezierPatch::BezierPatch(std::vector<std::vector<Vec3>> net) {
  if (net.size() < 2) throw InputError("Bézier control net needs at least 2 rows, got " + std::to_string(net.size()));
  rows_ = static_cast<int>(net.size());
  cols_ = static_cast<int>(net[0].size());
  if (rows_ > kMaxDegree + 1 || cols_ > kMaxDegree + 1)
    throw InputError("Bézier control net is " + std::to_string(rows_) + " x " + std::to_string(cols_) +
                     ": degrees above " + std::to_string(kMaxDegree) + " are not supported");
  if (cols_ < 2) throw InputError("Bézier control net needs at least 2 columns, got " + std::to_string(cols_));
  net_.reserve(static_cast<size_t>(rows_) * cols_);
  for (int i = 0; i < rows_; ++i) {
    if (static_cast<int>(net[i].size()) != cols_) {
      std::ostringstream msg;
      msg << "Bézier control net is not rectangular: row " << i << " has " << net[i].size()
          << " points, row 0 has " << cols_;
      throw InputError(msg.str());
    }
    for (int j = 0; j < cols_; ++j) {
      if (!net[i][j].allFinite()) {
        std::ostringstream msg;
        msg << "Bézier control point P[" << i << "][" << j << "] is not finite (NaN or infinity)";
        throw InputError(msg.str());
      }
      net_.push_back(net[i][j]);
    }
  }
}

Vec3 BezierPatch::point(double u, double v) const {
  if (rows_ == 4 && cols_ == 4) {
    // Bicubic (the paper's surfaces, and the hot loop's usual case): the cubic basis written out,
    // B = ((1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3).
    const auto cubic = [](double t, double b[4]) {
      const double s = 1 - t;
      b[0] = s * s * s, b[1] = 3 * t * s * s, b[2] = 3 * t * t * s, b[3] = t * t * t;
    };
    double bu[4], bv[4];
    cubic(u, bu);
    cubic(v, bv);
    Vec3 p = Vec3::Zero();
    for (int a = 0; a < 4; ++a) {
      const Vec3* row = &net_[4 * a];
      p += bu[a] * (bv[0] * row[0] + bv[1] * row[1] + bv[2] * row[2] + bv[3] * row[3]);
    }
    return p;
  }
  BasisArray bu, bv;
  bernstein(rows_ - 1, u, bu);
  bernstein(cols_ - 1, v, bv);
  Vec3 p = Vec3::Zero();
  for (int a = 0; a < rows_; ++a) {
    Vec3 row = Vec3::Zero();
    for (int b = 0; b < cols_; ++b) row += bv[b] * net_[a * cols_ + b];
    p += bu[a] * row;
  }
  return p;
}

BezierPatch::Jet BezierPatch::jet(double u, double v) const {
  BasisArray bu, du, ddu, bv, dv, ddv;
  bernstein_jet(rows_ - 1, u, bu, du, ddu);
  bernstein_jet(cols_ - 1, v, bv, dv, ddv);
  Jet j{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int a = 0; a < rows_; ++a) {
    Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero(), c2 = Vec3::Zero();
    for (int b = 0; b < cols_; ++b) {
      const Vec3& p = net_[a * cols_ + b];
      c0 += bv[b] * p;
      c1 += dv[b] * p;
      c2 += ddv[b] * p;
    }
    j.p += bu[a] * c0;
    j.su += du[a] * c0;
    j.sv += bu[a] * c1;
    j.suu += ddu[a] * c0;
    j.suv += du[a] * c1;
    j.svv += bu[a] * c2;
  }
  return j;
}

Vec2 BezierPatch::speed_bound() const {
  double along_u = 0, along_v = 0;
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) {
      if (i + 1 < rows_) along_u = std::max(along_u, (control_point(i + 1, j) - control_point(i, j)).norm());
      if (j + 1 < cols_) along_v = std::max(along_v, (control_point(i, j + 1) - control_point(i, j)).norm());
    }
  return Vec2(degree_u() * along_u, degree_v() * along_v);
}

std::optional<Vec3> BezierPatch::second_derivative_bound() const {
  double uu = 0, uv = 0, vv = 0;
  const auto& P = [&](int i, int j) -> const Vec3& { return control_point(i, j); };
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) {
      if (i + 2 < rows_) uu = std::max(uu, (P(i + 2, j) - 2 * P(i + 1, j) + P(i, j)).norm());
      if (j + 2 < cols_) vv = std::max(vv, (P(i, j + 2) - 2 * P(i, j + 1) + P(i, j)).norm());
      if (i + 1 < rows_ && j + 1 < cols_) uv = std::max(uv, (P(i + 1, j + 1) - P(i + 1, j) - P(i, j + 1) + P(i, j)).norm());
    }
  const double m = degree_u(), n = degree_v();
  return Vec3(m * (m - 1) * uu, m * n * uv, n * (n - 1) * vv);
}

Vec2 BezierPatch::iso_length_bound() const {
  const auto longest = [&](bool along_u) {
    const int outer = along_u ? cols_ : rows_, inner = along_u ? rows_ : cols_;
    double best = 0;
    for (int k = 0; k < outer; ++k) {
      double len = 0;
      for (int m = 1; m < inner; ++m)
        len += along_u ? (control_point(m, k) - control_point(m - 1, k)).norm()
                       : (control_point(k, m) - control_point(k, m - 1)).norm();
      best = std::max(best, len);
    }
    return best;
  };
  return Vec2(longest(true), longest(false));
}

Vec3 BezierPatch::normal(double u, double v) const {
  const Jet j = jet(u, v);
  Vec3 n = j.su.cross(j.sv);
  const double len = n.norm();
  if (!(len > 0)) return Vec3(0, 0, 1);
  n /= len;
  return n.z() < 0 ? Vec3(-n) : n;
}

Box3 BezierPatch::control_box() const {
  Box3 box;
  for (const Vec3& p : net_) box.extend(p);
  return box;
}

BezierPatch paper_surface(std::string_view name) {
  // Table 1 of the paper: z_ij in mm, i the row (x = 50 i), j the column (y = 50 j).
  using Table = std::array<std::array<double, 4>, 4>;
  static constexpr Table convex{{{80, 90, 90, 80}, {90, 105, 105, 90}, {90, 105, 105, 90}, {80, 90, 90, 80}}};
  static constexpr Table concave{{{80, 70, 70, 80}, {70, 55, 55, 70}, {70, 55, 55, 70}, {80, 70, 70, 80}}};
  static constexpr Table saddle{{{80, 65, 90, 85}, {80, 85, 90, 95}, {100, 105, 95, 100}, {90, 100, 100, 85}}};
  const Table* z = nullptr;
  if (name == "convex") z = &convex;
  else if (name == "concave") z = &concave;
  else if (name == "saddle") z = &saddle;
  else throw InputError("unknown built-in surface '" + std::string(name) + "' (known: convex, concave, saddle)");
  std::vector<std::vector<Vec3>> net(4, std::vector<Vec3>(4));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) net[i][j] = Vec3(50.0 * i, 50.0 * j, (*z)[i][j]);
  return BezierPatch(std::move(net));
}

const std::vector<std::string_view>& paper_surface_names() {
  static const std::vector<std::string_view> names{"convex", "concave", "saddle"};
  return names;
}

}  // namespace vcrf
