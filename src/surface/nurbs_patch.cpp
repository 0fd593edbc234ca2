// Tensor-product B-spline and NURBS patches (derivation in docs/nurbs.md).
#include "vcrf/nurbs_patch.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "surface/bspline_basis.h"
#include "surface/nurbs_second_derivative_bound.h"
#include "surface/nurbs_speed_bound.h"
#include "vcrf/error.h"
#include "vcrf/input_limits.h"

namespace vcrf {
namespace {

/// Largest accepted |knot|: far beyond any parametrisation, and far from where differences of knots
/// (the denominators of the basis) overflow.
constexpr double kMaxKnotMagnitude = 1e12;

/// Largest accepted w_max / w_min. The net is stored with weights scaled to a maximum of 1, so the
/// smallest is at least 1e-12 and the denominator of S = A / w stays a normal number; CAD weights are
/// of order 1 (a circle's sqrt(2)/2).
constexpr double kMaxWeightRatio = 1e12;

std::string str(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string at(const char* name, size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }
std::string at(const char* name, size_t i, size_t j) { return at(name, i) + "[" + std::to_string(j) + "]"; }

/// Checks one knot vector against its degree and the number of control points along it; returns the
/// first and last non-empty spans of the domain [t_p, t_n].
struct SpanRange {
  int first = 0, last = 0;
};

SpanRange check_knots(const std::vector<double>& t, int p, int n, const char* name, const char* direction,
                      const std::string& prefix) {
  const auto fail = [&](const std::string& m) { throw InputError(prefix + m); };
  const size_t wanted = static_cast<size_t>(n) + p + 1;
  if (t.size() != wanted)
    fail(std::string(name) + " has " + std::to_string(t.size()) + " knots; " + std::to_string(n) +
         " control points along " + direction + " of degree " + std::to_string(p) + " need " + std::to_string(n) +
         " + " + std::to_string(p) + " + 1 = " + std::to_string(wanted));
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) fail(at(name, i) + " is not finite");
    if (std::abs(t[i]) > kMaxKnotMagnitude) fail(at(name, i) + " = " + str(t[i]) + " is beyond +-1e12");
    if (i > 0 && t[i] < t[i - 1])
      fail(at(name, i) + " is smaller than " + at(name, i - 1) + " (" + str(t[i]) + " < " + str(t[i - 1]) +
           "): knots must not decrease");
  }
  const double lo = t[p], hi = t[n];
  if (!(lo < hi))
    fail("the parameter domain " + at(name, p) + " .. " + at(name, n) + " along " + direction + " is empty (both " +
         str(lo) + ")");
  for (size_t i = 0; i < t.size();) {
    size_t end = i;
    while (end < t.size() && t[end] == t[i]) ++end;
    const int multiplicity = static_cast<int>(end - i);
    if (multiplicity > p + 1)
      fail(std::string(name) + ": the knot " + str(t[i]) + " appears " + std::to_string(multiplicity) +
           " times; a degree-" + std::to_string(p) + " direction allows at most degree + 1 = " + std::to_string(p + 1));
    if (multiplicity == p + 1 && lo < t[i] && t[i] < hi)
      fail(std::string(name) + ": the knot " + str(t[i]) + " appears " + std::to_string(multiplicity) +
           " times inside the domain; a degree-" + std::to_string(p) + " direction allows at most " +
           std::to_string(p) + " there (degree + 1 breaks the surface apart: split it into two patches)");
    i = end;
  }
  SpanRange spans;
  spans.first = p;
  while (!(t[spans.first] < t[spans.first + 1])) ++spans.first;
  spans.last = n - 1;
  while (!(t[spans.last] < t[spans.last + 1])) --spans.last;
  return spans;
}

}  // namespace

