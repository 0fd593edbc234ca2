// The orientation policies (vcrf/orientation_policy.h, docs/scallop.md "Orientation policies") against
// closed forms: on a plane both roll back to the tool flat on it, with P across the feed (across-feed)
// or along it (curvature-matched) from the axis; in a trough along the feed across-feed reaches the two
// contacts of the stadium-shaped cross section, 2 Ro rho / (rho - Ri) apart across the feed, and
// curvature-matched stops where the tool's cross-feed curvature equals the trough's, leant by
// asin(Ro / (rho - Ri)). Every policy pose on the paper's patches (and each retilted back) passes the
// independent verifier.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/height_field_surface.h"
#include "vcrf/error.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

PlanOptions policy_options(OrientationPolicy policy, Vec2 feed) {
  PlanOptions opt;
  opt.drop_tolerance_mm = 1e-6;
  opt.tilt_tolerance_deg = 1e-5;
  opt.orientation = {policy, feed};
  return opt;
}

/// z = c + mx x + my y: rises along both the feed (y) and across it.
test::HeightField sloped_plane(double mx, double my, double c) {
  return {[=](double x, double y) { return c + mx * x + my * y; }, [=](double, double) { return Vec2(mx, my); },
          [](double, double) { return Eigen::Matrix2d::Zero().eval(); }};
}

struct PlaneCase {
  OrientationPolicy policy;
  double along, across;  // where P lies from the tip, in units of Ro, along the feed and across it
};

class OnASlopedPlane : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(OnASlopedPlane, RollsFlatWithPOnThePolicysSide) {
  const PlaneCase c = GetParam();
  const double mx = 0.1, my = 0.2;
  const test::HeightFieldSurface surface(sloped_plane(mx, my, 5), Vec2(-40, -40), Vec2(40, 40), 0.7);
  const Vec2 feed(0, 1);
  const Planner planner(surface, kTorus, policy_options(c.policy, feed));
  const ToolPosition p = planner.plan_position(Vec2(1, 2)).position;
  ASSERT_TRUE(p.p1);
  const Vec3 n = Vec3(-mx, -my, 1).normalized();
  EXPECT_TRUE(p.status == ContactStatus::TwoContacts || p.status == ContactStatus::LimitedAtP) << to_string(p.status);
  EXPECT_LT(angle_between(p.axis, n), 1e-4 * kDeg) << "the roll ends flat on the plane";
  // Flat on the plane, the tip lies on it and P on the bottom ring, Ro from the tip.
  EXPECT_NEAR((p.tip - Vec3(p.tip.x(), p.tip.y(), 5 + mx * p.tip.x() + my * p.tip.y())).norm(), 0, 1e-6);
  const Vec3 f(0, 1, 0);
  const Vec3 along = (f - f.dot(n) * n).normalized(), across = along.cross(n);
  const Vec3 d = *p.p1 - p.tip;
  EXPECT_NEAR(d.dot(along), c.along * kTorus.ro, 1e-6);
  EXPECT_NEAR(d.dot(across), c.across * kTorus.ro, 1e-6);
  // Turned back to tilt 0 it is the dropped pose, leant from the normal by the policy's lean.
  const ToolPosition dropped = planner.retilted(p, 0);
  EXPECT_NEAR(angle_between(dropped.axis, n), 10 * kDeg, 1e-9);
  EXPECT_NEAR((*dropped.p1 - *p.p1).norm(), 0, 0);
}

INSTANTIATE_TEST_SUITE_P(Policies, OnASlopedPlane,
                         ::testing::Values(PlaneCase{OrientationPolicy::AcrossFeed, 0, 1},
                                           PlaneCase{OrientationPolicy::CurvatureMatched, 1, 0}));

