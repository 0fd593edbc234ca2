// Inverse then forward kinematics give back the pose, for every family: in memory, and through the
// written G-code text. Solution choice, C unwrapping across +-180 degrees, and the C singularity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "post/gcode_reader.h"
#include "post/machine_replay.h"
#include "post/test_machines.h"
#include "vcrf/post/gcode.h"
#include "vcrf/post/kinematics.h"

namespace vcrf {
namespace {

constexpr double kRad = std::numbers::pi / 180;

Vec3 axis_from(double tilt_rad, double azimuth_rad) {
  return {std::sin(tilt_rad) * std::cos(azimuth_rad), std::sin(tilt_rad) * std::sin(azimuth_rad), std::cos(tilt_rad)};
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// Random axes within 110 degrees of the C axis (limits are +-120), the near-singular tilts, and a
/// run of azimuths across +-180 degrees; tips in a 300 mm box.
std::vector<ToolPose> test_poses() {
  std::mt19937 rng(20240607);
  std::uniform_real_distribution<double> tilt(0, 110 * kRad), azimuth(-std::numbers::pi, std::numbers::pi),
      coord(-150, 150);
  std::vector<ToolPose> poses;
  for (int i = 0; i < 400; ++i) poses.push_back({Vec3(coord(rng), coord(rng), coord(rng) + 150), axis_from(tilt(rng), azimuth(rng))});
  for (double t : {0.0, 1e-12, 1e-9, 1e-8, 1e-7, 2e-7, 1e-6, 1e-4})
    for (double az : {0.3, -2.8}) poses.push_back({Vec3(10, 20, 30), axis_from(t, az)});
  for (int k = 0; k <= 40; ++k) poses.push_back({Vec3(5.0 * k, -3, 40), axis_from(35 * kRad, (160.0 + k) * kRad)});
  return poses;
}

class EveryFamily : public ::testing::TestWithParam<KinematicFamily> {};

TEST_P(EveryFamily, ForwardOfInverseIsThePose) {
  const Machine m = test::test_machine(GetParam());
  MachineAxes previous{0, 0, 0, 0, 0};
  for (const ToolPose& pose : test_poses()) {
    const InverseKinematicsResult ik = inverse_kinematics(m, pose, previous);
    ASSERT_TRUE(ik.axes) << ik.failure;
    const ToolPose back = forward_kinematics(m, *ik.axes);
    EXPECT_LT((back.tip - pose.tip).norm(), 1e-9);
    EXPECT_LT(angle_between(back.axis, pose.axis), 2 * kCAxisSingularTiltRad + 1e-12);
    previous = *ik.axes;
  }
}

TEST_P(EveryFamily, WrittenGcodeGivesBackTheToolpath) {
  const Machine m = test::test_machine(GetParam());
  // Each random pose is a pass of its own (the planned motion between two random axes can leave the
  // tilt limits, and the head cannot retract along an axis near horizontal: those up to 60 degrees);
  // the run across C = +-180 degrees is one pass.
  Toolpath path;
  const std::vector<ToolPose> poses = test_poses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const bool run = i + 41 >= poses.size();
    if (!run && std::acos(poses[i].axis.z()) > 60 * kRad) continue;
    ToolPosition p;
    p.pass = run ? 100000 : static_cast<int>(i);
    p.index = static_cast<int>(path.positions.size());
    p.tip = poses[i].tip;
    p.axis = poses[i].axis;
    path.positions.push_back(p);
  }
  // Each position is a record (found in order; subdivision adds intermediate poses between them).
  const test::Replay r = test::replay(m, path, toolpath_to_gcode(path, Cutter{}, m), false, 1e-6, 1e-6);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  ASSERT_EQ(r.row_record.size(), path.positions.size());
  for (std::size_t j = 1; j < r.records.size(); ++j)  // C takes the turn nearest: never half a turn between records
    EXPECT_LE(std::abs(r.records[j].axes.c_deg - r.records[j - 1].axes.c_deg), 180.0 + 1e-6) << "record " << j;
}

TEST_P(EveryFamily, CrossingCPlusMinus180HasNoTurnJump) {
  const Machine m = test::test_machine(GetParam());
  MachineAxes previous{0, 0, 0, 0, 0};
  double first_c = NAN;
  for (int k = 0; k <= 60; ++k) {  // azimuth 150 .. 210 degrees, one degree apart
    const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(0, 0, 50), axis_from(30 * kRad, (150.0 + k) * kRad)}, previous);
    ASSERT_TRUE(ik.axes);
    if (k > 0) {
      EXPECT_NEAR(std::abs(ik.axes->c_deg - previous.c_deg), 1.0, 1e-9) << "step " << k;
      EXPECT_NEAR(ik.axes->tilt_deg, previous.tilt_deg, 1e-9) << "step " << k;
    } else {
      first_c = ik.axes->c_deg;
    }
    previous = *ik.axes;
  }
  EXPECT_NEAR(std::abs(previous.c_deg - first_c), 60.0, 1e-9);  // C ran on past 180, it did not wrap
}

TEST_P(EveryFamily, AxisAlongCKeepsThePreviousC) {
  const Machine m = test::test_machine(GetParam());
  const MachineAxes previous{0, 0, 0, 10, 47.5};
  for (double t : {0.0, 1e-12, 1e-9, 0.5e-7}) {
    const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(1, 2, 3), axis_from(t, 2.0)}, previous);
    ASSERT_TRUE(ik.axes);
    EXPECT_TRUE(ik.singular) << t;
    EXPECT_EQ(ik.axes->c_deg, 47.5) << t;
    EXPECT_LT(std::abs(ik.axes->tilt_deg), 1e-5) << t;
  }
  EXPECT_FALSE(inverse_kinematics(m, {Vec3(1, 2, 3), axis_from(1e-6, 2.0)}, previous).singular);
}

