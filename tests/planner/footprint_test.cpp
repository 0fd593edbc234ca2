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

}  // namespace
}  // namespace vcrf