NurbsPatch::NurbsPatch(NurbsData data, const std::string& origin) : data_(std::move(data)) {
  const std::string prefix = origin.empty() ? "" : origin + ": ";
  const auto fail = [&](const std::string& m) { throw InputError(prefix + m); };
  const int p = data_.degree_u, q = data_.degree_v;
  if (p < 1) fail("degree_u (degree[0]) is " + std::to_string(p) + ": degrees must be at least 1");
  if (q < 1) fail("degree_v (degree[1]) is " + std::to_string(q) + ": degrees must be at least 1");
  if (p > kMaxBsplineDegree || q > kMaxBsplineDegree)
    fail("degrees " + std::to_string(p) + " x " + std::to_string(q) + " are not supported: at most " +
         std::to_string(kMaxBsplineDegree) + " in each direction");

  const auto& net = data_.control_points;
  if (net.empty() || net[0].empty()) fail("control_points is empty");
  rows_ = static_cast<int>(net.size());
  cols_ = static_cast<int>(net[0].size());
  for (size_t i = 0; i < net.size(); ++i) {
    if (net[i].size() != net[0].size())
      fail("control_points is not rectangular: row " + std::to_string(i) + " has " + std::to_string(net[i].size()) +
           " points, row 0 has " + std::to_string(cols_));
    for (size_t j = 0; j < net[i].size(); ++j) {
      if (!net[i][j].allFinite()) fail(at("control_points", i, j) + " is not finite (NaN or infinity)");
      if (net[i][j].cwiseAbs().maxCoeff() > kMaxCoordinateMm)
        fail(at("control_points", i, j) +
             " is too far out: coordinates must lie within +-1e9 mm (their squares and products must not overflow)");
    }
  }
  if (p >= rows_)
    fail("degree_u " + std::to_string(p) + " needs at least " + std::to_string(p + 1) +
         " control points along u; control_points has " + std::to_string(rows_) + " rows");
  if (q >= cols_)
    fail("degree_v " + std::to_string(q) + " needs at least " + std::to_string(q + 1) +
         " control points along v; control_points has " + std::to_string(cols_) + " columns");

  const SpanRange su = check_knots(data_.knots_u, p, rows_, "knots_u", "u", prefix);
  const SpanRange sv = check_knots(data_.knots_v, q, cols_, "knots_v", "v", prefix);
  first_span_u_ = su.first, last_span_u_ = su.last;
  first_span_v_ = sv.first, last_span_v_ = sv.last;

  const auto& weights = data_.weights;
  double w_min = 1, w_max = 1;
  if (!weights.empty()) {
    if (weights.size() != net.size())
      fail("weights has " + std::to_string(weights.size()) + " rows; control_points has " + std::to_string(rows_));
    w_min = w_max = weights[0].empty() ? 1.0 : weights[0][0];
    for (size_t i = 0; i < weights.size(); ++i) {
      if (weights[i].size() != net[i].size())
        fail(at("weights", i) + " has " + std::to_string(weights[i].size()) + " entries; " + at("control_points", i) +
             " has " + std::to_string(cols_));
      for (size_t j = 0; j < weights[i].size(); ++j) {
        const double w = weights[i][j];
        if (!std::isfinite(w)) fail(at("weights", i, j) + " is not finite");
        if (!(w > 0)) fail(at("weights", i, j) + " is " + str(w) + ": weights must be positive");
        w_min = std::min(w_min, w);
        w_max = std::max(w_max, w);
      }
    }
    if (w_max > kMaxWeightRatio * w_min)
      fail("the weights range from " + str(w_min) + " to " + str(w_max) + ": their ratio must stay below 1e12");
  }
  rational_ = w_min != w_max;

  // The basis triangle's reciprocal knot differences, span by span (zeros for the empty spans, which
  // find_span never returns).
  const auto reciprocals = [](const std::vector<double>& t, int deg, int n, std::vector<double>& out) {
    const int count = span_reciprocal_count(deg);
    out.assign(static_cast<size_t>(n) * count, 0.0);
    for (int k = deg; k < n; ++k)
      if (t[k] < t[k + 1]) span_reciprocals(t.data(), deg, k, &out[static_cast<size_t>(k) * count]);
  };
  reciprocals(data_.knots_u, p, rows_, reciprocals_u_);
  reciprocals(data_.knots_v, q, cols_, reciprocals_v_);

  homogeneous_.reserve(static_cast<size_t>(rows_) * cols_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) {
      const double w = weights.empty() ? 1.0 : weights[i][j] / w_max;
      const Vec3& pt = net[i][j];
      homogeneous_.emplace_back(w * pt.x(), w * pt.y(), w * pt.z(), w);
      hull_box_.extend(pt);
    }

  // Speed bounds, proved (src/surface/nurbs_speed_bound.h, docs/nurbs.md).
  HomogeneousNet bound_net;
  bound_net.degree_u = p, bound_net.degree_v = q;
  bound_net.rows = rows_, bound_net.cols = cols_;
  bound_net.knots_u = data_.knots_u, bound_net.knots_v = data_.knots_v;
  bound_net.points = homogeneous_;
  speed_bound_ = nurbs_speed_bound(bound_net, rational_);
  if (!speed_bound_.allFinite())
    fail("the patch's derivatives are too large to bound (knot spans too short for the size of its control net)");
  NurbsSecondDerivativeBound second = nurbs_second_derivative_bound(std::move(bound_net), speed_bound_);
  second_derivative_bound_ = second.bound;
  creases_u_ = std::move(second.creases_u);
  creases_v_ = std::move(second.creases_v);
}

