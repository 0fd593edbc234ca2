// A Bézier patch as a part surface: sampled on a uniform parameter grid, refined in (u, v).
#pragma once

#include "vcrf/bezier_patch.h"
#include "vcrf/part_surface.h"

namespace vcrf {

class PatchSurface final : public PartSurface {
 public:
  /// Samples the patch on a (u, v) grid whose spacing on the surface is about `spacing_mm`.
  /// @throw InputError if the spacing is not a positive finite number or the patch is degenerate.
  PatchSurface(BezierPatch patch, double spacing_mm);

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }
  [[nodiscard]] ParamDomain domain() const override { return domain_; }
  [[nodiscard]] Vec3 point(const Vec2& param) const override { return patch_.point(param.x(), param.y()); }
  [[nodiscard]] std::optional<LocalShape> local_shape(const Vec2& param) const override;

  [[nodiscard]] const BezierPatch& patch() const { return patch_; }

 private:
  BezierPatch patch_;
  SampleSet samples_;
  Box3 bounds_;
  ParamDomain domain_;
};

}  // namespace vcrf
