// The planner's final interference check (src/planner/pose_interference.h; docs/method.md, "Final
// interference check"): it measures a deliberately sunk or over-tilted pose to the closed form, and a
// basin the drop leaves out (one refined basin, a narrow bump between samples) becomes a corrected pose
// that the independent verifier passes, where the unchecked plan gouges; so does a turn past a second
// contact the circular rays' search left out (a narrow bump between samples).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "planner/pose_interference.h"
#include "sampling/sample_neighbours.h"
#include "sampling/shadow_index.h"
#include "support/analytic_faces.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/planner_surface.h"
#include "vcrf/tessellate.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};
constexpr double kEveryDepth = -std::numeric_limits<double>::infinity();  // resolve_mm: every depth told apart

VerifyOptions positions_only() {
  VerifyOptions o;
  o.check_motion = false;
  return o;
}

TEST(PoseInterference, MeasuresASunkPoseToTheDepthItWasSunk) {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  const ShadowIndex index(surface.samples());
  const SampleNeighbours neighbours(surface.samples());
  const ExactSurface exact{surface, index, neighbours};
  const Planner planner(surface, kTorus);
  PoseCheckScratch scratch;
  for (const Vec2& xy : {Vec2(40, 60), Vec2(75, 20), Vec2(100, 110)}) {
    const ToolPosition planned = planner.plan_position(xy).position;
    ASSERT_TRUE(planned.p1);
    const double stop = 1e-7;
    const PoseInterference at = pose_interference(exact, kTorus, planned, 1.0, stop, kEveryDepth, scratch);
    EXPECT_LE(at.depth_mm, 1e-6) << "the planned pose at " << xy.transpose();
    EXPECT_GE(at.depth_mm, -1e-6) << "the planned pose touches";
    for (double sunk : {1e-3, 0.02, 0.3}) {
      ToolPosition pose = planned;
      pose.tip -= sunk * pose.axis;
      // Moving the tool along its axis moves every axial clearance by the same amount.
      const PoseInterference in = pose_interference(exact, kTorus, pose, 1.0, stop, kEveryDepth, scratch);
      EXPECT_NEAR(in.depth_mm, at.depth_mm + sunk, 1e-7) << "sunk by " << sunk << " at " << xy.transpose();
    }
  }
}

// Depths up to resolve_mm need not be told apart: on a fine mesh (0.25 mm facets under 1 mm samples) a
// planned pose sunk deeper than that is measured as exactly as with every depth resolved, one sunk less
// is reported no deeper than resolve_mm, and the check spends less on it (the facets that cannot reach
// that deep are skipped).
TEST(PoseInterference, ResolvesOnlyDepthsBeyondWhatItIsAsked) {
  const MeshSurface surface(tessellate(paper_surface("convex"), 600, 600), 1.0);
  const ShadowIndex index(surface.samples());
  const SampleNeighbours neighbours(surface.samples());
  const ExactSurface exact{surface, index, neighbours};
  const Planner planner(surface, kTorus);
  PoseCheckScratch scratch;
  constexpr double kResolve = 1e-4, kStop = 1e-5;
  int cheaper = 0, poses = 0;
  for (const Vec2& xy : {Vec2(40, 60), Vec2(75, 20), Vec2(100, 110), Vec2(120, 40)}) {
    const ToolPosition planned = planner.plan_position(xy).position;
    ASSERT_TRUE(planned.p1);
    for (double sunk : {0.0, 5e-5, 3e-4, 0.01}) {
      ToolPosition pose = planned;
      pose.tip -= sunk * pose.axis;
      const PoseInterference every = pose_interference(exact, kTorus, pose, 1.0, kStop, kEveryDepth, scratch);
      const PoseInterference resolved = pose_interference(exact, kTorus, pose, 1.0, kStop, kResolve, scratch);
      if (every.depth_mm > kResolve) {
        EXPECT_NEAR(resolved.depth_mm, every.depth_mm, 1e-12) << "sunk by " << sunk << " at " << xy.transpose();
      } else {
        EXPECT_LE(resolved.depth_mm, kResolve) << "sunk by " << sunk << " at " << xy.transpose();
        EXPECT_LE(resolved.depth_mm, every.depth_mm + 1e-12);
        ++poses;
        if (resolved.evaluations < every.evaluations) ++cheaper;
      }
    }
  }
  EXPECT_GE(poses, 8);
  EXPECT_EQ(cheaper, poses);
}

TEST(PoseInterference, FindsTheSecondContactCutWhenTurnedPastIt) {
  const PatchSurface surface(paper_surface("concave"), 1.0);
  const ShadowIndex index(surface.samples());
  const SampleNeighbours neighbours(surface.samples());
  const Planner planner(surface, kTorus);
  PoseCheckScratch scratch;
  const ToolPosition planned = planner.plan_position(Vec2(75, 60)).position;
  ASSERT_EQ(planned.status, ContactStatus::TwoContacts);
  // Turned 1 degree further about the tool's own pivot axis, the tool cuts into the part near Q: the
  // verifier sees that, and so must the check.
  ToolPosition over = planned;
  const Vec3 e = Vec3(planned.p1->x() - planned.footprint.x(), planned.p1->y() - planned.footprint.y(), 0).normalized();
  const Vec3 o1 = Vec3(planned.footprint.x(), planned.footprint.y(), planned.drop_z + kTorus.ri) + kTorus.ro * e;
  const double beta = (planned.tilt_deg + (planned.tilt_deg > 0 ? 1 : -1)) * kDeg;
  const Vec3 centre = o1 - kTorus.ro * (e * std::cos(beta) + Vec3(0, 0, 1) * std::sin(beta));
  over.axis = Vec3(0, 0, 1) * std::cos(beta) - e * std::sin(beta);
  over.tip = centre - kTorus.ri * over.axis;
  Toolpath path;
  path.positions = {over};
  const VerifyReport oracle = verify_toolpath(path, paper_surface("concave"), kTorus, positions_only());
  ASSERT_GT(oracle.worst_gouge_mm, 1e-3);
  const PoseInterference hit =
      pose_interference(ExactSurface{surface, index, neighbours}, kTorus, over, 1.0, 1e-7, kEveryDepth, scratch);
  EXPECT_GT(hit.depth_mm, 1e-3);
  EXPECT_LT((hit.point.p - oracle.worst_gouge_point).norm(), 2.0) << "the check finds the verifier's gouge";
}

