#include "vcrf/patch_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "surface/face_xy_inverse.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

/// Largest number of samples along one parameter direction: keeps a mistyped spacing from eating memory.
constexpr int kMaxSamplesPerDirection = 20001;
constexpr double kMaxSamples = 4e7;
/// Parameter distance that counts as on a face's rectangle edge.
constexpr double kOnRectangleEdge = 1e-12;
/// Parameter distance that counts as on a trimming loop (a search stopped at a trim ends this close).
constexpr double kOnTrim = 1e-9;
/// Distance (mm) within which a point of another face continues this one across an edge.
constexpr double kSameEdgePointMm = 1e-6;
/// Relative agreement of two faces' normals and second forms at a shared edge point for the shape there
/// to count as smooth (G2): elsewhere the planner takes P's limit from the rays.
constexpr double kSameShape = 1e-6;

std::vector<PartFace> one_bezier_face(BezierPatch patch) {
  std::vector<PartFace> faces(1);
  faces[0].surface = std::make_shared<BezierPatch>(std::move(patch));
  faces[0].label = "patch";
  return faces;
}

}  // namespace

PatchSurface::PatchSurface(BezierPatch patch, double spacing_mm) : PatchSurface(one_bezier_face(std::move(patch)), spacing_mm) {}

PatchSurface::PatchSurface(std::vector<PartFace> faces, double spacing_mm) : faces_(std::move(faces)) {
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("sample spacing must be a positive number of mm, got " + std::to_string(spacing_mm));
  if (faces_.empty()) throw InputError("a part needs at least one face");
  for (int f = 0; f < face_count(); ++f) {
    if (!faces_[f].surface) throw InputError("face " + std::to_string(f) + " has no surface");
    sample_face(f, spacing_mm);
    xy_inverses_.push_back(std::make_unique<FaceXYInverse>(faces_[f]));
  }
}

void PatchSurface::sample_face(int f, double spacing_mm) {
  const PartFace& face = faces_[f];
  const Face& s = *face.surface;
  const std::string name = face_count() > 1 ? face.label + ": " : std::string();
  const Vec2 len = s.iso_length_bound();
  if (!(len.x() > 0) || !(len.y() > 0))
    throw InputError(name + "the " + std::string(s.kind()) +
                     " surface is degenerate (all control points coincide along a direction)");
  // Clamped in floating point: a tiny spacing must not overflow the int (undefined behaviour).
  const int nu = static_cast<int>(std::clamp(std::ceil(len.x() / spacing_mm) + 1, 3.0, double(kMaxSamplesPerDirection)));
  const int nv = static_cast<int>(std::clamp(std::ceil(len.y() / spacing_mm) + 1, 3.0, double(kMaxSamplesPerDirection)));
  if (static_cast<double>(nu) * nv + samples_.points.size() > kMaxSamples)
    throw InputError("sample spacing " + std::to_string(spacing_mm) + " mm would need more than 40 million samples");
  const Vec2 lo = s.param_lo(), hi = s.param_hi();
  const double du = (hi.x() - lo.x()) / (nu - 1), dv = (hi.y() - lo.y()) / (nv - 1);
  samples_.spacing_mm = std::max({samples_.spacing_mm, len.x() / (nu - 1), len.y() / (nv - 1)});
  const bool trimmed = !face.trim.empty();
  const int first = samples_.size();
  std::vector<int> index(trimmed ? static_cast<size_t>(nu) * nv : 0, -1);  // grid point -> sample, -1 trimmed away
  double scale_u = 0, scale_v = 0;  // largest |S_u|, |S_v| on the grid (mm per unit parameter)
  const auto add_sample = [&](const Vec2& uv) {
    const SurfaceJet jet = s.jet(uv);
    Vec3 n(0, 0, 1);
    (void)upward_normal(jet, n);
    samples_.points.push_back(jet.p);
    samples_.normals.push_back(n);
    samples_.params.push_back(uv);
    if (face_count() > 1) samples_.faces.push_back(f);
    bounds_.extend(jet.p);
    scale_u = std::max(scale_u, jet.su.norm());
    scale_v = std::max(scale_v, jet.sv.norm());
  };
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      // The last row and column sit exactly on the far edges.
      const Vec2 uv(i + 1 == nu ? hi.x() : lo.x() + i * du, j + 1 == nv ? hi.y() : lo.y() + j * dv);
      if (trimmed && !face.contains(uv)) continue;
      if (trimmed) index[static_cast<size_t>(i) * nv + j] = samples_.size();
      add_sample(uv);
    }
  }
  const auto grid_sample = [&](int i, int j) { return trimmed ? index[static_cast<size_t>(i) * nv + j] : first + i * nv + j; };
  for (int i = 0; i + 1 < nu; ++i) {
    for (int j = 0; j + 1 < nv; ++j) {
      const int a = grid_sample(i, j), b = grid_sample(i + 1, j), c = grid_sample(i + 1, j + 1), d = grid_sample(i, j + 1);
      if (a >= 0 && b >= 0 && c >= 0) samples_.triangles.push_back({a, b, c});
      if (a >= 0 && c >= 0 && d >= 0) samples_.triangles.push_back({a, c, d});
    }
  }
  // Samples along the trimming loops, about one grid cell apart: the drop's samples reach the trim.
  for (const ParamLoop& loop : face.trim)
    for (std::size_t k = 0, prev = loop.size() - 1; k < loop.size(); prev = k++) {
      const Vec2 a = loop[prev], b = loop[k];
      const Vec2 cells = (b - a).cwiseAbs().cwiseQuotient(Vec2(du, dv));
      const int steps = static_cast<int>(std::min(std::ceil(cells.maxCoeff()), double(kMaxSamplesPerDirection)));
      for (int t = 0; t < std::max(steps, 1); ++t) {
        const Vec2 uv = (a + (b - a) * (static_cast<double>(t) / std::max(steps, 1))).cwiseMax(lo).cwiseMin(hi);
        add_sample(uv);
      }
    }
  if (samples_.size() == first) throw InputError(name + "its trim leaves no sample of the surface");
  if (!(scale_u > 0) || !(scale_v > 0))
    throw InputError(name + "the " + std::string(s.kind()) + " surface is degenerate (zero derivative everywhere)");
  domains_.push_back(ParamDomain{lo, hi, Vec2(du, dv), std::max(du * scale_u, dv * scale_v)});
}

