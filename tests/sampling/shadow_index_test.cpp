// The shadow index against brute force, and the discrete minima against their definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
    std::vector<int> with_coordinates;
    SampleCoordinates xyz;
    index.samples_within(c, r, with_coordinates, xyz);
    ASSERT_EQ(with_coordinates, got);
    ASSERT_EQ(xyz.x.size(), got.size());
    for (size_t k = 0; k < got.size(); ++k)
      ASSERT_EQ(Vec3(xyz.x[k], xyz.y[k], xyz.z[k]), s.points[got[k]]) << "coordinates of sample " << got[k];
    std::vector<int> again;
    index.samples_within(c, r, again);
    ASSERT_EQ(got, again) << "the same query must give the same order";
    std::vector<int> want;
    for (int k = 0; k < s.size(); ++k)
      if ((s.points[k].head<2>() - c).squaredNorm() <= r * r) want.push_back(k);
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, want) << "centre " << c.transpose() << " radius " << r;
  }
}

TEST(ShadowIndex, HandlesSamplesOnOneLineOrOnePointAndOutlyingSamples) {
  SampleSet s;
  for (int k = 0; k < 50; ++k) s.points.emplace_back(3.0, 0.1 * k, 0.0);  // a line along y
  s.points.emplace_back(1e6, -1e6, 0.0);                                   // far outlier
  s.spacing_mm = 1e-9;                                                     // a tiny spacing
  const ShadowIndex index(s);
  EXPECT_LT(index.memory_bytes(), 100u * 1000);  // bounded cells per sample, whatever the spacing
  std::vector<int> got;
  index.samples_within(Vec2(3.0, 1.0), 0.25, got);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<int>{8, 9, 10, 11, 12}));
  index.samples_within(Vec2(1e6, -1e6), 1e-3, got);
  EXPECT_EQ(got, std::vector<int>{50});
  index.samples_within(Vec2(NAN, 0), 5, got);
  EXPECT_TRUE(got.empty());
  SampleSet one;
  one.points.emplace_back(1.0, 2.0, 3.0);
  const ShadowIndex single(one);
  single.samples_within(Vec2(1.0, 2.0), 0, got);
  EXPECT_EQ(got, std::vector<int>{0});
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
