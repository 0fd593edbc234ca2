// Warm starts along a pass (PlanOptions::warm_starts) against cold starts: the same statuses, drops and
// tilts to within the tolerances on the paper's runs and on a mesh, fewer rays fired; a contact region
// that appears mid-pass (a bump entering the shadow) is found as a cold start finds it; passes longer
// than one run plan identically on one and two threads.
#include <gtest/gtest.h>

#include <cmath>

#include "support/height_field_surface.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/tessellate.h"
#include "vcrf/toolpath_io.h"

namespace vcrf {
namespace {

struct Counts {
  long samples = 0, evaluations = 0;
};

Counts count(const std::vector<PositionReport>& reports) {
  Counts c;
  for (const PositionReport& r : reports) c.samples += r.drop_samples + r.circular_samples, c.evaluations += r.evaluations;
  return c;
}

/// Warm and cold runs agree position by position: drop and tilt within the tolerances asked, and the
/// status, but where a separate contact ties with P's limit (within the tilt tolerance it counts as a
/// second contact, so two answers equal to within the tolerance may name it differently).
void expect_same_within_tolerances(const std::vector<PositionReport>& warm, const std::vector<PositionReport>& cold,
                                   const PlanOptions& opt) {
  ASSERT_EQ(warm.size(), cold.size());
  for (std::size_t k = 0; k < warm.size(); ++k) {
    const ToolPosition &w = warm[k].position, &c = cold[k].position;
    const auto tie = [](ContactStatus s) { return s == ContactStatus::TwoContacts || s == ContactStatus::LimitedAtP; };
    if (!(tie(w.status) && tie(c.status))) {
      EXPECT_EQ(w.status, c.status) << "position " << k << " at (" << c.footprint.x() << ", " << c.footprint.y() << ")";
    }
    EXPECT_NEAR(w.drop_z, c.drop_z, opt.drop_tolerance_mm) << "position " << k;
    EXPECT_NEAR(w.tilt_deg, c.tilt_deg, opt.tilt_tolerance_deg) << "position " << k;
  }
}

struct Case {
  const char* surface;
  CutterKind cutter;
};

class WarmOnPaperRuns : public ::testing::TestWithParam<Case> {};

TEST_P(WarmOnPaperRuns, SameAnswersAsColdStartsWithoutMoreRays) {
  const PatchSurface surface(paper_surface(GetParam().surface), 1.0);
  const Cutter cutter{GetParam().cutter, 6.7, 6.0};
  PlanOptions warm_opt, cold_opt;
  cold_opt.warm_starts = false;
  const std::vector<FootprintPoint> fp = make_footprint(paper_footprint());
  const std::vector<PositionReport> warm = Planner(surface, cutter, warm_opt).plan_reports(fp);
  const std::vector<PositionReport> cold = Planner(surface, cutter, cold_opt).plan_reports(fp);
  expect_same_within_tolerances(warm, cold, warm_opt);
  const Counts w = count(warm), c = count(cold);
  EXPECT_EQ(w.samples, c.samples) << "the same samples fire: they are the guard";
  // Where every tilt is P's own limit (a convex bull-nose on a convex part) every start must still be
  // searched; elsewhere the neighbour's Q saves most of the searches.
  EXPECT_LT(w.evaluations, 1.05 * c.evaluations);
}

INSTANTIATE_TEST_SUITE_P(Paper, WarmOnPaperRuns,
                         ::testing::Values(Case{"convex", CutterKind::Torus}, Case{"convex", CutterKind::Bullnose},
                                           Case{"concave", CutterKind::Torus}, Case{"concave", CutterKind::Bullnose},
                                           Case{"saddle", CutterKind::Torus}, Case{"saddle", CutterKind::Bullnose}));

TEST(WarmStarts, MeshSameAnswersAsColdStarts) {
  const MeshSurface surface(tessellate(paper_surface("saddle"), 40, 40), 1.0);
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  FootprintSpec spec = paper_footprint();
  spec.across_start = 30, spec.across_end = 55, spec.side_step = 25;
  const std::vector<FootprintPoint> fp = make_footprint(spec);
  PlanOptions warm_opt, cold_opt;
  cold_opt.warm_starts = false;
  const auto warm = Planner(surface, cutter, warm_opt).plan_reports(fp);
  const auto cold = Planner(surface, cutter, cold_opt).plan_reports(fp);
  expect_same_within_tolerances(warm, cold, warm_opt);
  EXPECT_LT(count(warm).evaluations, count(cold).evaluations);
}

/// A plane z = 0 with a bump of height a and width sigma at (x0, y0): a contact region the pass meets
/// while its first contact lies elsewhere.
test::HeightField plane_with_bump(double x0, double y0, double a, double sigma) {
  const auto g = [=](double x, double y) {
    return a * std::exp(-((x - x0) * (x - x0) + (y - y0) * (y - y0)) / (2 * sigma * sigma));
  };
  return {g,
          [=](double x, double y) {
            const double k = g(x, y) / (sigma * sigma);
            return Vec2(-(x - x0) * k, -(y - y0) * k);
          },
          [=](double x, double y) {
            const double dx = x - x0, dy = y - y0, s2 = sigma * sigma;
            Eigen::Matrix2d H;
            H << dx * dx / s2 - 1, dx * dy / s2, dx * dy / s2, dy * dy / s2 - 1;
            return (H * (g(x, y) / s2)).eval();
          }};
}

TEST(WarmStarts, ContactRegionAppearingMidPassIsFound) {
  const test::HeightFieldSurface surface(plane_with_bump(4, 0, 2.5, 1.2), Vec2(-40, -40), Vec2(40, 40), 1.0);
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  std::vector<FootprintPoint> fp;
  for (double y = -30; y <= 30 + 1e-9; y += 1.0) fp.push_back({0, static_cast<int>(fp.size()), Vec2(0, y)});
  PlanOptions warm_opt, cold_opt;
  cold_opt.warm_starts = false;
  const auto warm = Planner(surface, cutter, warm_opt).plan_reports(fp);
  const auto cold = Planner(surface, cutter, cold_opt).plan_reports(fp);
  expect_same_within_tolerances(warm, cold, warm_opt);
  int on_bump = 0, off_bump = 0;
  for (const PositionReport& r : warm) {
    ASSERT_TRUE(r.position.p1.has_value());
    (r.position.p1->z() > 0.1 ? on_bump : off_bump) += 1;
  }
  EXPECT_GT(on_bump, 5) << "the pass crosses the bump";
  EXPECT_GT(off_bump, 5) << "and starts and ends on the plane";
}

TEST(WarmStarts, PassesLongerThanARunAreIdenticalOnOneAndTwoThreads) {
  const PatchSurface surface(paper_surface("concave"), 1.0);
  FootprintSpec spec = paper_footprint();
  spec.across_start = 40, spec.across_end = 58, spec.side_step = 18, spec.forward_step = 0.4;
  const std::vector<FootprintPoint> fp = make_footprint(spec);
  ASSERT_GT(fp.size(), 300u);
  const Planner planner(surface, Cutter{CutterKind::Torus, 6.7, 6.0});
  EXPECT_EQ(toolpath_to_csv(planner.plan(fp, {1, {}})), toolpath_to_csv(planner.plan(fp, {2, {}})));
}

}  // namespace
}  // namespace vcrf