TEST(OnASlopedPlane, PapersFrameTurnsTowardsTheSlope) {
  // The contrast: the vertical drop's P lies uphill of the axis, along the gradient (0.1, 0.2), so the
  // paper's tilt plane is the one through the slope, whatever the feed.
  const test::HeightFieldSurface surface(sloped_plane(0.1, 0.2, 5), Vec2(-40, -40), Vec2(40, 40), 0.7);
  const Planner planner(surface, kTorus, policy_options(OrientationPolicy::Paper, Vec2(0, 1)));
  const ToolPosition p = planner.plan_position(Vec2(1, 2)).position;
  ASSERT_TRUE(p.p1);
  const Vec2 d = (*p.p1 - p.tip).head<2>().normalized();
  EXPECT_NEAR(d.x(), 0.1 / std::hypot(0.1, 0.2), 1e-3);
  EXPECT_NEAR(d.y(), 0.2 / std::hypot(0.1, 0.2), 1e-3);
}

/// A trough of radius rho along x (the feed), its axis at z = zc.
constexpr double kRho = 100, kZc = 150;

TEST(InATroughAlongTheFeed, AcrossFeedReachesTheStadiumsTwoContacts) {
  const test::HeightFieldSurface surface(test::cylinder_along_x(0, kZc, kRho, -1), Vec2(-40, -45), Vec2(40, 45), 0.7);
  const Planner planner(surface, kTorus, policy_options(OrientationPolicy::AcrossFeed, Vec2(1, 0)));
  for (double fy : {-6.0, 0.0, 4.0}) {
    const ToolPosition p = planner.plan_position(Vec2(2, fy)).position;
    ASSERT_EQ(p.status, ContactStatus::TwoContacts) << to_string(p.status) << " at y " << fy;
    ASSERT_TRUE(p.p1 && p.p2);
    for (const Vec3& q : {*p.p1, *p.p2}) EXPECT_NEAR(std::hypot(q.y(), q.z() - kZc), kRho, 1e-9);
    EXPECT_NEAR(p.p1->x(), p.p2->x(), 1e-5) << "Q lies straight across the feed from P";
    // The insert centres O1, O2 (2 Ro apart) on the circle of radius rho - Ri: the contacts beyond them
    // are 2 rho sin(gamma) apart, sin(gamma) = Ro / (rho - Ri); the axis points at the trough's axis.
    const double width = 2 * kRho * kTorus.ro / (kRho - kTorus.ri);
    EXPECT_NEAR((*p.p1 - *p.p2).norm(), width, 1e-5);
    const Vec3 centre = p.tip + kTorus.ri * p.axis;
    EXPECT_LT(angle_between(p.axis, Vec3(centre.x(), 0, kZc) - centre), 1e-6);
    // Within the drop's settling of its axis (1e-7 rad, oriented_drop.cpp).
    EXPECT_NEAR(p.axis.x(), 0, 1e-6) << "the roll is about an axis along the feed";
  }
}

TEST(InATroughAlongTheFeed, CurvatureMatchedLeansByTheMatchingAngle) {
  const test::HeightFieldSurface surface(test::cylinder_along_x(0, kZc, kRho, -1), Vec2(-40, -45), Vec2(40, 45), 0.7);
  const Planner planner(surface, kTorus, policy_options(OrientationPolicy::CurvatureMatched, Vec2(1, 0)));
  const double lean = std::asin(kTorus.ro / (kRho - kTorus.ri));
  for (double fy : {-6.0, 0.0, 4.0}) {
    const ToolPosition p = planner.plan_position(Vec2(2, fy)).position;
    EXPECT_EQ(p.status, ContactStatus::LimitedAtP) << to_string(p.status) << " at y " << fy << " p1 " << p.p1->transpose()
        << " p2 " << p.p2.value_or(Vec3::Zero()).transpose() << " tilt " << p.tilt_deg;
    const Vec3 n = (Vec3(p.p1->x(), 0, kZc) - *p.p1).normalized();  // the trough's normal at P, up
    EXPECT_NEAR(angle_between(p.axis, n), lean, 1e-6) << "at y " << fy;
    EXPECT_NEAR(p.axis.dot(n.cross(Vec3::UnitX())), 0, 1e-6) << "leant along the feed only";
    EXPECT_GT(p.axis.x(), 0) << "towards +feed: P lies ahead of the axis";
  }
}

