#include "vcrf/patch_surface.h"

#include <algorithm>
#include <cmath>

#include "surface/face_xy_inverse.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

/// Largest number of samples along one parameter direction: keeps a mistyped spacing from eating memory.
constexpr int kMaxSamplesPerDirection = 20001;

/// Length of the control polygon along u (rows) or v (columns), longest over the net: an upper bound
/// on the length of any iso-curve, used to pick the grid density.
double longest_control_polygon(const BezierPatch& patch, bool along_u) {
  const int outer = along_u ? patch.degree_v() + 1 : patch.degree_u() + 1;
  const int inner = along_u ? patch.degree_u() + 1 : patch.degree_v() + 1;
  double longest = 0;
  for (int k = 0; k < outer; ++k) {
    double len = 0;
    for (int m = 1; m < inner; ++m) {
      const Vec3& a = along_u ? patch.control_point(m - 1, k) : patch.control_point(k, m - 1);
      const Vec3& b = along_u ? patch.control_point(m, k) : patch.control_point(k, m);
      len += (b - a).norm();
    }
    longest = std::max(longest, len);
  }
  return longest;
}

}  // namespace

double LocalShape::second_form(const Vec3& w1, const Vec3& w2, const Vec3& up) const {
  // Tangent vector w = S_u du + S_v dv: solve the 2x2 normal equations of the first fundamental form.
  const double e = su.dot(su), f = su.dot(sv), g = sv.dot(sv);
  const double det = e * g - f * f;
  auto coords = [&](const Vec3& w) {
    const double a = su.dot(w), b = sv.dot(w);
    return Vec2((g * a - f * b) / det, (e * b - f * a) / det);
  };
  const Vec2 c1 = coords(w1), c2 = coords(w2);
  const Vec3 n = normal.dot(up) < 0 ? Vec3(-normal) : normal;
  return n.dot(suu) * c1.x() * c2.x() + n.dot(suv) * (c1.x() * c2.y() + c1.y() * c2.x()) + n.dot(svv) * c1.y() * c2.y();
}

PatchSurface::PatchSurface(BezierPatch patch, double spacing_mm) : patch_(std::move(patch)) {
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("sample spacing must be a positive number of mm, got " + std::to_string(spacing_mm));
  const double len_u = longest_control_polygon(patch_, true);
  const double len_v = longest_control_polygon(patch_, false);
  if (!(len_u > 0) || !(len_v > 0)) throw InputError("the Bézier patch is degenerate (all control points coincide along a direction)");
  // Clamped in floating point: a tiny spacing must not overflow the int (undefined behaviour).
  const int nu = static_cast<int>(std::clamp(std::ceil(len_u / spacing_mm) + 1, 3.0, double(kMaxSamplesPerDirection)));
  const int nv = static_cast<int>(std::clamp(std::ceil(len_v / spacing_mm) + 1, 3.0, double(kMaxSamplesPerDirection)));
  if (static_cast<double>(nu) * nv > 4e7)
    throw InputError("sample spacing " + std::to_string(spacing_mm) + " mm would need more than 40 million samples");
  const double du = 1.0 / (nu - 1), dv = 1.0 / (nv - 1);
  samples_.spacing_mm = std::max(len_u / (nu - 1), len_v / (nv - 1));
  samples_.points.reserve(static_cast<size_t>(nu) * nv);
  double scale_u = 0, scale_v = 0;  // largest |S_u|, |S_v| on the grid (mm per unit parameter)
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const Vec2 uv(i * du, j * dv);
      const BezierPatch::Jet jet = patch_.jet(uv.x(), uv.y());
      Vec3 n = jet.su.cross(jet.sv);
      n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
      if (n.z() < 0) n = -n;
      samples_.points.push_back(jet.p);
      samples_.normals.push_back(n);
      samples_.params.push_back(uv);
      bounds_.extend(jet.p);
      scale_u = std::max(scale_u, jet.su.norm());
      scale_v = std::max(scale_v, jet.sv.norm());
    }
  }
  for (int i = 0; i + 1 < nu; ++i) {
    for (int j = 0; j + 1 < nv; ++j) {
      const int a = i * nv + j, b = (i + 1) * nv + j, c = (i + 1) * nv + j + 1, d = i * nv + j + 1;
      samples_.triangles.push_back({a, b, c});
      samples_.triangles.push_back({a, c, d});
    }
  }
  if (!(scale_u > 0) || !(scale_v > 0)) throw InputError("the Bézier patch is degenerate (zero derivative everywhere)");
  domain_ = ParamDomain{Vec2(0, 0), Vec2(1, 1), Vec2(du, dv), std::max(du * scale_u, dv * scale_v)};
  xy_inverse_ = std::make_unique<FaceXYInverse>(PartFace{std::shared_ptr<const Face>(&patch_, [](const Face*) {}), {}, "patch"});
}

PatchSurface::~PatchSurface() = default;
PatchSurface::PatchSurface(PatchSurface&&) noexcept = default;

std::optional<double> PatchSurface::height_at(const Vec2& xy) const {
  const std::optional<Vec2> uv = xy_inverse_->param_at(PartFace{std::shared_ptr<const Face>(&patch_, [](const Face*) {}), {}, "patch"}, xy.x(), xy.y());
  if (!uv) return std::nullopt;
  return patch_.point(uv->x(), uv->y()).z();
}

std::optional<LocalShape> PatchSurface::local_shape(const Vec2& param) const {
  const BezierPatch::Jet j = patch_.jet(param.x(), param.y());
  Vec3 n = j.su.cross(j.sv);
  if (!(n.norm() > 0)) return std::nullopt;
  n.normalize();
  if (n.z() < 0) n = -n;
  return LocalShape{n, j.su, j.sv, j.suu, j.suv, j.svv};
}

}  // namespace vcrf