/// The two rotary solutions of one axis: the one found from (30, 0), and its twin (-t, c + 180).
std::pair<MachineAxes, MachineAxes> both_solutions(const Machine& m, const Vec3& axis) {
  const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(0, 0, 0), axis}, {0, 0, 0, 30, 0});
  EXPECT_TRUE(ik.axes);
  MachineAxes twin = linear_axes_for(m, Vec3(0, 0, 0), -ik.axes->tilt_deg, ik.axes->c_deg + 180);
  EXPECT_LT(angle_between(forward_kinematics(m, twin).axis, axis), 1e-12);
  return {*ik.axes, twin};
}

TEST_P(EveryFamily, ChoosesTheSolutionNearestThePrevious) {
  const Machine m = test::test_machine(GetParam());
  const Vec3 axis = axis_from(40 * kRad, 1.0);
  const auto [one, twin] = both_solutions(m, axis);
  for (const MachineAxes& near : {one, twin}) {
    const MachineAxes previous{0, 0, 0, 0.75 * near.tilt_deg, near.c_deg + 5};
    const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(0, 0, 0), axis}, previous);
    ASSERT_TRUE(ik.axes);
    EXPECT_NEAR(ik.axes->tilt_deg, near.tilt_deg, 1e-9);
    EXPECT_NEAR(ik.axes->c_deg, near.c_deg, 1e-9);
  }
}

TEST_P(EveryFamily, OnlyTheSolutionWithinTheTiltLimitsIsTaken) {
  Machine m = test::test_machine(GetParam());
  const Vec3 axis = axis_from(40 * kRad, 1.0);
  const auto [one, twin] = both_solutions(m, axis);
  m.limits.tilt = twin.tilt_deg < 0 ? AxisRange{-10, 120} : AxisRange{-120, 10};
  const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(0, 0, 0), axis}, twin);
  ASSERT_TRUE(ik.axes);
  EXPECT_NEAR(ik.axes->tilt_deg, one.tilt_deg, 1e-9);  // the tool was at the twin, but it is outside the limits
  m.limits.tilt = {-30, 30};
  const InverseKinematicsResult none = inverse_kinematics(m, {Vec3(0, 0, 0), axis}, {0, 0, 0, 0, 0});
  EXPECT_FALSE(none.axes);
  EXPECT_NE(none.failure.find(std::string(1, tilt_axis_letter(m.family)) + " = 40"), std::string::npos) << none.failure;
}

TEST_P(EveryFamily, CIsKeptWithinItsLimits) {
  Machine m = test::test_machine(GetParam());
  m.limits.c = {0, 360};
  MachineAxes previous{0, 0, 0, 30, 5};
  const InverseKinematicsResult ik = inverse_kinematics(m, {Vec3(0, 0, 0), axis_from(30 * kRad, 0.4)}, previous);
  ASSERT_TRUE(ik.axes);
  EXPECT_TRUE(m.limits.c.contains(ik.axes->c_deg));
  EXPECT_LT((forward_kinematics(m, *ik.axes).axis - axis_from(30 * kRad, 0.4)).norm(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Families, EveryFamily,
                         ::testing::Values(KinematicFamily::TableTableAC, KinematicFamily::TableTableBC,
                                           KinematicFamily::HeadTableBC),
                         [](const ::testing::TestParamInfo<KinematicFamily>& family) {
                           std::string s(to_string(family.param));
                           std::erase(s, '-');
                           return s;
                         });

// The rotation senses written down in docs/post-processing.md, checked on one pose each.
TEST(Kinematics, RotationSensesAreTheDocumentedOnes) {
  // A/C table: A = +90 turns the part's +Y onto machine +Z, so the tool (machine +Z) lies along part +Y:
  // R_X(-90) z = (0, 1, 0).
  const Machine ac = test::test_machine(KinematicFamily::TableTableAC);
  EXPECT_LT((forward_kinematics(ac, {0, 0, 0, 90, 0}).axis - Vec3(0, 1, 0)).norm(), 1e-12);
  // B/C table: R_Y(-90) z = (-1, 0, 0).
  const Machine bc = test::test_machine(KinematicFamily::TableTableBC);
  EXPECT_LT((forward_kinematics(bc, {0, 0, 0, 90, 0}).axis - Vec3(-1, 0, 0)).norm(), 1e-12);
  // B head: R_Y(90) z = (1, 0, 0); C = 90 then turns it by -90 in the part: (0, -1, 0).
  const Machine ht = test::test_machine(KinematicFamily::HeadTableBC);
  EXPECT_LT((forward_kinematics(ht, {0, 0, 0, 90, 0}).axis - Vec3(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((forward_kinematics(ht, {0, 0, 0, 90, 90}).axis - Vec3(0, -1, 0)).norm(), 1e-12);
}

TEST(Kinematics, HeadPivotLengthMovesTheGaugePointOnTheArc) {
  // X Y Z fixed, the B pivot stays where it is (Lp above X Y Z): tilting B by 90 degrees swings the tip,
  // Lp + L below the pivot, to Lp + L beside it (towards -X) at the pivot's height.
  const Machine m = test::test_machine(KinematicFamily::HeadTableBC);
  const ToolPose upright = forward_kinematics(m, {0, 0, 0, 0, 0});
  const ToolPose tilted = forward_kinematics(m, {0, 0, 0, 90, 0});
  const double reach = m.head_pivot_length_mm + m.tool_length_mm;
  EXPECT_LT((tilted.tip - upright.tip - Vec3(-reach, 0, reach)).norm(), 1e-9);
}

}  // namespace
}  // namespace vcrf
