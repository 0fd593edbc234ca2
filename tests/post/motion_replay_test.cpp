// The posts as the machine sees them: the written G-code read back, every feed block interpolated in
// joints at interior points (or, with RTCP, tip linear and rotaries in joints), through forward
// kinematics, against the planned motion between the toolpath rows the block lies between; one
// continuous rotary solution per cutting segment; a split the limits force retracts, warns and
// re-approaches; inverse-time F values against the block's tip length and the feed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "post/machine_replay.h"
#include "post/test_machines.h"
#include "vcrf/error.h"
#include "vcrf/post/apt.h"
#include "vcrf/post/gcode.h"

namespace vcrf {
namespace {

constexpr double kRad = std::numbers::pi / 180;

Vec3 axis_from(double tilt_deg, double azimuth_deg) {
  const double t = tilt_deg * kRad, a = azimuth_deg * kRad;
  return {std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t)};
}

ToolPosition row(int pass, PositionKind kind, const Vec3& tip, const Vec3& axis) {
  ToolPosition p;
  p.pass = pass;
  p.kind = kind;
  p.status = is_link(kind) ? ContactStatus::Link : ContactStatus::TwoContacts;
  p.tip = tip;
  p.footprint = tip.head<2>();
  p.axis = axis.normalized();
  return p;
}

using Cuts = std::vector<std::pair<Vec3, Vec3>>;  // tip, axis

/// Segments joined by links as the motion model has them: rapid and approach on the first cut's axis
/// (30 and 3 mm above it), the cuts, a retract 30 mm along the last cut's axis.
Toolpath linked_toolpath(const std::vector<Cuts>& segments) {
  Toolpath t;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const int pass = static_cast<int>(s);
    const auto& [tip0, axis0] = segments[s].front();
    t.positions.push_back(row(pass, PositionKind::Rapid, tip0 + 30 * axis0.normalized(), axis0));
    t.positions.push_back(row(pass, PositionKind::Approach, tip0 + 3 * axis0.normalized(), axis0));
    for (const auto& [tip, axis] : segments[s]) t.positions.push_back(row(pass, PositionKind::Cut, tip, axis));
    const auto& [tip1, axis1] = segments[s].back();
    t.positions.push_back(row(pass, PositionKind::Retract, tip1 + 30 * axis1.normalized(), axis1));
  }
  int index = 0, pass = -1;
  for (ToolPosition& p : t.positions) {
    if (p.pass != pass) pass = p.pass, index = 0;
    p.index = index++;
  }
  return t;
}

/// A wavy cut along x: tilt 20..35 degrees, the azimuth swinging by 120 degrees.
Cuts wavy_cut(double y) {
  Cuts c;
  for (int i = 0; i <= 40; ++i) {
    const double x = -40 + 2.0 * i;
    c.push_back({{x, y, 20 + 5 * std::sin(x / 10)}, axis_from(27.5 + 7.5 * std::sin(x / 7), -60 + 3.0 * i)});
  }
  return c;
}

/// The axis passing 0.06 degrees from the C axis: C must turn by half a turn near the middle.
Cuts near_vertical_cut(double y) {
  Cuts c;
  for (int i = 0; i <= 30; ++i) {
    const double x = -30 + 2.0 * i;
    c.push_back({{x, y, 15}, Vec3(0.01 * x, 0.001, 1)});
  }
  return c;
}

/// A cut with one row exactly along C between rows tilted in directions 90 degrees apart.
Cuts through_vertical_cut(double y) {
  Cuts c;
  for (int i = 0; i <= 10; ++i) {
    const double x = -10 + 2.0 * i;
    const Vec3 axis = i < 5 ? axis_from(2.0 * (5 - i), 0) : i == 5 ? Vec3(0, 0, 1) : axis_from(2.0 * (i - 5), 90);
    c.push_back({{x, y, 18}, axis});
  }
  return c;
}

/// The axis at 30 degrees turning about C by `sweep_deg` along the cut.
Cuts sweeping_cut(double sweep_deg, int rows = 60) {
  Cuts c;
  for (int i = 0; i <= rows; ++i) {
    const double u = static_cast<double>(i) / rows;
    c.push_back({{-30 + 60 * u, 5, 20}, axis_from(30, sweep_deg * u)});
  }
  return c;
}

Toolpath mixed_toolpath() { return linked_toolpath({wavy_cut(-20), near_vertical_cut(0), through_vertical_cut(20)}); }

/// The slack of the read-back check on top of the tolerance: the check is the post's own, on the
/// same rounded numbers; only the parse and the denser interior points differ.
constexpr double kSlackMm = 1e-6, kSlackRad = 1e-8;