/// A plane with two bumps under the ring of a tool at the origin: A on a sample, B between samples and
/// a little higher, so that its samples read lower than A's while its peak is higher.
Part two_bumps(double height_b) {
  // Speed bound 5 over 20 mm and spacing 2.5 mm: 41 samples a side, 0.5 mm apart, at x, y = -10 + k / 2.
  return test::part_of_face(std::make_shared<test::BumpField>(
      Vec2(-10, -10), Vec2(10, 10),
      std::vector<test::Bump>{{Vec2(6.5, 0), 1.0, 0.5}, {Vec2(-6.75, 0.25), height_b, 0.5}}, 5.0));
}

TEST(FinalCheck, ABasinTheDropLeftOutIsReDroppedAndVerifies) {
  const Part part = two_bumps(1.05);
  const std::unique_ptr<PartSurface> surface = planner_surface(part, 2.5);
  ASSERT_NEAR(surface->samples().points[1].y() - surface->samples().points[0].y(), 0.5, 1e-12);
  PlanOptions one_basin;
  one_basin.starts_per_search = 1;  // the drop refines the lowest basin of the samples only: A's
  PlanOptions unchecked = one_basin;
  unchecked.check_poses = false;
  const std::vector<Vec2> xys = {Vec2(0, 0), Vec2(0.1, -0.2), Vec2(-0.3, 0.1)};
  Toolpath sunk, checked;
  int corrected = 0;
  for (const Vec2& xy : xys) {
    sunk.positions.push_back(Planner(*surface, kTorus, unchecked).plan_position(xy).position);
    const PositionReport r = Planner(*surface, kTorus, one_basin).plan_position(xy);
    corrected += r.corrections > 0 ? 1 : 0;
    EXPECT_NE(r.position.status, ContactStatus::Interference) << "corrected, not refused, at " << xy.transpose();
    checked.positions.push_back(r.position);
  }
  const VerifyReport before = verify_toolpath(sunk, part, kTorus, positions_only());
  const VerifyReport after = verify_toolpath(checked, part, kTorus, positions_only());
  EXPECT_GT(before.worst_gouge_mm, 0.02) << "without the check the tool sinks into B";
  EXPECT_GT(corrected, 0);
  EXPECT_TRUE(after.passed) << format_verify_report(after, positions_only());
  EXPECT_LT(after.worst_gouge_mm, 1e-4);
  // The default (six basins) finds B by itself: the check has nothing to correct there.
  const PositionReport plain = Planner(*surface, kTorus).plan_position(Vec2(0, 0));
  EXPECT_EQ(plain.corrections, 0);
  EXPECT_NEAR(plain.position.drop_z, checked.positions[0].drop_z, 1e-6);
}

TEST(FinalCheck, ATurnPastAMissedSecondContactIsTurnedBackAndVerifies) {
  // P on bump A under the ring at +x; a narrow bump C under the far side, between samples. Turning
  // positive lowers the far side: with one start per search the circular rays' search misses C's
  // basin and turns the tool into it; the check turns it back to where C stops it.
  const Part part = test::part_of_face(std::make_shared<test::BumpField>(
      Vec2(-12, -10), Vec2(10, 10), std::vector<test::Bump>{{Vec2(6.5, 0), 1.0, 0.8}, {Vec2(-8.75, 0.25), 0.9, 0.3}},
      6.0));
  const std::unique_ptr<PartSurface> surface = planner_surface(part, 3.0);
  PlanOptions checked;
  checked.starts_per_search = 1;
  checked.sense = TiltSense::Positive;
  PlanOptions unchecked = checked;
  unchecked.check_poses = false;
  Toolpath over, back;
  over.positions.push_back(Planner(*surface, kTorus, unchecked).plan_position(Vec2(0, 0)).position);
  const PositionReport r = Planner(*surface, kTorus, checked).plan_position(Vec2(0, 0));
  back.positions.push_back(r.position);
  const VerifyReport before = verify_toolpath(over, part, kTorus, positions_only());
  const VerifyReport after = verify_toolpath(back, part, kTorus, positions_only());
  EXPECT_GT(before.worst_gouge_mm, 0.1) << "without the check the tool turns into C";
  EXPECT_GT(r.corrections, 0);
  EXPECT_LT(r.position.tilt_deg, over.positions[0].tilt_deg - 0.5) << "turned back";
  EXPECT_GT(r.position.tilt_deg, 0);
  ASSERT_EQ(r.position.status, ContactStatus::TwoContacts) << "C is the second contact";
  ASSERT_TRUE(r.position.p2);
  EXPECT_LT((r.position.p2->head<2>() - Vec2(-8.75, 0.25)).norm(), 1.0) << "on C";
  EXPECT_TRUE(after.passed) << format_verify_report(after, positions_only());
  EXPECT_LT(after.worst_gouge_mm, 1e-4);
}

}  // namespace
}  // namespace vcrf
