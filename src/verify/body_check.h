// The verifier's check of the tool's body, shank and holder (vcrf/tool_body.h) against the part, with
// its own points of the part and its own cylinder-point test (nothing of the planner's).
//
// Test. A point X at a pose (tip T, unit axis a): h = (X - T) . a, rho = |X - T - h a|; its depth in a
// cylinder (radius r, heights [z0, z1]) is min(r - rho, h - z0, z1 - h), > 0 inside. A row or a move
// collides when some point lies deeper than the tolerance in some cylinder.
//
// Which points. Only those below the part's top Z count, so at a tilt t (cos t = a_z > 0) only a
// cylinder's heights h <= (Z - T_z + r sin t) / cos t, whose points lie within h sin t + r of the tip
// horizontally. Moves: sub-steps s_k with no cylinder point moving more than the sample spacing between
// them (|dT| + R phi, R the farthest relevant cylinder point from the tip, phi the axis turn), each
// pose tested like a row. Depth is 1-Lipschitz in the pose's movement, so a collision missed between
// sub-steps is at most one spacing deep beyond the tolerance (docs/cutters.md, "Limitations").
#pragma once

#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/toolpath.h"
#include "vcrf/tool_body.h"
#include "vcrf/triangle_mesh.h"
#include "vcrf/verifier.h"

namespace vcrf::verify {

/// Points of the part, bucketed on x, y.
class BodyPoints {
 public:
  /// @throw InputError if there are no points.
  BodyPoints(std::vector<Vec3> points, double spacing_mm);

  template <class Visit>
  void for_each_within(const Vec2& xy, double radius, Visit&& visit) const {
    const int x0 = column(xy.x() - radius), x1 = column(xy.x() + radius);
    const int y0 = row(xy.y() - radius), y1 = row(xy.y() + radius);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (int k = start_[cy * columns_ + cx]; k < start_[cy * columns_ + cx + 1]; ++k) visit(points_[k]);
  }
  [[nodiscard]] double top_z() const { return top_z_; }
  [[nodiscard]] double spacing_mm() const { return spacing_; }

 private:
  [[nodiscard]] int column(double x) const { return clamp((x - lo_.x()) / size_, columns_); }
  [[nodiscard]] int row(double y) const { return clamp((y - lo_.y()) / size_, rows_); }
  static int clamp(double f, int n) { return !(f > 0) ? 0 : f >= n ? n - 1 : static_cast<int>(f); }

  std::vector<Vec3> points_;
  std::vector<int> start_;
  Vec2 lo_{0, 0};
  double size_ = 1, spacing_ = 1, top_z_ = 0;
  int columns_ = 1, rows_ = 1;
};

/// Points on every triangle of `mesh`, on a barycentric grid whose steps are at most `spacing_mm`.
/// @throw InputError when they would exceed the verifier's limit.
[[nodiscard]] std::vector<Vec3> mesh_body_points(const TriangleMesh& mesh, double spacing_mm);

/// Checks every row of `path` and, with options.check_motion, every checked move's sub-steps against
/// options.body; appends the collisions to report.body_collisions and fails the report if any.
void check_tool_body(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options,
                     const BodyPoints& points, VerifyReport& report);

}  // namespace vcrf::verify
