#include "simulate/design_height.h"

#include <algorithm>
#include <limits>
#include <string>

#include "vcrf/error.h"

namespace vcrf::simulate {
namespace {

constexpr double kBarycentricSlack = 1e-12;  // points on an edge belong to both triangles
constexpr int kMaxBucketsPerSide = 1024;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

}  // namespace

FacesHeight::FacesHeight(const Part& part) {
  for (const PartFace& face : part.faces()) {
    faces_.push_back(OneFace{&face, FaceXYInverse(face)});
    bounds_.extend(faces_.back().inverse.bounds().min);
    bounds_.extend(faces_.back().inverse.bounds().max);
  }
}

double FacesHeight::height(double x, double y) {
  double best = -std::numeric_limits<double>::infinity();
  for (OneFace& f : faces_) {
    if (!f.inverse.reaches(x, y)) {
      f.last_ok = false;
      continue;
    }
    std::optional<Vec2> uv = f.last_ok ? invert_xy_from(*f.face->surface, x, y, f.last_uv) : std::nullopt;
    if (uv && !f.face->contains(*uv)) uv.reset();
    if (!uv) uv = f.inverse.param_at(*f.face, x, y);
    f.last_ok = uv.has_value();
    if (!uv) continue;
    f.last_uv = *uv;
    best = std::max(best, f.face->surface->point(*uv).z());
  }
  return std::isfinite(best) ? best : kNone;
}

MeshHeight::MeshHeight(const TriangleMesh& mesh) : mesh_(mesh) {
  if (mesh.triangles.empty()) throw InputError("the mesh has no triangles");
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int v : t)
      if (v < 0 || v >= n) throw InputError("mesh vertex index " + std::to_string(v) + " is out of range");
  bounds_ = mesh.bounds();
  const double wx = bounds_.max.x() - bounds_.min.x(), wy = bounds_.max.y() - bounds_.min.y();
  // About four triangles per bucket on a uniform mesh.
  const double area = std::max(wx * wy, 1e-12);
  bucket_ = std::max(std::sqrt(4 * area / static_cast<double>(mesh.triangles.size())),
                     std::max(wx, wy) / kMaxBucketsPerSide);
  bucket_ = std::max(bucket_, 1e-9);
  nx_ = std::max(1, static_cast<int>(std::ceil(wx / bucket_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(wy / bucket_)));
  buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
  auto cell = [&](double v, double lo, int count) {
    return std::clamp(static_cast<int>(std::floor((v - lo) / bucket_)), 0, count - 1);
  };
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    Box3 box;
    for (int v : mesh.triangles[t]) box.extend(mesh.vertices[v]);
    for (int j = cell(box.min.y(), bounds_.min.y(), ny_); j <= cell(box.max.y(), bounds_.min.y(), ny_); ++j)
      for (int i = cell(box.min.x(), bounds_.min.x(), nx_); i <= cell(box.max.x(), bounds_.min.x(), nx_); ++i)
        buckets_[static_cast<std::size_t>(j) * nx_ + i].push_back(t);
  }
}

double MeshHeight::height(double x, double y) {
  if (x < bounds_.min.x() || x > bounds_.max.x() || y < bounds_.min.y() || y > bounds_.max.y()) return kNone;
  const int i = std::clamp(static_cast<int>(std::floor((x - bounds_.min.x()) / bucket_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((y - bounds_.min.y()) / bucket_)), 0, ny_ - 1);
  double best = -std::numeric_limits<double>::infinity();
  for (int t : buckets_[static_cast<std::size_t>(j) * nx_ + i]) {
    const Vec3& a = mesh_.vertices[mesh_.triangles[t][0]];
    const Vec3& b = mesh_.vertices[mesh_.triangles[t][1]];
    const Vec3& c = mesh_.vertices[mesh_.triangles[t][2]];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0) continue;  // vertical triangle: its neighbours carry the height
    const double wb = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
    const double wc = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
    const double wa = 1 - wb - wc;
    if (wa < -kBarycentricSlack || wb < -kBarycentricSlack || wc < -kBarycentricSlack) continue;
    best = std::max(best, wa * a.z() + wb * b.z() + wc * c.z());
  }
  return std::isfinite(best) ? best : kNone;
}

}  // namespace vcrf::simulate