Vec2 NurbsPatch::param_lo() const {
  return Vec2(data_.knots_u[data_.degree_u], data_.knots_v[data_.degree_v]);
}

Vec2 NurbsPatch::param_hi() const { return Vec2(data_.knots_u[rows_], data_.knots_v[cols_]); }

Vec3 NurbsPatch::point(const Vec2& uv) const {
  const int p = data_.degree_u, q = data_.degree_v;
  const double* tu = data_.knots_u.data();
  const double* tv = data_.knots_v.data();
  const int ku = find_span(tu, p, rows_, first_span_u_, last_span_u_, uv.x());
  const int kv = find_span(tv, q, cols_, first_span_v_, last_span_v_, uv.y());
  SpanBasis nu, nv;
  basis_functions(tu, p, ku, uv.x(), &reciprocals_u_[static_cast<size_t>(ku) * span_reciprocal_count(p)], nu);
  basis_functions(tv, q, kv, uv.y(), &reciprocals_v_[static_cast<size_t>(kv) * span_reciprocal_count(q)], nv);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (int r = 0; r <= p; ++r) {
    const Eigen::Vector4d* row = &homogeneous_[static_cast<size_t>(ku - p + r) * cols_ + (kv - q)];
    Eigen::Vector4d along_v = Eigen::Vector4d::Zero();
    for (int s = 0; s <= q; ++s) along_v += nv[s] * row[s];
    sum += nu[r] * along_v;
  }
  return sum.head<3>() / sum.w();
}

SurfaceJet NurbsPatch::jet(const Vec2& uv) const {
  const int p = data_.degree_u, q = data_.degree_v;
  const double* tu = data_.knots_u.data();
  const double* tv = data_.knots_v.data();
  const int ku = find_span(tu, p, rows_, first_span_u_, last_span_u_, uv.x());
  const int kv = find_span(tv, q, cols_, first_span_v_, last_span_v_, uv.y());
  SpanBasisDerivatives nu, nv;
  basis_function_derivatives(tu, p, ku, uv.x(), nu);
  basis_function_derivatives(tv, q, kv, uv.y(), nv);
  // Homogeneous sums A = (sum w P N N, sum w N N) and their derivatives: a[k][l] = d^{k+l} / du^k dv^l.
  using V4 = Eigen::Vector4d;
  V4 a00 = V4::Zero(), a10 = V4::Zero(), a01 = V4::Zero(), a20 = V4::Zero(), a11 = V4::Zero(), a02 = V4::Zero();
  for (int r = 0; r <= p; ++r) {
    const V4* row = &homogeneous_[static_cast<size_t>(ku - p + r) * cols_ + (kv - q)];
    V4 c0 = V4::Zero(), c1 = V4::Zero(), c2 = V4::Zero();
    for (int s = 0; s <= q; ++s) {
      c0 += nv[0][s] * row[s];
      c1 += nv[1][s] * row[s];
      c2 += nv[2][s] * row[s];
    }
    a00 += nu[0][r] * c0;
    a10 += nu[1][r] * c0;
    a20 += nu[2][r] * c0;
    a01 += nu[0][r] * c1;
    a11 += nu[1][r] * c1;
    a02 += nu[0][r] * c2;
  }
  // The quotient rule for S = A / w (A the first three components, w the fourth).
  SurfaceJet j;
  const double w = a00.w();
  j.p = a00.head<3>() / w;
  j.su = (a10.head<3>() - a10.w() * j.p) / w;
  j.sv = (a01.head<3>() - a01.w() * j.p) / w;
  j.suu = (a20.head<3>() - 2 * a10.w() * j.su - a20.w() * j.p) / w;
  j.suv = (a11.head<3>() - a10.w() * j.sv - a01.w() * j.su - a11.w() * j.p) / w;
  j.svv = (a02.head<3>() - 2 * a01.w() * j.sv - a02.w() * j.p) / w;
  return j;
}

Vec2 NurbsPatch::speed_bound() const { return speed_bound_; }

std::optional<Vec3> NurbsPatch::second_derivative_bound() const { return second_derivative_bound_; }

bool NurbsPatch::creased_within(const Vec2& lo, const Vec2& hi) const {
  const auto inside = [](const std::vector<double>& creases, double a, double b) {
    return std::any_of(creases.begin(), creases.end(), [&](double x) { return a < x && x < b; });
  };
  return inside(creases_u_, lo.x(), hi.x()) || inside(creases_v_, lo.y(), hi.y());
}

Box3 NurbsPatch::hull_box() const { return hull_box_; }

}  // namespace vcrf
