// A Bézier patch as a part surface: sampled on a uniform parameter grid, refined in (u, v).
#pragma once

#include <memory>

#include "vcrf/bezier_patch.h"
#include "vcrf/part_surface.h"

namespace vcrf {

class FaceXYInverse;

class PatchSurface final : public PartSurface {
 public:
  /// Samples the patch on a (u, v) grid whose spacing on the surface is about `spacing_mm`.
  /// @throw InputError if the spacing is not a positive finite number or the patch is degenerate.
  PatchSurface(BezierPatch patch, double spacing_mm);
  ~PatchSurface() override;
  PatchSurface(PatchSurface&&) noexcept;

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }
  [[nodiscard]] ParamDomain domain() const override { return domain_; }
  /// The patch's point above (x, y), by Newton's method on x(u, v), y(u, v) (a patch folding over
  /// itself in XY gives one of its sheets).
  [[nodiscard]] std::optional<double> height_at(const Vec2& xy) const override;
  [[nodiscard]] Vec3 point(const Vec2& param) const override { return patch_.point(param.x(), param.y()); }
  [[nodiscard]] std::optional<LocalShape> local_shape(const Vec2& param) const override;

  [[nodiscard]] const BezierPatch& patch() const { return patch_; }

 private:
  BezierPatch patch_;
  std::unique_ptr<FaceXYInverse> xy_inverse_;
  SampleSet samples_;
  Box3 bounds_;
  ParamDomain domain_;
};

}  // namespace vcrf
