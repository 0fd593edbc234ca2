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

/// Samples among `ids` whose cost is lower than that of each neighbour in `ids` (ties broken by
/// index), best first, at most `count`. `cost[k]` belongs to `ids[k]`; infinite costs never qualify.
/// `by_sample` is scratch of the sample count, all +infinity on entry and on return.
[[nodiscard]] std::vector<int> discrete_local_minima(const std::vector<int>& ids, const std::vector<double>& cost,
                                                     const SampleNeighbours& neighbours,
                                                     std::vector<double>& by_sample, int count);

}  // namespace vcrf
