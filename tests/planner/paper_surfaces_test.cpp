// End to end on the paper's three surfaces and both cutter models: every position is free of gouges
// by the independent verifier (1 micrometre), contacts are found, and refining further changes
// drop and tilt by less than the default tolerances.
#include <gtest/gtest.h>

#include <map>

#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

struct Case {
  const char* surface;
  CutterKind cutter;
};

class PaperSurface : public ::testing::TestWithParam<Case> {
 protected:
  static Toolpath plan(const Case& c, double spacing, const PlanOptions& opt) {
    const PatchSurface surface(paper_surface(c.surface), spacing);
    const Planner planner(surface, Cutter{c.cutter, 6.7, 6.0}, opt);
    return planner.plan(make_footprint(paper_footprint()));
  }
};

TEST_P(PaperSurface, PlansWithoutGougeAndFindsTheContacts) {
  const Case c = GetParam();
  const Toolpath path = plan(c, 1.0, {});
  std::map<ContactStatus, int> count;
  for (const auto& p : path.positions)
    if (p.kind == PositionKind::Cut) ++count[p.status];
  VerifyOptions vo;
  vo.check_motion = false;  // the positions are the point here (issue 9: the motion is checked once the planner refines the step)
  vo.tolerance_mm = 1e-3;  // 1 micrometre
  const VerifyReport report = verify_toolpath(path, paper_surface(c.surface), Cutter{c.cutter, 6.7, 6.0}, vo);
  EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
  EXPECT_EQ(report.gouging, 0);
  EXPECT_EQ(report.cut_positions, 760);
  EXPECT_EQ(report.with_p1, 760);
  EXPECT_LT(report.worst_gouge_mm, 1e-5) << "far inside the 1 um tolerance: the answers are converged";
  const int two = count[ContactStatus::TwoContacts];
  const int limited = count[ContactStatus::LimitedAtP];
  const bool convex_solid_on_convex_part = c.cutter == CutterKind::Bullnose && std::string(c.surface) == "convex";
  if (convex_solid_on_convex_part) {
    EXPECT_EQ(two, 0) << "two convex solids touch in one connected set";
  } else if (c.cutter == CutterKind::Torus) {
    EXPECT_GE(two + limited, 700) << "the torus reaches a second contact almost everywhere";
  } else {
    EXPECT_GE(two, 100);
  }
  EXPECT_EQ(report.with_p2, two);
}

TEST_P(PaperSurface, RefiningFurtherChangesResultsByLessThanTheTolerance) {
  const Case c = GetParam();
  PlanOptions fine;
  fine.drop_tolerance_mm = 1e-6;
  fine.tilt_tolerance_deg = 1e-5;
  const Toolpath a = plan(c, 1.0, {});
  const Toolpath b = plan(c, 0.5, fine);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  double drop = 0, tilt = 0;
  for (size_t k = 0; k < a.positions.size(); ++k) {
    const ToolPosition &pa = a.positions[k], &pb = b.positions[k];
    drop = std::max(drop, std::abs(pa.drop_z - pb.drop_z));
    tilt = std::max(tilt, std::abs(pa.tilt_deg - pb.tilt_deg));
    // Where a separate contact and P's limit come at the same turn, either may be named; the turn agrees.
    const auto tie = [](ContactStatus s) { return s == ContactStatus::TwoContacts || s == ContactStatus::LimitedAtP; };
    if (!(tie(pa.status) && tie(pb.status))) {
      EXPECT_EQ(pa.status, pb.status) << "position " << k;
    }
  }
  EXPECT_LT(drop, 1e-4);
  EXPECT_LT(tilt, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ThreeSurfacesTwoCutters, PaperSurface,
                         ::testing::Values(Case{"convex", CutterKind::Torus}, Case{"concave", CutterKind::Torus},
                                           Case{"saddle", CutterKind::Torus}, Case{"convex", CutterKind::Bullnose},
                                           Case{"concave", CutterKind::Bullnose}, Case{"saddle", CutterKind::Bullnose}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.surface) + "_" + std::string(to_string(param_info.param.cutter));
                         });

}  // namespace
}  // namespace vcrf
