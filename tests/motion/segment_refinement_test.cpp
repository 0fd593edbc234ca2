// Refinement of a cutting segment on the paper's surfaces: the axis rule holds after it (by halving and
// by blending where the second contact jumps), the motion between refined neighbours is free of gouges
// by the independent verifier, a plane gains nothing, and the result is the same on any thread.
#include "motion/segment_refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "vcrf/error.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

const auto kAcceptAll = [](const ToolPosition&) { return true; };

/// The cut positions of one pass along y at x, the paper's forward step.
std::vector<ToolPosition> pass_at(const Planner& planner, double x, double y0 = 0, double y1 = 150, double step = 2) {
  std::vector<ToolPosition> out;
  for (double y = y0; y <= y1 + 1e-9; y += step) {
    out.push_back(planner.plan_position(Vec2(x, y)).position);
    out.back().index = static_cast<int>(out.size());
  }
  return out;
}

double turn(const ToolPosition& a, const ToolPosition& b) { return std::atan2(a.axis.cross(b.axis).norm(), a.axis.dot(b.axis)) / kDeg; }

int steps_over(const std::vector<ToolPosition>& s, double deg) {
  int n = 0;
  for (size_t k = 1; k < s.size(); ++k) n += turn(s[k - 1], s[k]) > deg;
  return n;
}

/// The poses of the planned motion (tip linear, axis nlerp) between neighbours, at s = 1/8, 3/8, 5/8,
/// 7/8: not the refinement's own samples (1/4, 1/2, 3/4).
Toolpath motion_poses(const std::vector<std::vector<ToolPosition>>& segments) {
  Toolpath path;
  for (const auto& seg : segments) {
    for (size_t k = 1; k < seg.size(); ++k) {
      for (int j = 1; j < 8; j += 2) {
        const double s = j / 8.0;
        ToolPosition p;
        p.tip = (1 - s) * seg[k - 1].tip + s * seg[k].tip;
        p.axis = ((1 - s) * seg[k - 1].axis + s * seg[k].axis).normalized();
        path.positions.push_back(p);
      }
    }
  }
  return path;
}

VerifyOptions micrometre() {
  VerifyOptions vo;
  vo.tolerance_mm = 1e-3;
  return vo;
}

TEST(SegmentRefinement, ConcaveSurfaceKeepsEveryAxisStepWithinTheLimitByBlending) {
  const BezierPatch patch = paper_surface("concave");
  const PatchSurface surface(patch, 1.0);
  const Planner planner(surface, kTorus);
  std::vector<ToolPosition> worst;
  for (double x = 0; x <= 150; x += 18) {
    std::vector<ToolPosition> pass = pass_at(planner, x);
    if (steps_over(pass, 5) > steps_over(worst, 5)) worst = std::move(pass);
  }
  ASSERT_GT(steps_over(worst, 5), 0) << "the paper's concave surface has a pass with steps over 5 deg";
  const SegmentRefinementOptions opt;
  const RefinedSegment r = refine_segment(planner, worst, opt, kAcceptAll);
  const SegmentRefinementReport& rep = r.report;
  EXPECT_GT(rep.largest_axis_step_before_deg, 5);
  EXPECT_LE(rep.largest_axis_step_after_deg, opt.max_axis_step_deg + 1e-9);
  EXPECT_GT(rep.blended, 0);
  EXPECT_EQ(rep.splits, 0);
  ASSERT_EQ(r.segments.size(), 1u);
  const auto& out = r.segments[0];
  EXPECT_EQ(static_cast<int>(out.size()), rep.positions_out);
  EXPECT_EQ(rep.positions_out, rep.positions_in + rep.added_for_axis + rep.added_for_chord);
  int blended = 0, given_up = 0;
  for (size_t k = 0; k < out.size(); ++k) {
    blended += out[k].status == ContactStatus::Blended;
    if (k > 0) {
      EXPECT_LE(turn(out[k - 1], out[k]), opt.max_axis_step_deg + 1e-9) << "step " << k;
      EXPECT_GE((out[k].footprint - out[k - 1].footprint).norm(), opt.min_forward_step_mm - 1e-12);
      EXPECT_GT(out[k].footprint.y(), out[k - 1].footprint.y()) << "in order along the pass";
    }
  }
  EXPECT_EQ(blended, rep.blended);
  // Blending only turns back towards 0 about the pseudo-insert axis: the same sense, no more than
  // planned, and P kept.
  for (const ToolPosition& p : out) {
    const ToolPosition planned = planner.plan_position(p.footprint).position;
    EXPECT_GE(p.tilt_deg * planned.tilt_deg, 0);
    EXPECT_LE(std::abs(p.tilt_deg), std::abs(planned.tilt_deg) + 1e-12);
    ASSERT_TRUE(p.p1);
    EXPECT_EQ(*p.p1, *planned.p1);
  }
  for (const ToolPosition& p : worst) given_up += p.status == ContactStatus::TwoContacts;
  EXPECT_LE(rep.second_contacts_given_up, rep.blended);
  EXPECT_LE(rep.second_contacts_given_up, given_up) << "only positions planned with two contacts give one up";
  // Positions and motion are gouge-free.
  Toolpath positions;
  positions.positions = out;
  const VerifyReport at = verify_toolpath(positions, patch, kTorus, micrometre());
  EXPECT_TRUE(at.passed) << format_verify_report(at, micrometre());
  const VerifyReport between = verify_toolpath(motion_poses(r.segments), patch, kTorus, micrometre());
  EXPECT_EQ(between.gouging, 0) << format_verify_report(between, micrometre());
  EXPECT_LE(rep.largest_chord_gouge_after_mm, 0.5e-3);
  EXPECT_EQ(rep.steps_material_left, 0) << "the floor's tightened limits leave the chord within the tolerance";
  EXPECT_LE(rep.largest_chord_excess_after_mm, 1e-3);
  EXPECT_EQ(rep.steps_unchecked, 0);
}

