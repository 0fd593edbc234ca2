#include "vcrf/part.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vcrf/error.h"
#include "vcrf/polygon.h"

namespace vcrf {
namespace {

/// Samples per parameter direction used to tighten a face's box beyond its hull box.
constexpr int kBoundsSamples = 64;

/// Distance from p to the segment ab.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

Box3 sampled_box(const PartFace& face) {
  const Vec2 lo = face.surface->param_lo(), hi = face.surface->param_hi();
  Box3 box;
  for (int i = 0; i <= kBoundsSamples; ++i)
    for (int j = 0; j <= kBoundsSamples; ++j) {
      const Vec2 uv = lo + Vec2(hi.x() - lo.x(), hi.y() - lo.y()).cwiseProduct(Vec2(i, j) / kBoundsSamples);
      if (face.contains(uv)) box.extend(face.surface->point(uv));
    }
  return box;
}

}  // namespace

bool PartFace::contains(const Vec2& uv) const {
  const Vec2 lo = surface->param_lo(), hi = surface->param_hi();
  if (!(uv.x() >= lo.x() && uv.x() <= hi.x() && uv.y() >= lo.y() && uv.y() <= hi.y())) return false;
  if (trim.empty()) return true;
  bool inside = false;  // even-odd over all loops: holes need no orientation
  for (const ParamLoop& loop : trim) inside ^= inside_polygon(loop, uv);
  return inside;
}

double PartFace::trim_distance(const Vec2& uv) const {
  double best = std::numeric_limits<double>::infinity();
  for (const ParamLoop& loop : trim)
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
      best = std::min(best, segment_distance(uv, loop[j], loop[i]));
  return best;
}

Part Part::of_faces(std::string name, std::vector<PartFace> faces) {
  if (faces.empty()) throw InputError(name + ": the part has no faces");
  Part part;
  part.name_ = std::move(name);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    PartFace& f = faces[k];
    if (!f.surface) throw InputError(part.name_ + ": face " + std::to_string(k) + " has no surface");
    if (f.label.empty()) f.label = "face " + std::to_string(k);
    for (const ParamLoop& loop : f.trim) {
      if (loop.size() < 3) throw InputError(part.name_ + ": " + f.label + ": a trimming loop has fewer than 3 vertices");
      for (const Vec2& v : loop)
        if (!v.allFinite()) throw InputError(part.name_ + ": " + f.label + ": a trimming loop has a non-finite vertex");
    }
    const Box3 box = sampled_box(f);
    if (box.empty()) throw InputError(part.name_ + ": " + f.label + ": its trim leaves nothing of the surface");
    part.bounds_.extend(box.min);
    part.bounds_.extend(box.max);
  }
  part.faces_ = std::move(faces);
  return part;
}

Part Part::of_mesh(std::string name, TriangleMesh mesh) {
  if (mesh.triangles.empty()) throw InputError(name + ": the mesh has no triangles");
  Part part;
  part.name_ = std::move(name);
  part.bounds_ = mesh.bounds();
  part.mesh_ = std::move(mesh);
  return part;
}

}  // namespace vcrf
