// The design surface as heights z(x, y) over the XY plane, for the simulated machined surface.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "surface/face_xy_inverse.h"
#include "vcrf/part.h"
#include "vcrf/geometry.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf::simulate {

/// Height of the design surface above (x, y); NaN where the surface is not over the point.
class DesignHeight {
 public:
  virtual ~DesignHeight() = default;
  [[nodiscard]] virtual double height(double x, double y) = 0;
  [[nodiscard]] virtual Box3 bounds() const = 0;
};

/// A part of faces read as a height field: the upper envelope of its faces, max over the faces whose
/// parameters reach (x, y) inside their trim of z(u, v). Per face, (u, v) with x(u, v) = x, y(u, v) = y
/// is found by Newton's method (surface/face_xy_inverse.h), from that face's previous answer (grid
/// points come in rows) or else from the nearest point of its coarse (u, v) grid; then z(u, v) is exact.
/// A point outside a face's (widened) hull box in XY is not asked of it. A face that folds over itself in XY
/// gives one of its sheets. Not thread-safe (the warm starts).
class FacesHeight final : public DesignHeight {
 public:
  /// `part` must be a part of faces and outlive this object.
  explicit FacesHeight(const Part& part);
  [[nodiscard]] double height(double x, double y) override;
  /// The union of the faces' coarse grid boxes.
  [[nodiscard]] Box3 bounds() const override { return bounds_; }

 private:
  struct OneFace {
    const PartFace* face;
    FaceXYInverse inverse;
    Vec2 last_uv{0, 0};
    bool last_ok = false;
  };
  std::vector<OneFace> faces_;
  Box3 bounds_;
};

/// A triangle mesh read as a height field: the highest triangle over (x, y), found through XY
/// buckets of the triangles' boxes; barycentric coordinates in XY (points on shared edges belong to
/// both triangles, so nothing falls between them).
class MeshHeight final : public DesignHeight {
 public:
  /// @throw InputError for a mesh without triangles or with an index out of range.
  explicit MeshHeight(const TriangleMesh& mesh);
  [[nodiscard]] double height(double x, double y) override;
  [[nodiscard]] Box3 bounds() const override { return bounds_; }

 private:
  const TriangleMesh& mesh_;
  Box3 bounds_;
  double bucket_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace vcrf::simulate