void expect_holds_the_motion(const Machine& m, const Toolpath& path, const GcodeOptions& o) {
  const GcodeProgram program = post_gcode(path, Cutter{}, m, o);
  const test::Replay r = test::replay(m, path, program.text, o.rtcp);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_GT(r.feed_blocks, 0);
  EXPECT_LE(r.tip_mm, o.linearisation_tolerance_mm + kSlackMm) << m.name;
  EXPECT_LE(r.axis_rad, o.axis_tolerance_deg * kRad + kSlackRad) << m.name;
  EXPECT_EQ(r.solution_changes, 0);
  EXPECT_LE(program.report.largest_tip_deviation_mm, o.linearisation_tolerance_mm);
  EXPECT_LE(program.report.largest_axis_deviation_deg, o.axis_tolerance_deg);
  EXPECT_GT(program.report.blocks_added, 0);
  EXPECT_TRUE(program.report.warnings.empty()) << program.report.warnings.front();
}

class EveryFamilyReplay : public ::testing::TestWithParam<KinematicFamily> {};

TEST_P(EveryFamilyReplay, JointLinearBlocksHoldThePlannedMotion) {
  expect_holds_the_motion(test::test_machine(GetParam()), mixed_toolpath(), {});
}

TEST_P(EveryFamilyReplay, TighterToleranceAddsBlocksAndHolds) {
  GcodeOptions tight;
  tight.linearisation_tolerance_mm = 0.002;
  tight.axis_tolerance_deg = 0.02;
  expect_holds_the_motion(test::test_machine(GetParam()), mixed_toolpath(), tight);
  const Machine m = test::test_machine(GetParam());
  EXPECT_GT(post_gcode(mixed_toolpath(), Cutter{}, m, tight).report.blocks_added,
            post_gcode(mixed_toolpath(), Cutter{}, m, {}).report.blocks_added);
}

