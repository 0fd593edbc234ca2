// The CGAL shadow index against brute force, and the discrete minima against their definition.
#include <gtest/gtest.h>

#include <random>

#include "sampling/sample_neighbours.h"
#include "sampling/shadow_index.h"
#include "vcrf/patch_surface.h"

namespace vcrf {
namespace {

TEST(ShadowIndex, SelectsExactlyTheSamplesABruteForceScanSelects) {
  const PatchSurface surface(paper_surface("saddle"), 1.3);
  const SampleSet& s = surface.samples();
  const ShadowIndex index(s);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-20, 170), radius(0.5, 25);
  std::vector<int> got;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 c(xy(rng), xy(rng));
    const double r = radius(rng);
    index.samples_within(c, r, got);
    std::vector<int> want;
    for (int k = 0; k < s.size(); ++k)
      if ((s.points[k].head<2>() - c).norm() <= r) want.push_back(k);
    ASSERT_EQ(got, want) << "centre " << c.transpose() << " radius " << r;
  }
}

TEST(DiscreteLocalMinima, AreLowerThanEveryNeighbourAndComeBestFirst) {
  const PatchSurface surface(paper_surface("saddle"), 2.0);
  const SampleSet& s = surface.samples();
  const SampleNeighbours nb(s);
  std::vector<int> ids(s.size());
  std::vector<double> cost(s.size());
  for (int k = 0; k < s.size(); ++k) {
    ids[k] = k;
    const Vec3& p = s.points[k];
    cost[k] = std::sin(p.x() / 9) * std::cos(p.y() / 11) + 0.001 * p.z();  // many basins
  }
  std::vector<double> scratch(s.size(), INFINITY);
  const std::vector<int> minima = discrete_local_minima(ids, cost, nb, scratch, 1000);
  ASSERT_GT(minima.size(), 5u);
  for (size_t m = 0; m < minima.size(); ++m) {
    for (int j : nb.of(minima[m])) EXPECT_LT(cost[minima[m]], cost[j]);
    if (m > 0) {
      EXPECT_LE(cost[minima[m - 1]], cost[minima[m]]);
    }
  }
  for (double v : scratch) ASSERT_TRUE(std::isinf(v)) << "scratch must be left all +infinity";
  EXPECT_EQ(discrete_local_minima(ids, cost, nb, scratch, 3).size(), 3u);
}

}  // namespace
}  // namespace vcrf
