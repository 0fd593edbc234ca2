#include "surface/patch_xy_inverse.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {
namespace {

constexpr int kNewtonIterations = 40;
constexpr int kCoarseCells = 32;  // per parameter, for starting points

}  // namespace

std::optional<Vec2> invert_xy_from(const BezierPatch& patch, double x, double y, Vec2 uv) {
  for (int it = 0; it < kNewtonIterations; ++it) {
    const BezierPatch::Jet jet = patch.jet(uv.x(), uv.y());
    const double rx = x - jet.p.x(), ry = y - jet.p.y();
    if (std::hypot(rx, ry) < kXYInverseTolerance) return uv;
    const double det = jet.su.x() * jet.sv.y() - jet.sv.x() * jet.su.y();
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double du = (rx * jet.sv.y() - jet.sv.x() * ry) / det;
    const double dv = (jet.su.x() * ry - rx * jet.su.y()) / det;
    uv = Vec2(std::clamp(uv.x() + du, 0.0, 1.0), std::clamp(uv.y() + dv, 0.0, 1.0));
  }
  const Vec3 p = patch.point(uv.x(), uv.y());
  if (std::hypot(x - p.x(), y - p.y()) < kXYInverseTolerance) return uv;
  return std::nullopt;
}

PatchXYInverse::PatchXYInverse(const BezierPatch& patch) {
  for (int i = 0; i <= kCoarseCells; ++i)
    for (int j = 0; j <= kCoarseCells; ++j) {
      const Vec2 uv(static_cast<double>(i) / kCoarseCells, static_cast<double>(j) / kCoarseCells);
      coarse_uv_.push_back(uv);
      coarse_.push_back(patch.point(uv.x(), uv.y()));
      bounds_.extend(coarse_.back());
    }
}

std::optional<Vec2> PatchXYInverse::param_at(const BezierPatch& patch, double x, double y) const {
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < coarse_.size(); ++k) {
    const double dx = coarse_[k].x() - x, dy = coarse_[k].y() - y;
    const double d = dx * dx + dy * dy;
    if (d < best) best = d, nearest = k;
  }
  return invert_xy_from(patch, x, y, coarse_uv_[nearest]);
}

}  // namespace vcrf
