// A part of parametric faces as the planner's surface: each face sampled on its own parameter grid
// (inside its trim), the samples of all faces in one set, refinement in each face's (u, v).
#pragma once

#include <memory>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/part.h"
#include "vcrf/part_surface.h"

namespace vcrf {

class FaceXYInverse;

class PatchSurface final : public PartSurface {
 public:
  /// Samples every face on a (u, v) grid whose spacing on the surface is about `spacing_mm`, keeps the
  /// grid points inside the face's trim and adds points along the trimming loops at that spacing.
  /// @throw InputError if the spacing is not a positive finite number, there are no faces, a face is
  /// degenerate or the samples would be too many.
  PatchSurface(std::vector<PartFace> faces, double spacing_mm);
  /// One Bézier patch.
  PatchSurface(BezierPatch patch, double spacing_mm);
  ~PatchSurface() override;
  PatchSurface(PatchSurface&&) noexcept;

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }
  [[nodiscard]] int face_count() const override { return static_cast<int>(faces_.size()); }
  [[nodiscard]] ParamDomain domain(int face) const override { return domains_[face]; }
  /// The highest face point above (x, y) (the upper envelope of the faces), each face inverted by
  /// Newton's method on x(u, v), y(u, v) (a face folding over itself in XY gives one of its sheets).
  [[nodiscard]] std::optional<double> height_at(const Vec2& xy) const override;
  [[nodiscard]] Vec3 point(int face, const Vec2& param) const override { return faces_[face].surface->point(param); }
  [[nodiscard]] bool admits(int face, const Vec2& param) const override;
  [[nodiscard]] bool on_edge(int face, const Vec2& param) const override;
  [[nodiscard]] std::optional<LocalShape> local_shape(int face, const Vec2& param) const override;
  [[nodiscard]] std::optional<SurfacePoint> across_edge(const SurfacePoint& at) const override;

  [[nodiscard]] const std::vector<PartFace>& faces() const { return faces_; }

 private:
  /// Where another face continues face `face` at its edge point `p`: that face and its parameter.
  [[nodiscard]] std::optional<std::pair<int, Vec2>> continuation(int face, const Vec3& p) const;
  [[nodiscard]] bool on_face_edge(int face, const Vec2& param) const;
  [[nodiscard]] std::optional<LocalShape> own_shape(int face, const Vec2& param) const;
  void sample_face(int face, double spacing_mm);

  std::vector<PartFace> faces_;
  std::vector<std::unique_ptr<FaceXYInverse>> xy_inverses_;
  std::vector<ParamDomain> domains_;
  SampleSet samples_;
  Box3 bounds_;
};

}  // namespace vcrf
