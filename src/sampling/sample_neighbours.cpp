#include "sampling/sample_neighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {

SampleNeighbours::SampleNeighbours(const SampleSet& samples) {
  const int n = samples.size();
  std::vector<std::vector<int>> lists(n);
  for (const auto& t : samples.triangles)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b) lists[t[a]].push_back(t[b]);
  offsets_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    std::sort(lists[k].begin(), lists[k].end());
    lists[k].erase(std::unique(lists[k].begin(), lists[k].end()), lists[k].end());
    offsets_[k + 1] = offsets_[k] + static_cast<int>(lists[k].size());
  }
  adjacent_.reserve(offsets_[n]);
  for (const auto& l : lists) adjacent_.insert(adjacent_.end(), l.begin(), l.end());
}

std::vector<DiscreteMinimum> discrete_local_minima_with_rise(const std::vector<int>& ids,
                                                             const std::vector<double>& cost,
                                                             const SampleNeighbours& neighbours,
                                                             std::vector<double>& by_sample, int count) {
  std::vector<DiscreteMinimum> minima;
  discrete_local_minima_with_rise(ids, cost, neighbours, by_sample, count, minima);
  return minima;
}

void discrete_local_minima_with_rise(const std::vector<int>& ids, const std::vector<double>& cost,
                                     const SampleNeighbours& neighbours, std::vector<double>& by_sample, int count,
                                     std::vector<DiscreteMinimum>& minima) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < ids.size(); ++k) by_sample[ids[k]] = cost[k];
  minima.clear();
  for (size_t k = 0; k < ids.size(); ++k) {
    const double c = cost[k];
    if (!std::isfinite(c)) continue;
    const int id = ids[k];
    const auto nb = neighbours.of(id);
    const bool lowest = std::all_of(nb.begin(), nb.end(), [&](int j) {
      return c < by_sample[j] || (c == by_sample[j] && id < j);
    });
    if (!lowest) continue;
    double rise = -kInf;
    for (int j : nb)
      if (std::isfinite(by_sample[j])) rise = std::max(rise, by_sample[j] - c);
    minima.push_back({id, c, rise > -kInf ? rise : kInf});
  }
  for (int id : ids) by_sample[id] = kInf;
  std::sort(minima.begin(), minima.end(), [](const DiscreteMinimum& a, const DiscreteMinimum& b) {
    return a.cost < b.cost || (a.cost == b.cost && a.id < b.id);
  });
  if (static_cast<int>(minima.size()) > count) minima.resize(count);
}

std::vector<int> discrete_local_minima(const std::vector<int>& ids, const std::vector<double>& cost,
                                       const SampleNeighbours& neighbours, std::vector<double>& by_sample,
                                       int count) {
  std::vector<int> out;
  for (const DiscreteMinimum& m : discrete_local_minima_with_rise(ids, cost, neighbours, by_sample, count))
    out.push_back(m.id);
  return out;
}

}  // namespace vcrf