TEST(SegmentRefinement, ConvexSurfaceMotionHoldsTheChordalTolerance) {
  const BezierPatch patch = paper_surface("convex");
  const PatchSurface surface(patch, 1.0);
  const Planner planner(surface, kTorus);
  const std::vector<ToolPosition> pass = pass_at(planner, 72, 30, 120);
  const VerifyReport before = verify_toolpath(motion_poses({pass}), patch, kTorus, micrometre());
  EXPECT_GT(before.gouging, 0) << "the straight motion between 2 mm positions gouges the convex surface";
  EXPECT_GT(before.worst_gouge_mm, 1e-3);
  const RefinedSegment r = refine_segment(planner, pass, {}, kAcceptAll);
  EXPECT_GT(r.report.added_for_chord, 0);
  EXPECT_EQ(r.report.splits, 0);
  ASSERT_EQ(r.segments.size(), 1u);
  EXPECT_LE(r.report.largest_chord_gouge_after_mm, 0.5e-3);
  EXPECT_LE(r.report.largest_chord_excess_after_mm, 1e-3);
  const VerifyReport after = verify_toolpath(motion_poses(r.segments), patch, kTorus, micrometre());
  EXPECT_EQ(after.gouging, 0) << format_verify_report(after, micrometre());
  EXPECT_LE(after.worst_gouge_mm, 1e-3);
  // No finer than it needs: about one midpoint per 2 mm step (0.44 um of gouge at 1 mm).
  EXPECT_LE(r.report.added_for_chord, 3 * static_cast<int>(pass.size()));
}

TEST(SegmentRefinement, APlaneGainsNoPositions) {
  const BezierPatch plane({{Vec3(-60, -60, 0), Vec3(-60, 60, 6)}, {Vec3(60, -60, 12), Vec3(60, 60, 18)}});
  const PatchSurface surface(plane, 1.0);
  const Planner planner(surface, kTorus);
  const std::vector<ToolPosition> pass = pass_at(planner, 5, -30, 30);
  const RefinedSegment r = refine_segment(planner, pass, {}, kAcceptAll);
  EXPECT_EQ(r.report.added_for_axis, 0);
  EXPECT_EQ(r.report.added_for_chord, 0);
  EXPECT_EQ(r.report.blended, 0);
  EXPECT_EQ(r.report.splits, 0);
  ASSERT_EQ(r.segments.size(), 1u);
  ASSERT_EQ(r.segments[0].size(), pass.size());
  for (size_t k = 0; k < pass.size(); ++k) EXPECT_EQ(r.segments[0][k].tip, pass[k].tip);
  EXPECT_LT(r.report.largest_chord_gouge_after_mm, 1e-6);
  EXPECT_LT(r.report.largest_chord_excess_after_mm, 1e-6);
}

