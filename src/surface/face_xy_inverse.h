// A face read over the XY plane: the parameter whose point lies above (x, y).
#pragma once

#include <optional>
#include <vector>

#include "vcrf/face.h"
#include "vcrf/geometry.h"
#include "vcrf/part.h"

namespace vcrf {

/// Newton's method on the 2 x 2 Jacobian [x_u x_v; y_u y_v] from `start`, clamped to the face's
/// parameter rectangle; the answer when its XY is within kXYInverseTolerance of the query.
[[nodiscard]] std::optional<Vec2> invert_xy_from(const Face& face, double x, double y, Vec2 start);

/// XY residual (mm) at which x(u, v), y(u, v) counts as inverted.
inline constexpr double kXYInverseTolerance = 1e-9;

/// invert_xy_from started at the nearest point of a coarse (u, v) grid of the face (the one it was
/// built from: it keeps no reference, so its owner may move); the answer kept only inside the face's
/// trim. A face that folds over itself in XY gives one of its sheets. Immutable, so thread-safe.
class FaceXYInverse {
 public:
  explicit FaceXYInverse(const PartFace& face);
  /// None at once outside the face's hull box (widened by the inversion's tolerance).
  [[nodiscard]] std::optional<Vec2> param_at(const PartFace& face, double x, double y) const;
  /// Whether (x, y) lies over the face's hull box widened by the inversion's tolerance: where else
  /// the face holds no point.
  [[nodiscard]] bool reaches(double x, double y) const {
    return x >= hull_.min.x() && x <= hull_.max.x() && y >= hull_.min.y() && y <= hull_.max.y();
  }
  [[nodiscard]] const Box3& bounds() const { return bounds_; }  ///< of the coarse grid's points

 private:
  Box3 hull_;
  Box3 bounds_;
  std::vector<Vec3> coarse_;
  std::vector<Vec2> coarse_uv_;
};

}  // namespace vcrf