TEST(OrientationPolicies, RefuseTheFullGridAndAZeroFeed) {
  const test::HeightFieldSurface surface(sloped_plane(0, 0, 0), Vec2(-40, -40), Vec2(40, 40), 1);
  PlanOptions opt = policy_options(OrientationPolicy::AcrossFeed, Vec2(0, 1));
  opt.strategy = PlanStrategy::FullGrid;
  EXPECT_THROW({ const Planner planner(surface, kTorus, opt); }, InputError);
  opt = policy_options(OrientationPolicy::CurvatureMatched, Vec2(0, 0));
  EXPECT_THROW({ const Planner planner(surface, kTorus, opt); }, InputError);
}

// Every pose of a policy run on the paper's patches, each turned back halfway and to tilt 0 (the pose
// dropped along the policy's axis), passes the independent verifier; P lies on the policy's side.
class PolicyOnPaperSurface : public ::testing::TestWithParam<std::tuple<const char*, OrientationPolicy>> {};

TEST_P(PolicyOnPaperSurface, EveryPoseAndItsRetiltIsGougeFree) {
  const auto [name, policy] = GetParam();
  const BezierPatch patch = paper_surface(name);
  const PatchSurface surface(patch, 1.0);
  PlanOptions opt;
  opt.orientation = {policy, Vec2(0, 1)};
  const Planner planner(surface, kTorus, opt);
  FootprintSpec spec = paper_footprint();
  spec.across_start = 36, spec.across_end = 108, spec.side_step = 36;
  spec.along_start = 20, spec.along_end = 130, spec.forward_step = 10;
  spec.lifts = false;
  Toolpath path = planner.plan(make_footprint(spec));
  int two = 0, cut = 0;
  double worst_off = 0;
  // How far P's direction from the axis may lie off the policy's: the rule leans from the normal where
  // the tool landed the time before (kRuleRefits), which turns a little over the move.
  constexpr double kFrameOff = 0.01;
  const std::size_t planned = path.positions.size();
  for (std::size_t k = 0; k < planned; ++k) {
    const ToolPosition& p = path.positions[k];
    if (p.kind != PositionKind::Cut || !p.p1) continue;
    ++cut;
    if (p.status == ContactStatus::TwoContacts) ++two;
    // The frame the tilt turned in: P lies across the feed from the axis (across-feed) or along it
    // (curvature-matched), in the tangent plane at P, so the tilt rolls about an axis along the feed or
    // across it.
    const ToolPosition dropped = planner.retilted(p, 0);
    const Vec3 c0 = dropped.tip + kTorus.ri * dropped.axis, d = *p.p1 - c0;
    const Vec3 e = (d - d.dot(dropped.axis) * dropped.axis).normalized();
    const Vec3 n = (c0 + kTorus.ro * e - *p.p1).normalized();
    const Vec3 along = (Vec3::UnitY() - n.y() * n).normalized();
    const double off = policy == OrientationPolicy::AcrossFeed ? e.dot(along) : e.dot(along.cross(n));
    EXPECT_LT(std::abs(off), kFrameOff) << "at " << p.footprint.transpose();
    worst_off = std::max(worst_off, std::abs(off));
    if (p.tilt_deg != 0) path.positions.push_back(planner.retilted(p, 0.5 * p.tilt_deg));
    path.positions.push_back(dropped);
  }
  EXPECT_EQ(cut, 3 * 12);
  VerifyOptions vo;
  vo.check_motion = false;
  vo.tolerance_mm = 1e-3;
  const VerifyReport report = verify_toolpath(path, patch, kTorus, vo);
  EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
  EXPECT_LT(report.worst_gouge_mm, 1e-5);
  std::printf("%s %s: %d of %d cut positions with two contacts; P's direction off the policy's by %.2e at most\n",
              name, to_string(policy), two, cut, worst_off);
}

INSTANTIATE_TEST_SUITE_P(
    SurfacesAndPolicies, PolicyOnPaperSurface,
    ::testing::Combine(::testing::Values("convex", "concave", "saddle"),
                       ::testing::Values(OrientationPolicy::AcrossFeed, OrientationPolicy::CurvatureMatched)));

}  // namespace
}  // namespace vcrf
