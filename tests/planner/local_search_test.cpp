// The local search against functions whose minima are known.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/local_search.h"

namespace vcrf {
namespace {

LocalSearchOptions box(double lo, double hi, double step) {
  LocalSearchOptions o;
  o.lo = Vec2(lo, lo);
  o.hi = Vec2(hi, hi);
  o.step = Vec2(step, step);
  o.stop_fraction = 1e-8;
  return o;
}

TEST(LocalSearch, FollowsTheCurvedValleyOfRosenbrocksFunction) {
  const auto rosenbrock = [](const Vec2& x) {
    return (1 - x.x()) * (1 - x.x()) + 100 * (x.y() - x.x() * x.x()) * (x.y() - x.x() * x.x());
  };
  const LocalSearchResult r = local_minimize(rosenbrock, Vec2(-1.2, 1.0), box(-3, 3, 0.1));
  EXPECT_NEAR(r.x.x(), 1, 1e-6);
  EXPECT_NEAR(r.x.y(), 1, 1e-6);
  EXPECT_LT(r.evaluations, 20000);
}

TEST(LocalSearch, FindsAMinimumOnTheEdgeOfTheBox) {
  const auto f = [](const Vec2& x) { return (x.x() - 2) * (x.x() - 2) + (x.y() - 0.3) * (x.y() - 0.3); };
  const LocalSearchResult r = local_minimize(f, Vec2(0.2, 0.9), box(0, 1, 0.05));
  EXPECT_NEAR(r.x.x(), 1, 1e-9);
  EXPECT_NEAR(r.x.y(), 0.3, 1e-7);
}

TEST(LocalSearch, ConvergesOnAKinkAndNeverReturnsWorseThanTheStart) {
  const auto f = [](const Vec2& x) { return std::abs(x.x() - 0.25) + 2 * std::abs(x.y() + 0.5); };
  const LocalSearchResult r = local_minimize(f, Vec2(0.9, 0.4), box(-1, 1, 0.1));
  EXPECT_NEAR(r.x.x(), 0.25, 1e-7);
  EXPECT_NEAR(r.x.y(), -0.5, 1e-7);
  const auto g = [](const Vec2& x) { return x.squaredNorm(); };
  EXPECT_LE(local_minimize(g, Vec2(0.5, 0.5), box(-1, 1, 0.1)).value, g(Vec2(0.5, 0.5)));
}

TEST(LocalSearch, StopsWhereTheAbortTestSaysSo) {
  LocalSearchOptions o = box(-1, 1, 0.1);
  const auto near_origin = [](const Vec2& x) { return x.norm() < 0.2; };
  o.abort_at = near_origin;
  const LocalSearchResult r = local_minimize([](const Vec2& x) { return x.squaredNorm(); }, Vec2(0.8, 0.8), o);
  EXPECT_TRUE(r.aborted);
  EXPECT_LT(r.x.norm(), 0.2);
}

TEST(LocalSearch, InfiniteCostsWallOffInadmissiblePoints) {
  const auto f = [](const Vec2& x) { return x.x() < 0.5 ? INFINITY : (x - Vec2(0.2, 0)).squaredNorm(); };
  const LocalSearchResult r = local_minimize(f, Vec2(0.9, 0.5), box(-1, 1, 0.1));
  EXPECT_NEAR(r.x.x(), 0.5, 1e-7);
  EXPECT_NEAR(r.x.y(), 0, 1e-6);
}

}  // namespace
}  // namespace vcrf
