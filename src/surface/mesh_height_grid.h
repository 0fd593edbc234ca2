// The upper envelope of a triangle mesh seen from +z, answered exactly and fast: a uniform XY grid of
// buckets, each listing the triangles whose XY bounding box overlaps it. The triangles under (x, y) are
// all in the one bucket that holds (x, y); each is tested with exact orientation predicates (CGAL's
// filtered Epick predicates), and the highest point of those that contain (x, y) wins. Built once; the
// queries are const and share nothing mutable, so any number of threads may ask at once.
#pragma once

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
  void triangles_meeting(const Box3& box, std::vector<int>& out) const;

  /// Bytes the grid holds (its buckets), beyond the mesh.
  [[nodiscard]] std::size_t memory_bytes() const;

  /// Bucket entries over triangles: at most kMaxEntriesPerTriangle (the grid coarsens until it is).
  [[nodiscard]] double entries_per_triangle() const;

 private:
  [[nodiscard]] int column(double x) const;
  [[nodiscard]] int row(double y) const;

  const TriangleMesh& mesh_;
  Vec2 lo_{0, 0}, hi_{0, 0};

  Vec2 inv_cell_{0, 0};  // buckets per mm, per direction
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> first_;  // bucket b's triangles are ids_[first_[b] .. first_[b + 1])
  std::vector<int> ids_;
};

}  // namespace vcrf
