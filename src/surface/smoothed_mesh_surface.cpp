#include "vcrf/smoothed_mesh_surface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {
namespace {

/// Fewest neighbours a quadric is fitted to (five unknowns, and some to spare against noise).
constexpr int kMinNeighbours = 7;
/// A fit whose scaled least-squares matrix has a smaller relative pivot than this is rank-deficient
/// (neighbours on a line, a mesh boundary's corner): the vertex keeps its plane only.
constexpr double kRankThreshold = 1e-8;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }


}  // namespace

/// The blend at a point, and its derivatives in x and y.
struct SmoothedMeshSurface::Blend {
  double z, zx, zy, zxx, zxy, zyy;
};

SmoothedMeshSurface::SmoothedMeshSurface(TriangleMesh mesh, double spacing_mm) : exact_(std::move(mesh), spacing_mm) {
  fit_quadrics();
  samples_ = exact_.samples();
  for (int k = 0; k < samples_.size(); ++k) {
    const Vec3 p = point(samples_.params[k]);
    if (std::isfinite(p.z())) samples_.points[k] = p;
    if (const auto shape = local_shape(samples_.params[k])) samples_.normals[k] = shape->normal;
    bounds_.extend(samples_.points[k]);
  }
}

SmoothedMeshSurface::~SmoothedMeshSurface() = default;