TEST(SegmentRefinement, ARefusedMidpointSplitsTheSegment) {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  const Planner planner(surface, kTorus);
  const std::vector<ToolPosition> pass = pass_at(planner, 72);
  int asked = 0;
  const auto refuse_beyond_100 = [&](const ToolPosition& p) {
    ++asked;
    return p.footprint.y() < 100;
  };
  const RefinedSegment r = refine_segment(planner, pass, {}, refuse_beyond_100);
  EXPECT_GT(r.report.splits_not_accepted, 0);
  EXPECT_EQ(r.report.splits, r.report.splits_not_accepted + r.report.splits_for_gouge);
  EXPECT_EQ(static_cast<int>(r.segments.size()), r.report.splits + 1);
  EXPECT_EQ(asked, r.report.added_for_axis + r.report.added_for_chord + r.report.splits_not_accepted);
  for (const auto& seg : r.segments) {
    ASSERT_FALSE(seg.empty());
    for (const ToolPosition& p : seg) {
      const bool input = std::any_of(pass.begin(), pass.end(), [&](const ToolPosition& q) { return q.footprint == p.footprint; });
      EXPECT_TRUE(input || p.footprint.y() < 100) << "only accepted positions are inserted";
    }
  }
}

TEST(SegmentRefinement, SameResultOnAnyThread) {
  const PatchSurface surface(paper_surface("concave"), 1.0);
  const Planner planner(surface, kTorus);
  const std::vector<ToolPosition> a = pass_at(planner, 36), b = pass_at(planner, 108);
  const RefinedSegment ra = refine_segment(planner, a, {}, kAcceptAll), rb = refine_segment(planner, b, {}, kAcceptAll);
  RefinedSegment ta, tb;
  std::thread t1([&] { ta = refine_segment(planner, a, {}, kAcceptAll); });
  std::thread t2([&] { tb = refine_segment(planner, b, {}, kAcceptAll); });
  t1.join();
  t2.join();
  const auto same = [](const RefinedSegment& x, const RefinedSegment& y) {
    if (x.segments.size() != y.segments.size()) return false;
    for (size_t s = 0; s < x.segments.size(); ++s) {
      if (x.segments[s].size() != y.segments[s].size()) return false;
      for (size_t k = 0; k < x.segments[s].size(); ++k)
        if (x.segments[s][k].tip != y.segments[s][k].tip || x.segments[s][k].axis != y.segments[s][k].axis) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(ra, ta));
  EXPECT_TRUE(same(rb, tb));
}

TEST(SegmentRefinement, ASinglePositionIsItsOwnSegmentAndANonCutIsRefused) {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  const Planner planner(surface, kTorus);
  const std::vector<ToolPosition> one = pass_at(planner, 72, 70, 70);
  const RefinedSegment r = refine_segment(planner, one, {}, kAcceptAll);
  ASSERT_EQ(r.segments.size(), 1u);
  ASSERT_EQ(r.segments[0].size(), 1u);
  EXPECT_EQ(r.segments[0][0].tip, one[0].tip);
  std::vector<ToolPosition> with_lift = pass_at(planner, 72, 70, 74);
  with_lift[1].kind = PositionKind::Lift;
  EXPECT_THROW((void)refine_segment(planner, with_lift, {}, kAcceptAll), InputError);
  EXPECT_TRUE(refine_segment(planner, {}, {}, kAcceptAll).segments.empty());
}

TEST(SegmentRefinement, RefusesBadOptions) {
  SegmentRefinementOptions o;
  o.max_axis_step_deg = 0;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.min_forward_step_mm = -1;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.chord_tolerance_mm = std::nan("");
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.jump_ratio = 1;
  EXPECT_THROW(validate(o), InputError);
}

}  // namespace
}  // namespace vcrf
