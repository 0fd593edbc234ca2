// Which samples are neighbours, from the triangles over them: used to find the discrete local minima
// of a cost over the samples, one start per basin.
#pragma once

#include <span>
#include <vector>

#include "vcrf/sample_set.h"

namespace vcrf {

class SampleNeighbours {
 public:
  explicit SampleNeighbours(const SampleSet& samples);

  /// The samples sharing a triangle with sample k.
  [[nodiscard]] std::span<const int> of(int k) const {
    return {adjacent_.data() + offsets_[k], adjacent_.data() + offsets_[k + 1]};
  }

 private:
  std::vector<int> offsets_;   // CSR: neighbours of k are adjacent_[offsets_[k] .. offsets_[k + 1])
  std::vector<int> adjacent_;
};

/// A discrete local minimum of a cost over samples, and how far its cost may lie above the bottom of
/// its basin: `rise`, the largest rise from it to a neighbour in the selection (+infinity without one).
/// For a basin that is about quadratic between samples its bottom lies above cost - rise (the sample is
/// within a spacing of the bottom, the steepest neighbour at least as far again: a rise of at least
/// the sample's own height above the bottom).
struct DiscreteMinimum {
  int id;
  double cost;
  double rise;
};

/// As discrete_local_minima, with each minimum's cost and rise.
[[nodiscard]] std::vector<DiscreteMinimum> discrete_local_minima_with_rise(
    const std::vector<int>& ids, const std::vector<double>& cost, const SampleNeighbours& neighbours,
    std::vector<double>& by_sample, int count);
/// The same into `minima`: does not allocate once it has grown.
void discrete_local_minima_with_rise(const std::vector<int>& ids, const std::vector<double>& cost,
                                     const SampleNeighbours& neighbours, std::vector<double>& by_sample, int count,
                                     std::vector<DiscreteMinimum>& minima);

/// Samples among `ids` whose cost is lower than that of each neighbour in `ids` (ties broken by
/// index), best first, at most `count`. `cost[k]` belongs to `ids[k]`; infinite costs never qualify.
/// `by_sample` is scratch of the sample count, all +infinity on entry and on return.
[[nodiscard]] std::vector<int> discrete_local_minima(const std::vector<int>& ids, const std::vector<double>& cost,
                                                     const SampleNeighbours& neighbours,
                                                     std::vector<double>& by_sample, int count);

}  // namespace vcrf