void SmoothedMeshSurface::fit_quadrics() {
  const TriangleMesh& m = exact_.mesh();
  const int nv = static_cast<int>(m.vertices.size());
  // The triangles of the upper envelope (the height field the planner sees): those on top at their
  // own centroid. Only they are fitted, so a closed part's underside never bends its top.
  top_.assign(m.triangles.size(), false);
  for (size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    const Vec2 centroid = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]).head<2>() / 3;
    top_[k] = exact_.triangle_under(centroid) == static_cast<int>(k);
  }
  // Vertex -> top triangles (compressed rows).
  std::vector<int> start(nv + 1, 0), incident;
  for (size_t k = 0; k < m.triangles.size(); ++k)
    if (top_[k])
      for (int v : m.triangles[k]) ++start[v + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  incident.resize(start[nv]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < static_cast<int>(m.triangles.size()); ++k)
    if (top_[k])
      for (int v : m.triangles[k]) incident[fill[v]++] = k;

  quadrics_.assign(nv, Quadric{});
  std::vector<int> ring;
  for (int v = 0; v < nv; ++v) {
    // The 2-ring: vertices of the triangles around v and around each of its neighbours.
    ring.clear();
    for (int a = start[v]; a < start[v + 1]; ++a)
      for (int w : m.triangles[incident[a]])
        for (int b = start[w]; b < start[w + 1]; ++b)
          for (int u : m.triangles[incident[b]]) ring.push_back(u);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    std::erase(ring, v);
    if (static_cast<int>(ring.size()) < kMinNeighbours) continue;
    // Least squares for (gx, gy, hxx, hxy, hyy), in coordinates scaled by the ring's mean distance.
    const Vec3& pv = m.vertices[v];
    double scale = 0;
    for (int u : ring) scale += (m.vertices[u] - pv).head<2>().norm();
    scale /= static_cast<double>(ring.size());
    if (!(scale > 0)) continue;
    Eigen::MatrixXd A(ring.size(), 5);
    Eigen::VectorXd b(ring.size());
    for (size_t k = 0; k < ring.size(); ++k) {
      const Vec3 d = m.vertices[ring[k]] - pv;
      const double x = d.x() / scale, y = d.y() / scale;
      A.row(static_cast<Eigen::Index>(k)) << x, y, 0.5 * x * x, x * y, 0.5 * y * y;
      b(static_cast<Eigen::Index>(k)) = d.z();
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr = A.colPivHouseholderQr();
    const double top = std::abs(qr.matrixQR()(0, 0));
    if (!(top > 0) || std::abs(qr.matrixQR()(4, 4)) < kRankThreshold * top) continue;
    const Eigen::VectorXd c = qr.solve(b);
    if (!c.allFinite()) continue;
    quadrics_[v] = Quadric{c(0) / scale, c(1) / scale, c(2) / (scale * scale), c(3) / (scale * scale),
                           c(4) / (scale * scale), true};
  }
}

std::optional<SmoothedMeshSurface::Blend> SmoothedMeshSurface::blend(const Vec2& xy) const {
  const int t = exact_.triangle_under(xy);
  if (t < 0) return std::nullopt;
  const TriangleMesh& m = exact_.mesh();
  const auto& tri = m.triangles[t];
  const Vec2 p0 = m.vertices[tri[0]].head<2>(), p1 = m.vertices[tri[1]].head<2>(), p2 = m.vertices[tri[2]].head<2>();
  const double area2 = cross2(p1 - p0, p2 - p0);
  if (!(std::abs(area2) > 0)) return std::nullopt;  // a vertical triangle: no blend over it
  // Barycentric weights in the xy plane, linear in (x, y), and their constant gradients.
  const double w[3] = {cross2(p1 - xy, p2 - xy) / area2, cross2(p2 - xy, p0 - xy) / area2,
                       cross2(p0 - xy, p1 - xy) / area2};
  const Vec2 dw[3] = {Vec2(p1.y() - p2.y(), p2.x() - p1.x()) / area2, Vec2(p2.y() - p0.y(), p0.x() - p2.x()) / area2,
                      Vec2(p0.y() - p1.y(), p1.x() - p0.x()) / area2};
  Blend out{0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const Quadric& q = quadrics_[tri[k]];
    if (!q.fitted) return std::nullopt;
    const Vec3& v = m.vertices[tri[k]];
    const double dx = xy.x() - v.x(), dy = xy.y() - v.y();
    // Q = z_v + g.d + d.H.d / 2, grad Q = g + H d, Hessian H; the blend is sum w_k Q_k, so
    // d(blend) = sum (dw_k Q_k + w_k dQ_k) and d2(blend) = sum (dw_k dQ_k^T + dQ_k dw_k^T + w_k H_k).
    const double Q = v.z() + q.gx * dx + q.gy * dy + 0.5 * (q.hxx * dx * dx + 2 * q.hxy * dx * dy + q.hyy * dy * dy);
    const double Qx = q.gx + q.hxx * dx + q.hxy * dy, Qy = q.gy + q.hxy * dx + q.hyy * dy;
    out.z += w[k] * Q;
    out.zx += dw[k].x() * Q + w[k] * Qx;
    out.zy += dw[k].y() * Q + w[k] * Qy;
    out.zxx += 2 * dw[k].x() * Qx + w[k] * q.hxx;
    out.zxy += dw[k].x() * Qy + dw[k].y() * Qx + w[k] * q.hxy;
    out.zyy += 2 * dw[k].y() * Qy + w[k] * q.hyy;
  }
  return out;
}

Vec3 SmoothedMeshSurface::point(const Vec2& xy) const {
  if (const auto b = blend(xy)) return {xy.x(), xy.y(), b->z};
  return exact_.point(xy);
}

std::optional<LocalShape> SmoothedMeshSurface::local_shape(const Vec2& xy) const {
  const auto b = blend(xy);
  if (!b) return std::nullopt;
  LocalShape s;
  s.su = Vec3(1, 0, b->zx);
  s.sv = Vec3(0, 1, b->zy);
  s.suu = Vec3(0, 0, b->zxx);
  s.suv = Vec3(0, 0, b->zxy);
  s.svv = Vec3(0, 0, b->zyy);
  s.normal = Vec3(-b->zx, -b->zy, 1).normalized();
  return s;
}

double SmoothedMeshSurface::max_deviation_from_mesh() const {
  // Barycentric points inside a facet where the blend (a cubic) is compared with the facet's plane.
  static constexpr double kPoints[][3] = {{1. / 3, 1. / 3, 1. / 3}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5},
                                          {2. / 3, 1. / 3, 0},       {1. / 3, 2. / 3, 0}, {0, 2. / 3, 1. / 3},
                                          {0, 1. / 3, 2. / 3},       {2. / 3, 0, 1. / 3}, {1. / 3, 0, 2. / 3}};
  const TriangleMesh& m = exact_.mesh();
  double worst = 0;
  for (std::size_t k = 0; k < m.triangles.size(); ++k) {
    if (!top_[k]) continue;
    const auto& t = m.triangles[k];
    for (const auto& w : kPoints) {
      const Vec3 on_facet = w[0] * m.vertices[t[0]] + w[1] * m.vertices[t[1]] + w[2] * m.vertices[t[2]];
      const auto b = blend(on_facet.head<2>());
      if (b) worst = std::max(worst, std::abs(b->z - on_facet.z()));
    }
  }
  return worst;
}

}  // namespace vcrf
