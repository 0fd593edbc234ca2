#include <gtest/gtest.h>

#include "vcrf/error.h"
#include "vcrf/footprint.h"

namespace vcrf {
namespace {

TEST(Footprint, PaperFootprintHas760CutsAndTwoLiftsPerPass) {
  const auto f = make_footprint(paper_footprint());
  int cuts = 0, lifts = 0;
  for (const auto& p : f) (p.kind == PositionKind::Cut ? cuts : lifts)++;
  EXPECT_EQ(cuts, 760);
  EXPECT_EQ(lifts, 20);
  ASSERT_EQ(f.size(), 780u);
  EXPECT_DOUBLE_EQ(f.front().xy.y(), -2);
  EXPECT_EQ(f.front().kind, PositionKind::Lift);
  EXPECT_DOUBLE_EQ(f[77].xy.y(), 152);
  EXPECT_DOUBLE_EQ(f[78 * 8].xy.x(), 144);
  EXPECT_DOUBLE_EQ(f[78 * 9].xy.x(), 150);  // the tenth pass
}

TEST(Footprint, ZigzagReversesEveryOtherPassAndXPassesSwapAxes) {
  FootprintSpec s = paper_footprint();
  s.zigzag = true;
  const auto f = make_footprint(s);
  EXPECT_DOUBLE_EQ(f[78].xy.y(), 152);
  s.zigzag = false;
  s.axis = PassAxis::X;
  const auto g = make_footprint(s);
  EXPECT_DOUBLE_EQ(g[1].xy.x(), 0);
  EXPECT_DOUBLE_EQ(g[1].xy.y(), 0);
  EXPECT_DOUBLE_EQ(g[2].xy.x(), 2);
}

TEST(Footprint, RefusesEmptyOrImpossibleFootprints) {
  FootprintSpec s = paper_footprint();
  s.side_step = 0;
  EXPECT_THROW((void)make_footprint(s), InputError);
  s = paper_footprint();
  s.along_end = -5;
  EXPECT_THROW((void)make_footprint(s), InputError);
  s = paper_footprint();
  s.forward_step = std::nan("");
  EXPECT_THROW((void)make_footprint(s), InputError);
}

// Issue 10 item 8: stations along a pass come from evenly_spaced, which allocated (end - start) / step
// of them whatever the step: a forward step of 1e-9 mm over 100 mm asked for 1e11 doubles (a step of
// 1e-300, for an infinite count). It refuses more positions than a footprint may have.
TEST(EvenlySpaced, RefusesAStepThatMakesTooManyPositions) {
  EXPECT_THROW((void)evenly_spaced(0, 100, 1e-9), InputError);
  EXPECT_THROW((void)evenly_spaced(0, 100, 1e-300), InputError);
  EXPECT_THROW((void)evenly_spaced(-1e9, 1e9, 1e-300), InputError);
  EXPECT_EQ(evenly_spaced(0, 100, 1e-4).size(), 1'000'001u);  // fine steps within the bound still work
}

}  // namespace
}  // namespace vcrf