TEST_P(EveryFamilyReplay, WithoutSubdivisionTheMachineWouldLeaveTheMotion) {
  // The oracle can fail: the rows alone (one block per row pair) leave the planned motion by far more.
  const Machine m = test::test_machine(GetParam());
  GcodeOptions loose;
  loose.linearisation_tolerance_mm = 1e6;
  loose.axis_tolerance_deg = 1e6;
  const test::Replay r = test::replay(m, mixed_toolpath(), post_gcode(mixed_toolpath(), Cutter{}, m, loose).text, false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_GT(r.tip_mm, 0.05);
}

TEST_P(EveryFamilyReplay, RtcpHoldsTheTipAndTheAxis) {
  GcodeOptions rtcp;
  rtcp.rtcp = true;
  const Machine m = test::test_machine(GetParam());
  const Toolpath planned = mixed_toolpath();
  const GcodeProgram p = post_gcode(planned, Cutter{}, m, rtcp);
  EXPECT_NE(p.text.find("\nG43.4 H1\n"), std::string::npos);
  EXPECT_NE(p.text.find("\nG49\nM30"), std::string::npos);
  // X Y Z are the tip: the first cut row is written as its tip.
  const test::Replay r = test::replay(m, planned, p.text, true);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  const ToolPosition& first_cut = planned.positions[2];
  const test::GcodeMotion& rec = r.records[r.row_record[2]];
  EXPECT_NEAR(rec.axes.x, first_cut.tip.x(), 1e-6);
  EXPECT_NEAR(rec.axes.z, first_cut.tip.z(), 1e-6);
  EXPECT_LE(r.tip_mm, 1e-6);  // the controller moves the tip on the line; the records are on it
  EXPECT_LE(r.axis_rad, rtcp.axis_tolerance_deg * kRad + kSlackRad);
  // Fewer blocks than without RTCP: only the axis needs them.
  EXPECT_LT(p.report.blocks_added, post_gcode(planned, Cutter{}, m, {}).report.blocks_added);
}

TEST_P(EveryFamilyReplay, InverseTimeFeedIsOneOverTheBlockMinutes) {
  GcodeOptions o;
  o.inverse_time = true;
  const Machine m = test::test_machine(GetParam());
  const std::string text = post_gcode(mixed_toolpath(), Cutter{}, m, o).text;
  EXPECT_NE(text.find("\nG93\n"), std::string::npos);
  EXPECT_NE(text.find("\nG94\nM30"), std::string::npos);
  const std::vector<test::GcodeMotion> records = test::read_gcode_motions(text);
  int checked = 0;
  for (std::size_t j = 1; j < records.size(); ++j) {
    const test::GcodeMotion& r = records[j];
    if (r.g == 0) {
      EXPECT_FALSE(r.inverse_time) << "a rapid in G93";
      continue;
    }
    ASSERT_TRUE(r.inverse_time) << "a feed block in G94";
    const double length = (forward_kinematics(m, r.axes).tip - forward_kinematics(m, records[j - 1].axes).tip).norm();
    if (length < 1e-3) continue;  // a C turn in place: timed by the gauge point
    const double minutes = length / m.cut_feed_mm_per_min;
    EXPECT_NEAR(r.feed, 1 / minutes, 1e-4 + 1e-6 / minutes) << "record " << j;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST_P(EveryFamilyReplay, NearTheCAxisCTurnsInPlaceNotAcrossTheBlock) {
  // The row exactly along C keeps the C before it; the next row, 2 degrees away, needs C turned by a
  // quarter turn. Inside the block the turn is taken at the vertical end: records at the same tip with
  // C stepping, none of them turning C by more than a few degrees, and the motion held.
  const Machine m = test::test_machine(GetParam());
  const Toolpath path = linked_toolpath({through_vertical_cut(0)});
  const GcodeProgram p = post_gcode(path, Cutter{}, m, {});
  const test::Replay r = test::replay(m, path, p.text, false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  const std::size_t vertical = r.row_record[2 + 5], next = r.row_record[2 + 6];
  int in_place = 0;
  double largest_step = 0;
  for (std::size_t j = vertical; j < next; ++j) {
    const Vec3 tip_a = forward_kinematics(m, r.records[j].axes).tip, tip_b = forward_kinematics(m, r.records[j + 1].axes).tip;
    const double turn = std::abs(r.records[j + 1].axes.c_deg - r.records[j].axes.c_deg);
    largest_step = std::max(largest_step, turn);
    if ((tip_a - tip_b).norm() < 1e-5 && turn > 0.1) ++in_place;
  }
  EXPECT_GT(in_place, 3);
  EXPECT_LT(largest_step, 10);
  EXPECT_NEAR(std::abs(r.records[next].axes.c_deg - r.records[vertical].axes.c_deg), 90, 1e-6);
  EXPECT_LE(r.tip_mm, 0.01 + kSlackMm);
  EXPECT_LE(r.axis_rad, 0.1 * kRad + kSlackRad);
}

INSTANTIATE_TEST_SUITE_P(Families, EveryFamilyReplay,
                         ::testing::Values(KinematicFamily::TableTableAC, KinematicFamily::TableTableBC,
                                           KinematicFamily::HeadTableBC));

/// A head-table whose C travels 400 degrees ([-200, 200]) and whose B takes both signs.
Machine limited_c_head() {
  Machine m = test::test_machine(KinematicFamily::HeadTableBC);
  m.limits.c = {-200, 200};
  m.name = "limited C head";
  return m;
}

TEST(SegmentSolution, ASweepAcrossTheCLimitKeepsOneSolution) {
  // C sweeps 300 degrees: starting at C = 0 (nearest to the start) it would reach -300 and flip to
  // the other solution mid-cut; the whole segment fits only on the other branch, so it is taken.
  const Machine m = limited_c_head();
  const Toolpath path = linked_toolpath({sweeping_cut(300)});
  const GcodeProgram p = post_gcode(path, Cutter{}, m, {});
  EXPECT_TRUE(p.report.warnings.empty());
  const test::Replay r = test::replay(m, path, p.text, false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_EQ(r.solution_changes, 0);
  EXPECT_LE(r.tip_mm, 0.01 + kSlackMm);
  // Every record from the approach to the retract: one tilt sign, C within the limits and continuous.
  const double sign = r.records[r.row_record[1]].axes.tilt_deg;
  for (std::size_t j = r.row_record[1]; j <= r.row_record.back(); ++j) {
    EXPECT_GT(r.records[j].axes.tilt_deg * sign, 0) << j;
    EXPECT_TRUE(m.limits.c.contains(r.records[j].axes.c_deg)) << j;
    if (j > r.row_record[1]) {
      EXPECT_LT(std::abs(r.records[j].axes.c_deg - r.records[j - 1].axes.c_deg), 10) << j;
    }
  }
}

TEST(SegmentSolution, ASweepNoSolutionHoldsIsSplitWithARetractAWarningAndAReapproach) {
  const Machine m = limited_c_head();
  const Toolpath path = linked_toolpath({sweeping_cut(500)});  // 500 degrees of C: more than its 400
  const GcodeProgram p = post_gcode(path, Cutter{}, m, {});
  ASSERT_EQ(p.report.warnings.size(), 1u);
  EXPECT_EQ(p.report.segment_splits, 1);
  const std::string& w = p.report.warnings.front();
  EXPECT_NE(w.find("pass 0 index "), std::string::npos) << w;
  EXPECT_NE(w.find("retract to safe Z, turn, re-approach"), std::string::npos) << w;
  EXPECT_EQ(w.find("NOT made"), std::string::npos) << w;  // the cut resumes where it was left
  // The split is also a comment in the program, with no parenthesis inside it (that would end it).
  std::istringstream lines(p.text);
  int split_comments = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("(split:", 0) == 0) ++split_comments;
    if (!line.empty() && line.front() == '(') {
      EXPECT_EQ(line.find_first_of("()", 1), line.size() - 1) << line;
    }
  }
  EXPECT_EQ(split_comments, 1);
  const test::Replay r = test::replay(m, path, p.text, false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_EQ(r.solution_changes, 0);
  EXPECT_LE(r.tip_mm, 0.01 + kSlackMm);
  // Between the first and the last cut: one climb to the safe Z, the turn there, one descent.
  int at_safe_z = 0;
  for (std::size_t j = r.row_record[2]; j < r.row_record[r.row_record.size() - 2]; ++j)
    if (r.records[j].g == 0 && std::abs(r.records[j].axes.z - m.safe_z_mm) < 1e-6) ++at_safe_z;
  EXPECT_EQ(at_safe_z, 3);  // the retract, the rotaries turning, the point above the re-approach
}

TEST(SegmentSolution, NoSolutionAtAllIsRefusedNamingTheRow) {
  Machine m = limited_c_head();
  m.limits.tilt = {-20, 20};
  try {
    (void)post_gcode(linked_toolpath({sweeping_cut(30)}), Cutter{}, m, {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pass 0 index 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no rotary solution within the limits: B = 30"), std::string::npos) << e.what();
  }
}

TEST(MotionKinds, CutsAtTheCutFeedTheFirstCutAtThePlungeFeedLinksAsRapids) {
  const Machine m = machine_from_json(
      test::machine_json(KinematicFamily::TableTableAC).replace(
          test::machine_json(KinematicFamily::TableTableAC).find("\"cut_mm_per_min\": 800"), 21,
          "\"cut_mm_per_min\": 800, \"plunge_mm_per_min\": 200"),
      "plunge machine");
  const Toolpath path = linked_toolpath({wavy_cut(0), wavy_cut(15)});
  const std::string text = post_gcode(path, Cutter{}, m, {}).text;
  const test::Replay r = test::replay(m, path, text, false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  for (std::size_t i = 0; i < path.positions.size(); ++i) {
    const ToolPosition& p = path.positions[i];
    const test::GcodeMotion& rec = r.records[r.row_record[i]];
    if (is_link(p.kind)) {
      EXPECT_EQ(rec.g, 0) << i;
    } else {
      EXPECT_EQ(rec.g, 1) << i;
      const bool first = path.positions[i - 1].kind == PositionKind::Approach;
      EXPECT_DOUBLE_EQ(rec.feed, first ? 200 : 800) << i;
    }
  }
  // Between the segments the tool goes through the safe Z: retract row, safe Z, turn, above, rapid row.
  const std::size_t retract = r.row_record[2 + 41], next_rapid = r.row_record[2 + 41 + 1];
  EXPECT_EQ(next_rapid - retract, 4u);
  EXPECT_DOUBLE_EQ(r.records[retract + 1].axes.z, m.safe_z_mm);
}

TEST(MotionKinds, AptFollowsTheKindsAndGoesThroughTheSafeHeight) {
  AptOptions o;
  o.cut_feed_mm_per_min = 800;
  o.plunge_feed_mm_per_min = 200;
  o.safe_z_mm = 100;
  const std::string cl = toolpath_to_apt(linked_toolpath({wavy_cut(0), wavy_cut(15)}), Cutter{}, o);
  std::size_t rapids = 0, plunges = 0, cuts = 0, gotos = 0;
  for (std::size_t at = cl.find("RAPID\n"); at != std::string::npos; at = cl.find("RAPID\n", at + 1)) ++rapids;
  for (std::size_t at = cl.find("FEDRAT/200"); at != std::string::npos; at = cl.find("FEDRAT/200", at + 1)) ++plunges;
  for (std::size_t at = cl.find("FEDRAT/800"); at != std::string::npos; at = cl.find("FEDRAT/800", at + 1)) ++cuts;
  for (std::size_t at = cl.find("GOTO/"); at != std::string::npos; at = cl.find("GOTO/", at + 1)) ++gotos;
  // Per segment: safe height, rapid, approach, retract, safe height are RAPIDs; one plunge, one cut feed.
  EXPECT_EQ(rapids, 2u * 5);
  EXPECT_EQ(plunges, 2u);
  EXPECT_EQ(cuts, 2u);
  EXPECT_EQ(gotos, 2u * (41 + 5));
}

TEST(Options, NonPositiveTolerancesAreRefused) {
  GcodeOptions o;
  o.linearisation_tolerance_mm = 0;
  EXPECT_THROW((void)post_gcode(mixed_toolpath(), Cutter{}, test::test_machine(KinematicFamily::HeadTableBC), o), InputError);
  o = {};
  o.axis_tolerance_deg = NAN;
  EXPECT_THROW((void)post_gcode(mixed_toolpath(), Cutter{}, test::test_machine(KinematicFamily::HeadTableBC), o), InputError);
}

}  // namespace
}  // namespace vcrf
