// Selects the samples in the tool's shadow: a uniform grid of square cells over the samples' XY
// bounds, the samples bucketed by cell (compressed rows), each bucket's coordinates stored
// structure-of-arrays so the disk test runs over contiguous memory.
#pragma once

#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/sample_set.h"

namespace vcrf {

/// Coordinates of selected samples, structure-of-arrays (for the batch rays, rays/ray_batch.h).
struct SampleCoordinates {
  std::vector<double> x, y, z;
};

class ShadowIndex {
 public:
  explicit ShadowIndex(const SampleSet& samples);

  /// The samples whose horizontal distance from `centre` is at most `radius`, in the index's fixed
  /// order (cell row by cell row, ascending within a cell): the same query always gives the same list.
  /// Does not allocate once `out` has the capacity.
  void samples_within(const Vec2& centre, double radius, std::vector<int>& out) const;
  /// The same, with the selected samples' coordinates in the same order.
  void samples_within(const Vec2& centre, double radius, std::vector<int>& out, SampleCoordinates& coordinates) const;

  /// Bytes the index holds beyond the samples themselves.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  template <class Collect>
  void select(const Vec2& centre, double radius, std::vector<int>& out, Collect&& collect) const;

  double x0_ = 0, y0_ = 0, inv_cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<int> row_start_;  // bucket starts, cell (i, j) at j * nx + i; one past the last at the end
  std::vector<int> ids_;        // sample indices bucket by bucket
  std::vector<double> xs_, ys_, zs_;  // their coordinates, in the same order
};

}  // namespace vcrf
