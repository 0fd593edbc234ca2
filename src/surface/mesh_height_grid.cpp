#include "surface/mesh_height_grid.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vcrf/error.h"

namespace vcrf {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

/// Buckets per triangle aimed at: on a regular mesh a bucket is then about one mesh cell, holds about
/// eight triangles, and each triangle's box overlaps about four buckets.
constexpr double kTrianglesPerBucket = 2;
/// Bucket entries allowed per triangle before the grid is coarsened (long thin or very large triangles
/// overlap many buckets): keeps the grid's memory proportional to the mesh, whatever its shapes.
constexpr double kMaxEntriesPerTriangle = 16;
/// Most buckets per direction.
constexpr int kMaxBucketsPerDirection = 1 << 14;

Point2 xy_of(const Vec3& v) { return {v.x(), v.y()}; }

/// The height at (x, y) of the non-vertical triangle abc, (x, y) inside it: its barycentric coordinates
/// in XY weight the corners' heights, so that the answer stays within the triangle's heights however
/// steep it is (a plane's equation divides by the normal's z instead).
double height_in(const Vec3& a, const Vec3& b, const Vec3& c, double x, double y) {
  const double bx = b.x() - a.x(), by = b.y() - a.y(), cx = c.x() - a.x(), cy = c.y() - a.y();
  const double px = x - a.x(), py = y - a.y();
  const double area = bx * cy - by * cx;
  const double wb = (px * cy - py * cx) / area, wc = (bx * py - by * px) / area;
  return a.z() + wb * (b.z() - a.z()) + wc * (c.z() - a.z());
}

/// The highest point at (x, y) of the vertical triangle abc (its XY projection a segment), or -inf where
/// the vertical line misses it. The line meets the triangle in a segment whose top lies on an edge.
double height_on_vertical(const Vec3& a, const Vec3& b, const Vec3& c, double x, double y) {
  double best = -std::numeric_limits<double>::infinity();
  const Point2 p(x, y);
  const Vec3* corners[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 &u = *corners[k], &v = *corners[(k + 1) % 3];
    if (u.x() == v.x() && u.y() == v.y()) {
      if (u.x() == x && u.y() == y) best = std::max({best, u.z(), v.z()});
      continue;
    }
    if (x < std::min(u.x(), v.x()) || x > std::max(u.x(), v.x()) || y < std::min(u.y(), v.y()) ||
        y > std::max(u.y(), v.y()) || CGAL::orientation(xy_of(u), xy_of(v), p) != CGAL::COLLINEAR)
      continue;
    const double dx = v.x() - u.x(), dy = v.y() - u.y();
    const double t = std::clamp(((x - u.x()) * dx + (y - u.y()) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::max(best, u.z() + t * (v.z() - u.z()));
  }
  return best;
}

}  // namespace

MeshHeightGrid::MeshHeightGrid(const TriangleMesh& mesh) : mesh_(mesh) {
  const Box3 box = mesh.bounds();
  if (mesh.triangles.empty()) {
    first_.assign(2, 0);
    return;
  }
  if (mesh.triangles.size() > kTriangleBits)
    throw InputError("the mesh has " + std::to_string(mesh.triangles.size()) + " triangles, more than the " +
                     std::to_string(kTriangleBits) + " its index can hold");
  lo_ = box.min.head<2>();
  hi_ = box.max.head<2>();
  const Vec2 size = hi_ - lo_;
  const double triangles = static_cast<double>(mesh.triangles.size());
  const double buckets = std::max(1.0, triangles / kTrianglesPerBucket);
  // Square buckets where the bounds have an area; a mesh flat in XY (all in one vertical plane) gets a row.
  const double cell = size.x() > 0 && size.y() > 0 ? std::sqrt(size.x() * size.y() / buckets)
                                                   : std::max(size.x(), size.y()) / buckets;
  const auto count_along = [&](double extent) {
    if (!(extent > 0) || !(cell > 0)) return 1;
    return static_cast<int>(std::clamp(std::ceil(extent / cell), 1.0, double(kMaxBucketsPerDirection)));
  };
  nx_ = count_along(size.x());
  ny_ = count_along(size.y());
  // Each triangle goes into every bucket its XY box overlaps; coarsen while that is too many entries.
  const auto span = [&](const std::array<int, 3>& t, int& c0, int& c1, int& r0, int& r1) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    c0 = column(std::min({a.x(), b.x(), c.x()})), c1 = column(std::max({a.x(), b.x(), c.x()}));
    r0 = row(std::min({a.y(), b.y(), c.y()})), r1 = row(std::max({a.y(), b.y(), c.y()}));
  };
  double entries = 0;
  for (;;) {
    inv_cell_ = Vec2(size.x() > 0 ? nx_ / size.x() : 0, size.y() > 0 ? ny_ / size.y() : 0);
    entries = 0;
    for (const auto& t : mesh.triangles) {
      int c0, c1, r0, r1;
      span(t, c0, c1, r0, r1);
      entries += double(c1 - c0 + 1) * (r1 - r0 + 1);
    }
    if (entries <= kMaxEntriesPerTriangle * triangles || (nx_ == 1 && ny_ == 1)) break;
    nx_ = std::max(1, nx_ / 2), ny_ = std::max(1, ny_ / 2);
  }
  if (entries > double(std::numeric_limits<std::uint32_t>::max()))
    throw InputError("the mesh has " + std::to_string(mesh.triangles.size()) + " triangles, too many for its index");
  // Counting sort into buckets; triangles enter in index order, so each bucket's list ascends.
  first_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (const auto& t : mesh.triangles) {
    int c0, c1, r0, r1;
    span(t, c0, c1, r0, r1);
    for (int i = c0; i <= c1; ++i)
      for (int j = r0; j <= r1; ++j) ++first_[static_cast<size_t>(i) * ny_ + j + 1];
  }
  for (size_t b = 1; b < first_.size(); ++b) first_[b] += first_[b - 1];
  ids_.resize(first_.back());
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  for (size_t k = 0; k < mesh.triangles.size(); ++k) {
    int c0, c1, r0, r1;
    span(mesh.triangles[k], c0, c1, r0, r1);
    for (int i = c0; i <= c1; ++i)
      for (int j = r0; j <= r1; ++j)
        ids_[next[static_cast<size_t>(i) * ny_ + j]++] =
            static_cast<std::uint32_t>(k) | (i == c0 ? kFirstColumn : 0) | (j == r0 ? kFirstRow : 0);
  }
  // Each block's cylinder: about the mean of its triangles' corners, across their mean normal (area
  // weighted, +z up: any unit vector would do), holding every corner (so every triangle) listed in its
  // buckets, a little wider than computed for round-off.
  const int block_columns = (nx_ + kBlockBuckets - 1) / kBlockBuckets;
  block_rows_ = (ny_ + kBlockBuckets - 1) / kBlockBuckets;
  blocks_.assign(static_cast<size_t>(block_columns) * block_rows_, Block{});
  for (int bi = 0; bi < block_columns; ++bi)
    for (int bj = 0; bj < block_rows_; ++bj) {
      const auto corners = [&](auto&& visit) {
        for (int i = bi * kBlockBuckets; i < std::min(nx_, (bi + 1) * kBlockBuckets); ++i)
          for (int j = bj * kBlockBuckets; j < std::min(ny_, (bj + 1) * kBlockBuckets); ++j) {
            const size_t bucket = static_cast<size_t>(i) * ny_ + j;
            for (std::uint32_t e = first_[bucket]; e < first_[bucket + 1]; ++e) {
              const auto& t = mesh.triangles[ids_[e] & kTriangleBits];
              visit(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
            }
          }
      };
      Vec3 sum = Vec3::Zero(), normal = Vec3::Zero();
      double count = 0;
      corners([&](const Vec3& a, const Vec3& b, const Vec3& c) {
        sum += a + b + c, count += 3;
        const Vec3 n = (b - a).cross(c - a);
        normal += n.z() < 0 ? Vec3(-n) : n;
      });
      if (count == 0) continue;
      Block& block = blocks_[static_cast<size_t>(bi) * block_rows_ + bj];
      block.centre = sum / count;
      block.normal = normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::UnitZ();
      double along = 0, across = 0;
      corners([&](const Vec3& a, const Vec3& b, const Vec3& c) {
        for (const Vec3* v : {&a, &b, &c}) {
          const Vec3 d = *v - block.centre;
          const double h = d.dot(block.normal);
          along = std::max(along, std::abs(h)), across = std::max(across, (d - h * block.normal).norm());
        }
      });
      const double pad = 1e-12 * (1 + block.centre.cwiseAbs().maxCoeff());
      block.thickness = along * (1 + 1e-12) + pad, block.radius = across * (1 + 1e-12) + pad;
    }
}

// Both are monotone in their argument, so a triangle whose box holds x has x's column in its span.
int MeshHeightGrid::column(double x) const {
  return std::clamp(static_cast<int>((x - lo_.x()) * inv_cell_.x()), 0, nx_ - 1);
}
int MeshHeightGrid::row(double y) const {
  return std::clamp(static_cast<int>((y - lo_.y()) * inv_cell_.y()), 0, ny_ - 1);
}

namespace {
/// Whether the triangle a b c meets the box of centre `c` and half-sizes `h` (Akenine-Moeller's
/// separating axes: the box's three, the triangle's normal, and the nine crosses of their edges), with
/// `slack` added to every box radius so that touching counts as meeting.
bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre, const Vec3& h, double slack) {
  const Vec3 v[3] = {a - centre, b - centre, c - centre};
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = std::min({v[0][axis], v[1][axis], v[2][axis]}), hi = std::max({v[0][axis], v[1][axis], v[2][axis]});
    if (lo > h[axis] + slack || hi < -h[axis] - slack) return false;
  }
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const auto separated = [&](const Vec3& n) {
    const double p0 = n.dot(v[0]), p1 = n.dot(v[1]), p2 = n.dot(v[2]);
    const double r = h.x() * std::abs(n.x()) + h.y() * std::abs(n.y()) + h.z() * std::abs(n.z()) + slack * n.lpNorm<1>();
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  if (separated(e[0].cross(e[1]))) return false;
  for (const Vec3& edge : e)
    for (int axis = 0; axis < 3; ++axis)
      if (separated(Vec3::Unit(axis).cross(edge))) return false;
  return true;
}
}  // namespace

void MeshHeightGrid::keep_meeting(const Box3& box, std::vector<int>& ids) const {
  const Vec3 centre = 0.5 * (box.min + box.max), half = 0.5 * (box.max - box.min);
  const double slack = 1e-12 * std::max(1.0, box.max.cwiseAbs().maxCoeff());
  std::sort(ids.begin(), ids.end());
  std::erase_if(ids, [&](int k) {
    const auto& t = mesh_.triangles[k];
    return !triangle_meets_box(mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], centre, half, slack);
  });
}

