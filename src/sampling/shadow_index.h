// Selects the samples in the tool's shadow: a CGAL AABB tree over the sample points, queried
// with the vertical prism over a disk. CGAL stays behind this pimpl.
#pragma once

#include <memory>
#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/sample_set.h"

namespace vcrf {

class ShadowIndex {
 public:
  explicit ShadowIndex(const SampleSet& samples);
  ~ShadowIndex();
  ShadowIndex(const ShadowIndex&) = delete;
  ShadowIndex& operator=(const ShadowIndex&) = delete;

  /// Indices (ascending) of the samples whose horizontal distance from `centre` is at most `radius`.
  void samples_within(const Vec2& centre, double radius, std::vector<int>& out) const;

 private:
  struct Tree;
  const SampleSet& samples_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace vcrf
