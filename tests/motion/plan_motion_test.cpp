// The motion layer: passes over the part's outline in any direction, clipped into cutting segments
// where the tool is on the part, joined by vertical links.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion/part_region.h"
#include "motion/raster_layout.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/footprint.h"
#include "vcrf/motion.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

BezierPatch rotated_about_z(const BezierPatch& patch, double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
  std::vector<std::vector<Vec3>> net(patch.degree_u() + 1, std::vector<Vec3>(patch.degree_v() + 1));
  for (int i = 0; i <= patch.degree_u(); ++i)
    for (int j = 0; j <= patch.degree_v(); ++j) net[i][j] = r * patch.control_point(i, j);
  return BezierPatch(net);
}

/// Distance from `p` to the rotated square [0, 150]^2 turned by `degrees` (negative inside).
double signed_distance_to_square(const Vec2& p, double degrees) {
  const double a = -degrees * std::numbers::pi / 180;
  const Vec2 q(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y());
  const double dx = std::max(-q.x(), q.x() - 150), dy = std::max(-q.y(), q.y() - 150);
  if (dx <= 0 && dy <= 0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

TEST(RasterLayout, OverThePaperSquareAlongYItIsThePapersFootprint) {
  const PatchSurface part(paper_surface("convex"), 1.0);
  const PartRegion region(part, {});
  const RasterLayout layout = raster_layout(region, MotionOptions{});
  FootprintSpec spec = paper_footprint();
  spec.lifts = false;
  const std::vector<FootprintPoint> paper = make_footprint(spec);
  ASSERT_EQ(layout.stations.size(), paper.size());
  EXPECT_EQ(layout.passes, 10);
  for (std::size_t k = 0; k < paper.size(); ++k) {
    EXPECT_EQ(layout.stations[k].pass, paper[k].pass);
    EXPECT_NEAR((layout.stations[k].xy - paper[k].xy).norm(), 0, 1e-6) << k;
  }
}

TEST(RasterLayout, OnARotatedPartEveryStationIsOnItAndEveryPassEndsOnItsOutline) {
  for (const double turn : {30.0, -55.0}) {
    const PatchSurface part(rotated_about_z(paper_surface("saddle"), turn), 1.0);
    const PartRegion region(part, {});
    MotionOptions options;
    options.raster_angle_deg = 10;
    const RasterLayout layout = raster_layout(region, options);
    ASSERT_GT(layout.passes, 5);
    const RasterFrame frame(options.raster_angle_deg);
    for (std::size_t k = 0; k < layout.stations.size(); ++k) {
      const RasterStation& s = layout.stations[k];
      EXPECT_LE(signed_distance_to_square(s.xy, turn), 1e-6) << k;
      const bool first = k == 0 || layout.stations[k - 1].pass != s.pass;
      const bool last = k + 1 == layout.stations.size() || layout.stations[k + 1].pass != s.pass;
      if (first || last) {
        EXPECT_NEAR(signed_distance_to_square(s.xy, turn), 0, 1e-6) << k;
      }
      if (!first) {
        const Vec2 step = s.xy - layout.stations[k - 1].xy;
        EXPECT_NEAR(std::abs(step.dot(frame.n)), 0, 1e-9);  // along the pass
        EXPECT_LE(step.norm(), 1.01 * options.forward_step_mm + 1e-9);  // evenly_spaced's last step may be 1% long
      } else if (k > 0) {
        // A side step apart; the last pass, on the far edge, may be closer.
        const double step = (s.xy - layout.stations[k - 1].xy).dot(frame.n);
        if (s.pass + 1 < layout.passes) {
          EXPECT_NEAR(step, options.side_step_mm, 1e-6);
        } else {
          EXPECT_GT(step, 0);
          EXPECT_LE(step, options.side_step_mm + 1e-6);
        }
      }
    }
  }
}

TEST(RasterLayout, ABoundaryPolygonKeepsEveryStationInsideIt) {
  const PatchSurface part(paper_surface("convex"), 1.0);
  const std::vector<Vec2> triangle{Vec2(20, 20), Vec2(130, 40), Vec2(60, 120)};
  const PartRegion region(part, triangle);
  MotionOptions options;
  options.side_step_mm = 6;
  const RasterLayout layout = raster_layout(region, options);
  ASSERT_GT(layout.stations.size(), 100u);
  for (const RasterStation& s : layout.stations) {
    // Inside, up to the bisection's tolerance at the ends.
    EXPECT_TRUE(inside_polygon(triangle, s.xy) || inside_polygon(triangle, s.xy + 1e-6 * Vec2(75, 60).normalized()) ||
                inside_polygon(triangle, s.xy - 1e-6 * (s.xy - Vec2(70, 60)).normalized()));
  }
  EXPECT_THROW(PartRegion(part, {Vec2(0, 0), Vec2(1, 1)}), InputError);
  EXPECT_THROW(PartRegion(part, {Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}), InputError);
}

TEST(RasterLayout, OverhangRunsPassesPastTheEdgeOrStopsThemShort) {
  const PatchSurface part(paper_surface("convex"), 1.0);
  const PartRegion region(part, {});
  for (const double overhang : {5.0, -7.0}) {
    MotionOptions options;
    options.overhang_mm = overhang;
    const RasterLayout layout = raster_layout(region, options);
    EXPECT_NEAR(layout.stations.front().xy.y(), -overhang, 1e-6);
    EXPECT_NEAR(layout.stations.back().xy.y(), 150 + overhang, 1e-6);
  }
}

struct MotionRun {
  Toolpath path;
  MotionReport report;
};

MotionRun plan_on(const PartSurface& part, const Cutter& cutter, const MotionOptions& options) {
  const Planner planner(part, cutter);
  MotionRun run;
  run.path = plan_motion(planner, part, cutter, options, {2, {}}, &run.report);
  return run;
}

TEST(PlanMotion, ARotatedPartHasNoCutRowOffItAndEverySegmentIsLinked) {
  const Cutter cutter;
  const double turn = 30;
  const BezierPatch patch = rotated_about_z(paper_surface("convex"), turn);
  const PatchSurface part(patch, 1.0);
  MotionOptions options;
  const MotionRun run = plan_on(part, cutter, options);
  const auto& rows = run.path.positions;
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(run.report.off_part, 0);  // the passes were clipped to the outline before planning
  const double clearance = part.bounds().max.z() + options.clearance_mm;
  int cuts = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ToolPosition& r = rows[k];
    if (r.kind == PositionKind::Cut) {
      ++cuts;
      ASSERT_TRUE(r.p1.has_value()) << k;
      EXPECT_NE(r.status, ContactStatus::NoSurface);
      EXPECT_LT(signed_distance_to_square(r.p1->head<2>(), turn), -1e-5) << k;  // inside, not on the edge
      EXPECT_LE(signed_distance_to_square(r.tip.head<2>(), turn), 1e-6) << k;  // overhang 0: the axis over the part
      // A segment starts after its approach, which sits straight above its first cut.
      const ToolPosition& before = rows[k - 1];
      ASSERT_TRUE(before.kind == PositionKind::Cut || before.kind == PositionKind::Approach) << k;
      if (before.kind == PositionKind::Approach) {
        EXPECT_NEAR((before.tip - (r.tip + options.approach_mm * Vec3::UnitZ())).norm(), 0, 1e-9);
        EXPECT_NEAR((before.axis - r.axis).norm(), 0, 1e-12);
      }
    } else {
      ASSERT_TRUE(is_link(r.kind)) << k;
      EXPECT_EQ(r.status, ContactStatus::Link);
      if (r.kind != PositionKind::Approach) {
        EXPECT_GE(lowest_tool_z(cutter, r.tip, r.axis), clearance - 1e-9) << k;
      }
      if (r.kind == PositionKind::Retract) {  // straight up from the cut before
        EXPECT_EQ(rows[k - 1].kind, PositionKind::Cut);
        EXPECT_NEAR((r.tip - rows[k - 1].tip).head<2>().norm(), 0, 1e-12);
        EXPECT_NEAR((r.axis - rows[k - 1].axis).norm(), 0, 1e-12);
      }
      if (r.kind == PositionKind::Rapid && k > 0) {
        EXPECT_EQ(rows[k - 1].kind, PositionKind::Retract);
      }
    }
  }
  EXPECT_EQ(rows.front().kind, PositionKind::Rapid);
  EXPECT_EQ(rows.back().kind, PositionKind::Retract);
  EXPECT_EQ(cuts, run.report.cut_positions);
  // Every cut position is gouge-free (the independent verifier, positions only).
  VerifyOptions verify;
  const VerifyReport checked = verify_toolpath(run.path, patch, cutter, verify);
  EXPECT_EQ(checked.gouging, 0);
  EXPECT_EQ(checked.cut_positions, cuts);
}

TEST(PlanMotion, ContactsOnThePartsEdgeAreNotCut) {
  // On the concave surface the part rises towards its edges: tools at the ends of the passes lean on the
  // rim, touching it on its edge. Those stations are dropped, the rest kept.
  const Cutter cutter;
  const PatchSurface part(paper_surface("concave"), 1.0);
  const MotionRun run = plan_on(part, cutter, MotionOptions{});
  EXPECT_GT(run.report.edge_contacts, 0);
  for (const ToolPosition& r : run.path.positions) {
    if (r.kind != PositionKind::Cut) continue;
    for (const auto& c : {r.p1, r.p2})
      if (c) {
        EXPECT_GT(c->x(), 1e-5);
        EXPECT_LT(c->x(), 150 - 1e-5);
        EXPECT_GT(c->y(), 1e-5);
        EXPECT_LT(c->y(), 150 - 1e-5);
      }
  }
}

TEST(PlanMotion, BadOptionsAreRefused) {
  const Cutter cutter;
  const PatchSurface part(paper_surface("convex"), 1.0);
  const Planner planner(part, cutter);
  for (int k = 0; k < 4; ++k) {
    MotionOptions bad;
    if (k == 0) bad.side_step_mm = 0;
    if (k == 1) bad.forward_step_mm = NAN;
    if (k == 2) bad.raster_angle_deg = INFINITY;
    if (k == 3) bad.clearance_mm = -1;
    EXPECT_THROW((void)plan_motion(planner, part, cutter, bad), InputError) << k;
  }
  MotionOptions away;
  away.boundary = {Vec2(500, 500), Vec2(600, 500), Vec2(600, 600)};
  EXPECT_THROW((void)plan_motion(planner, part, cutter, away), InputError);
}

}  // namespace
}  // namespace vcrf