std::size_t MeshHeightGrid::memory_bytes() const {
  return first_.capacity() * sizeof(std::uint32_t) + ids_.capacity() * sizeof(std::uint32_t) +
         blocks_.capacity() * sizeof(Block);
}

double MeshHeightGrid::entries_per_triangle() const {
  return mesh_.triangles.empty() ? 0 : double(ids_.size()) / double(mesh_.triangles.size());
}

std::optional<MeshHeightGrid::Hit> MeshHeightGrid::top(double x, double y) const {
  if (ids_.empty() || !(x >= lo_.x() && x <= hi_.x() && y >= lo_.y() && y <= hi_.y())) return std::nullopt;
  const size_t bucket = static_cast<size_t>(column(x)) * ny_ + row(y);
  const Point2 p(x, y);
  double best = -std::numeric_limits<double>::infinity();
  int best_triangle = -1;
  for (std::uint32_t e = first_[bucket]; e < first_[bucket + 1]; ++e) {
    const auto& t = mesh_.triangles[ids_[e] & kTriangleBits];
    const Vec3 &a = mesh_.vertices[t[0]], &b = mesh_.vertices[t[1]], &c = mesh_.vertices[t[2]];
    // Outside the triangle's box (exact comparisons): it cannot hold (x, y).
    if (x < std::min({a.x(), b.x(), c.x()}) || x > std::max({a.x(), b.x(), c.x()}) ||
        y < std::min({a.y(), b.y(), c.y()}) || y > std::max({a.y(), b.y(), c.y()}))
      continue;
    const Point2 pa = xy_of(a), pb = xy_of(b), pc = xy_of(c);
    const CGAL::Orientation turn = CGAL::orientation(pa, pb, pc);
    double z;
    if (turn == CGAL::COLLINEAR) {
      z = height_on_vertical(a, b, c, x, y);
    } else {
      // Inside the closed triangle: no edge sees (x, y) on the side opposite the triangle.
      const CGAL::Orientation outside = CGAL::opposite(turn);
      if (CGAL::orientation(pa, pb, p) == outside || CGAL::orientation(pb, pc, p) == outside ||
          CGAL::orientation(pc, pa, p) == outside)
        continue;
      z = height_in(a, b, c, x, y);
    }
    if (z > best) best = z, best_triangle = static_cast<int>(ids_[e] & kTriangleBits);
  }
  if (best_triangle < 0) return std::nullopt;
  return Hit{Vec3(x, y, best), best_triangle};
}

}  // namespace vcrf
