#include "surface/face_xy_inverse.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {
namespace {

constexpr int kNewtonIterations = 40;
constexpr int kCoarseCells = 32;  // per parameter, for starting points

}  // namespace

std::optional<Vec2> invert_xy_from(const Face& face, double x, double y, Vec2 uv) {
  const Vec2 lo = face.param_lo(), hi = face.param_hi();
  for (int it = 0; it < kNewtonIterations; ++it) {
    const SurfaceJet jet = face.jet(uv);
    const double rx = x - jet.p.x(), ry = y - jet.p.y();
    if (std::hypot(rx, ry) < kXYInverseTolerance) return uv;
    const double det = jet.su.x() * jet.sv.y() - jet.sv.x() * jet.su.y();
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double du = (rx * jet.sv.y() - jet.sv.x() * ry) / det;
    const double dv = (jet.su.x() * ry - rx * jet.su.y()) / det;
    uv = Vec2(std::clamp(uv.x() + du, lo.x(), hi.x()), std::clamp(uv.y() + dv, lo.y(), hi.y()));
  }
  const Vec3 p = face.point(uv);
  if (std::hypot(x - p.x(), y - p.y()) < kXYInverseTolerance) return uv;
  return std::nullopt;
}

FaceXYInverse::FaceXYInverse(const PartFace& face) : hull_(face.surface->hull_box()) {
  const Vec3 pad = Vec3::Constant(10 * kXYInverseTolerance);
  hull_.min -= pad;
  hull_.max += pad;
  const Vec2 lo = face.surface->param_lo(), hi = face.surface->param_hi();
  for (int i = 0; i <= kCoarseCells; ++i)
    for (int j = 0; j <= kCoarseCells; ++j) {
      const Vec2 uv(lo.x() + (hi.x() - lo.x()) * i / kCoarseCells, lo.y() + (hi.y() - lo.y()) * j / kCoarseCells);
      coarse_uv_.push_back(uv);
      coarse_.push_back(face.surface->point(uv));
      bounds_.extend(coarse_.back());
    }
}

std::optional<Vec2> FaceXYInverse::param_at(const PartFace& face, double x, double y) const {
  if (!reaches(x, y)) return std::nullopt;
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < coarse_.size(); ++k) {
    const double dx = coarse_[k].x() - x, dy = coarse_[k].y() - y;
    const double d = dx * dx + dy * dy;
    if (d < best) best = d, nearest = k;
  }
  const std::optional<Vec2> uv = invert_xy_from(*face.surface, x, y, coarse_uv_[nearest]);
  if (uv && !face.contains(*uv)) return std::nullopt;
  return uv;
}

}  // namespace vcrf
