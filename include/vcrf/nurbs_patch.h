// Tensor-product B-spline and NURBS patches of any degrees: points, first and second derivatives.
#pragma once

#include <string>
#include <vector>

#include "vcrf/face.h"

namespace vcrf {

/// What defines a NURBS patch, as the surface JSON ("type": "nurbs") and CAD import give it.
/// control_points[i][j] runs along u with i (n_u = knots_u.size() - degree_u - 1 rows) and along v
/// with j; weights has the same shape or is empty (a B-spline: all weights 1).
struct NurbsData {
  int degree_u = 0, degree_v = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<std::vector<Vec3>> control_points;
  std::vector<std::vector<double>> weights;
};

/// S(u, v) = sum_ij w_ij P_ij N_i,p(u) N_j,q(v) / sum_ij w_ij N_i,p(u) N_j,q(v) over
/// [knots_u[p], knots_u[n_u]] x [knots_v[q], knots_v[n_v]]; knot vectors clamped, unclamped or with
/// repeated interior knots.
class NurbsPatch final : public Face {
 public:
  /// @throw InputError naming the problem (prefixed by `origin` when given): decreasing knots, knot
  /// counts that do not match degree and net, non-positive or non-finite weights, degrees below 1 or
  /// beyond the net (or above 15), an empty or ragged net, an empty parameter domain, a knot repeated
  /// more than the degree inside the domain (the surface would break apart there) or more than
  /// degree + 1 anywhere, non-finite values, coordinates beyond kMaxCoordinateMm, weights whose ratio
  /// exceeds 1e12.
  explicit NurbsPatch(NurbsData data, const std::string& origin = "");

  [[nodiscard]] const NurbsData& data() const { return data_; }
  /// Weights given and not all equal (equal weights give the polynomial B-spline: kind() "bspline").
  [[nodiscard]] bool rational() const { return rational_; }

  [[nodiscard]] Vec2 param_lo() const override;
  [[nodiscard]] Vec2 param_hi() const override;
  [[nodiscard]] Vec3 point(const Vec2& uv) const override;
  [[nodiscard]] SurfaceJet jet(const Vec2& uv) const override;
  [[nodiscard]] Vec2 speed_bound() const override;
  /// Proved span by span (docs/nurbs.md, "Second-derivative bounds"); nothing across a crease.
  [[nodiscard]] std::optional<Vec3> second_derivative_bound() const override;
  /// A crease: an interior knot of multiplicity the degree (or more) whose two sides' derivatives differ.
  [[nodiscard]] bool creased_within(const Vec2& lo, const Vec2& hi) const override;
  [[nodiscard]] Box3 hull_box() const override;
  [[nodiscard]] std::string_view kind() const override { return rational_ ? "nurbs" : "bspline"; }

 private:
  NurbsData data_;
  bool rational_ = false;
  int rows_ = 0, cols_ = 0;                      // n_u, n_v
  int first_span_u_ = 0, last_span_u_ = 0;       // the first and last non-empty knot spans
  int first_span_v_ = 0, last_span_v_ = 0;
  std::vector<Eigen::Vector4d> homogeneous_;     // (w P, w) row-major, weights scaled to a maximum of 1
  std::vector<double> reciprocals_u_, reciprocals_v_;  // per span, the basis triangle's 1 / (knot differences)
  Vec2 speed_bound_;
  std::optional<Vec3> second_derivative_bound_;
  std::vector<double> creases_u_, creases_v_;  // knots where S_u or S_v may jump
  Box3 hull_box_;
};

}  // namespace vcrf