PatchSurface::~PatchSurface() = default;
PatchSurface::PatchSurface(PatchSurface&&) noexcept = default;

std::optional<double> PatchSurface::height_at(const Vec2& xy) const {
  std::optional<double> best;
  for (int f = 0; f < face_count(); ++f) {
    const std::optional<Vec2> uv = xy_inverses_[f]->param_at(faces_[f], xy.x(), xy.y());
    if (!uv) continue;
    const double z = point(f, *uv).z();
    if (!best || z > *best) best = z;
  }
  return best;
}

bool PatchSurface::admits(int face, const Vec2& param) const {
  const PartFace& f = faces_[face];
  return f.trim.empty() || f.contains(param) || f.trim_distance(param) <= kOnTrim;
}

bool PatchSurface::on_face_edge(int face, const Vec2& param) const {
  const ParamDomain& d = domains_[face];
  const bool rectangle = ((param - d.lo).array() < kOnRectangleEdge).any() || ((d.hi - param).array() < kOnRectangleEdge).any();
  return rectangle || (!faces_[face].trim.empty() && faces_[face].trim_distance(param) <= kOnTrim);
}

std::optional<std::pair<int, Vec2>> PatchSurface::continuation(int face, const Vec3& p) const {
  for (int g = 0; g < face_count(); ++g) {
    if (g == face) continue;
    if (!xy_inverses_[g]->reaches(p.x(), p.y())) continue;
    const std::optional<Vec2> uv = invert_xy_from(*faces_[g].surface, p.x(), p.y(),
                                                  xy_inverses_[g]->param_at(faces_[g], p.x(), p.y())
                                                      .value_or(0.5 * (domains_[g].lo + domains_[g].hi)));
    if (uv && admits(g, *uv) && (point(g, *uv) - p).norm() < kSameEdgePointMm) return std::make_pair(g, *uv);
  }
  return std::nullopt;
}

bool PatchSurface::on_edge(int face, const Vec2& param) const {
  if (!on_face_edge(face, param)) return false;
  return face_count() == 1 || !continuation(face, point(face, param));
}

std::optional<SurfacePoint> PatchSurface::across_edge(const SurfacePoint& at) const {
  if (face_count() == 1 || !on_face_edge(at.face, at.param)) return std::nullopt;
  const auto other = continuation(at.face, at.p);
  if (!other) return std::nullopt;
  return this->at(other->first, other->second);
}

std::optional<LocalShape> PatchSurface::own_shape(int face, const Vec2& param) const {
  const SurfaceJet j = faces_[face].surface->jet(param);
  Vec3 n;
  if (!upward_normal(j, n)) return std::nullopt;
  return LocalShape{n, j.su, j.sv, j.suu, j.suv, j.svv};
}

std::optional<LocalShape> PatchSurface::local_shape(int face, const Vec2& param) const {
  std::optional<LocalShape> shape = own_shape(face, param);
  if (!shape || face_count() == 1 || !on_face_edge(face, param)) return shape;
  // On an edge another face continues, the shape counts only where both faces agree on it (G2 there).
  const auto other = continuation(face, point(face, param));
  if (!other) return shape;
  const std::optional<LocalShape> theirs = own_shape(other->first, other->second);
  if (!theirs || shape->normal.dot(theirs->normal) < 1 - kSameShape) return std::nullopt;
  const Vec3 t1 = shape->su.normalized(), t2 = shape->normal.cross(t1);
  const Vec3& up = shape->normal;
  const double mine[3] = {shape->second_form(t1, t1, up), shape->second_form(t1, t2, up), shape->second_form(t2, t2, up)};
  const double other_ii[3] = {theirs->second_form(t1, t1, up), theirs->second_form(t1, t2, up), theirs->second_form(t2, t2, up)};
  const double scale = std::max({std::abs(mine[0]), std::abs(mine[2]), std::abs(other_ii[0]), std::abs(other_ii[2]), 1e-9});
  for (int k = 0; k < 3; ++k)
    if (std::abs(mine[k] - other_ii[k]) > kSameShape * scale) return std::nullopt;
  return shape;
}

}  // namespace vcrf
