// Tensor-product Bézier patch of any degrees: points, first and second derivatives, normals.
#pragma once

#include <string_view>
#include <vector>

#include "vcrf/face.h"
#include "vcrf/geometry.h"

namespace vcrf {

/// S(u, v) = sum_i sum_j P_ij B_i^m(u) B_j^n(v), 0 <= u, v <= 1, with an (m+1) x (n+1) control net.
/// Row i of the net runs along u, column j along v.
class BezierPatch final : public Face {
 public:
  /// Value and derivatives of S at one parameter.
  using Jet = SurfaceJet;

  /// @throw InputError if the net is not rectangular, smaller than 2 x 2, or holds a non-finite value.
  explicit BezierPatch(std::vector<std::vector<Vec3>> net);

  [[nodiscard]] int degree_u() const { return rows_ - 1; }
  [[nodiscard]] int degree_v() const { return cols_ - 1; }
  [[nodiscard]] const Vec3& control_point(int i, int j) const { return net_[i * cols_ + j]; }

  [[nodiscard]] Vec3 point(double u, double v) const;
  [[nodiscard]] Jet jet(double u, double v) const;
  /// Unit normal su x sv, turned so that its z component is not negative (the side the tool comes from).
  [[nodiscard]] Vec3 normal(double u, double v) const;
  /// Box of the control net, which contains the patch (convex hull property).
  [[nodiscard]] Box3 control_box() const;

  // The Face contract, over [0, 1] x [0, 1].
  [[nodiscard]] Vec2 param_lo() const override { return Vec2(0, 0); }
  [[nodiscard]] Vec2 param_hi() const override { return Vec2(1, 1); }
  [[nodiscard]] Vec3 point(const Vec2& uv) const override { return point(uv.x(), uv.y()); }
  [[nodiscard]] SurfaceJet jet(const Vec2& uv) const override { return jet(uv.x(), uv.y()); }
  /// dS/du is a Bézier patch with net m (P_{i+1,j} - P_ij): |S_u| <= m max |P_{i+1,j} - P_ij|.
  [[nodiscard]] Vec2 speed_bound() const override;
  /// The longest control polygon along u and along v (an iso-curve is no longer than its control
  /// polygon, and each of its control points is a convex combination of the net's).
  [[nodiscard]] Vec2 iso_length_bound() const override;
  /// S_uu is a Bézier patch with net m (m - 1) (P_{i+2,j} - 2 P_{i+1,j} + P_ij), S_uv one with net
  /// m n (P_{i+1,j+1} - P_{i+1,j} - P_{i,j+1} + P_ij): each bounded by its largest control point. Zero
  /// along a parameter of degree 1.
  [[nodiscard]] std::optional<Vec3> second_derivative_bound() const override;
  [[nodiscard]] Box3 hull_box() const override { return control_box(); }
  [[nodiscard]] std::string_view kind() const override { return "bezier"; }

 private:
  int rows_ = 0, cols_ = 0;
  std::vector<Vec3> net_;  // row-major, rows_ x cols_
};

/// The paper's Table 1 surfaces, P_ij = (50 i, 50 j, z_ij): "convex", "concave" or "saddle".
/// @throw InputError for any other name.
[[nodiscard]] BezierPatch paper_surface(std::string_view name);

/// Names accepted by paper_surface().
[[nodiscard]] const std::vector<std::string_view>& paper_surface_names();

}  // namespace vcrf
