// The upper envelope of a triangle mesh seen from +z, answered exactly and fast: a uniform XY grid of
// buckets, each listing the triangles whose XY bounding box overlaps it. The triangles under (x, y) are
// all in the one bucket that holds (x, y); each is tested with exact orientation predicates (CGAL's
// filtered Epick predicates), and the highest point of those that contain (x, y) wins. Blocks of 8 x 8
// buckets keep a cylinder holding their triangles, so that a box query can pass over whole blocks.
// Built once; the queries are const and share nothing mutable, so any number of threads may ask at once.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

class MeshHeightGrid {
 public:
  struct Hit {
    Vec3 p;        ///< the point: (x, y) as asked (to round-off), and the height of the mesh there
    int triangle;  ///< the triangle it lies on (the lowest index among those that reach that height)
  };

  /// Keeps a reference to `mesh`, which must outlive the grid and not change.
  explicit MeshHeightGrid(const TriangleMesh& mesh);

  /// The highest point of the mesh on the vertical line through (x, y): the same point as the first hit
  /// of a downward vertical ray from above the mesh. A vertical triangle on that line gives its highest
  /// point there. None where the line misses every triangle (a hole, off the mesh, or a NaN).
  [[nodiscard]] std::optional<Hit> top(double x, double y) const;

  /// The triangles that meet the axis-aligned box (separating-axis test in floating point, inclusive
  /// at the boundary to a relative 1e-12: a triangle that touches the box is in), ascending, into `out`.
  /// Looks only at the buckets under the box.
  void triangles_meeting(const Box3& box, std::vector<int>& out) const {
    triangles_meeting_if(box, [](const Block&) { return false; }, [](int) { return true; }, out);
  }

  /// Every triangle listed in a block of kBlockBuckets x kBlockBuckets buckets lies inside its cylinder:
  /// within `radius` of `centre` across the unit `normal`, within `thickness` of it along.
  struct Block {
    Vec3 centre, normal;
    double thickness = 0, radius = -1;  // radius < 0: no triangle
  };

  /// As triangles_meeting, only those that `keep(triangle)` accepts, and none of the blocks that
  /// `skip(block)` passes over (none of their triangles is asked about). `keep` is asked first, once for
  /// every triangle listed under the box, before they are sorted and tested against the box: where it
  /// rejects most, it saves that work.
  template <class SkipBlock, class Keep>
  void triangles_meeting_if(const Box3& box, SkipBlock&& skip, Keep&& keep, std::vector<int>& out) const {
    out.clear();
    if (ids_.empty() || !(box.max.x() >= lo_.x() && box.max.y() >= lo_.y() && box.min.x() <= hi_.x() &&
                          box.min.y() <= hi_.y()))
      return;
    const int c0 = column(box.min.x()), c1 = column(box.max.x()), r0 = row(box.min.y()), r1 = row(box.max.y());
    for (int bi = c0 / kBlockBuckets; bi <= c1 / kBlockBuckets; ++bi)
      for (int bj = r0 / kBlockBuckets; bj <= r1 / kBlockBuckets; ++bj) {
        const Block& block = blocks_[static_cast<size_t>(bi) * block_rows_ + bj];
        if (block.radius < 0 || skip(block)) continue;
        const int i1 = std::min(c1, (bi + 1) * kBlockBuckets - 1), j1 = std::min(r1, (bj + 1) * kBlockBuckets - 1);
        for (int i = std::max(c0, bi * kBlockBuckets); i <= i1; ++i)
          for (int j = std::max(r0, bj * kBlockBuckets); j <= j1; ++j)
            keep_listed(i, j, c0, r0, keep, out);
      }
    keep_meeting(box, out);
  }

  /// Bytes the grid holds (its buckets and blocks), beyond the mesh.
  [[nodiscard]] std::size_t memory_bytes() const;

  /// Bucket entries over triangles: at most kMaxEntriesPerTriangle (the grid coarsens until it is).
  [[nodiscard]] double entries_per_triangle() const;

 private:
  /// Into `out`, the triangles of bucket (i, j) that `keep` accepts and that are taken from it: a
  /// triangle in several of the buckets under a box from (c0, r0) on is taken from the first of them
  /// only, the first of its own columns and rows that the box covers (its own first, or the box's).
  template <class Keep>
  void keep_listed(int i, int j, int c0, int r0, Keep& keep, std::vector<int>& out) const {
    const size_t bucket = static_cast<size_t>(i) * ny_ + j;
    for (std::uint32_t e = first_[bucket]; e < first_[bucket + 1]; ++e) {
      const std::uint32_t entry = ids_[e];
      if ((i != c0 && !(entry & kFirstColumn)) || (j != r0 && !(entry & kFirstRow))) continue;
      const int id = static_cast<int>(entry & kTriangleBits);
      if (keep(id)) out.push_back(id);
    }
  }

  /// Sorts `ids` (no repeats), drops the triangles that do not meet the box.
  void keep_meeting(const Box3& box, std::vector<int>& ids) const;
  [[nodiscard]] int column(double x) const;
  [[nodiscard]] int row(double y) const;

  const TriangleMesh& mesh_;
  Vec2 lo_{0, 0}, hi_{0, 0};

  Vec2 inv_cell_{0, 0};  // buckets per mm, per direction
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> first_;  // bucket b's triangles are ids_[first_[b] .. first_[b + 1])
  // An entry: the triangle's index, and whether the bucket is in the first column, the first row of
  // the buckets its box covers.
  static constexpr std::uint32_t kFirstColumn = 1u << 31, kFirstRow = 1u << 30, kTriangleBits = kFirstRow - 1;
  std::vector<std::uint32_t> ids_;
  /// Buckets a block spans in each direction.
  static constexpr int kBlockBuckets = 8;
  int block_rows_ = 1;
  std::vector<Block> blocks_;  // block (bi, bj) at bi * block_rows_ + bj
};

}  // namespace vcrf
