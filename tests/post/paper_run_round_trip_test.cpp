// The paper's convex run, planned, then written as G-code for both example machines of docs/machines and
// as APT CL data, and read back: forward kinematics of every written cut record gives back the planned
// tip and axis (to 1e-6 mm / rad at 9 decimals; to the rounding of the file's own 4 decimals), and every
// GOTO gives back the tip and axis to its printed digits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "post/gcode_reader.h"
#include "post/machine_replay.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/post/apt.h"
#include "vcrf/post/gcode.h"
#include "vcrf/post/kinematics.h"
#include "vcrf/post/machine.h"

namespace vcrf {
namespace {

const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

const Toolpath& paper_run() {
  static const Toolpath path = [] {
    const PatchSurface surface(paper_surface("convex"), 1.0);
    return Planner(surface, kTorus).plan(make_footprint(paper_footprint()));
  }();
  return path;
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// Largest tip (mm) and axis (rad) errors of the G-code's records of the toolpath's rows (found in
/// order among the records, subdivision's intermediate poses between them) against the rows.
std::pair<double, double> gcode_round_trip(const Machine& machine) {
  const Toolpath& path = paper_run();
  const test::Replay r = test::replay(machine, path, toolpath_to_gcode(path, kTorus, machine), false, 1e-2, 1e-3);
  EXPECT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_EQ(r.row_record.size(), path.positions.size());
  double tip = 0, axis = 0;
  for (std::size_t i = 0; i < r.row_record.size(); ++i) {
    const ToolPose back = forward_kinematics(machine, r.records[r.row_record[i]].axes);
    tip = std::max(tip, (back.tip - path.positions[i].tip).norm());
    axis = std::max(axis, angle_between(back.axis, path.positions[i].axis));
  }
  return {tip, axis};
}

class ExampleMachine : public ::testing::TestWithParam<const char*> {
 protected:
  Machine machine() const { return read_machine(std::string(VCRF_SOURCE_DIR) + "/docs/machines/" + GetParam()); }
};

TEST_P(ExampleMachine, PaperRunGivesBackEveryPoseAtNineDecimals) {
  Machine m = machine();
  m.linear_decimals = 9, m.angular_decimals = 9;
  const auto [tip, axis] = gcode_round_trip(m);
  EXPECT_LT(tip, 1e-6);
  EXPECT_LT(axis, 1e-6);
}

TEST_P(ExampleMachine, PaperRunGivesBackEveryPoseToTheFilesRounding) {
  const Machine m = machine();
  const auto [tip, axis] = gcode_round_trip(m);
  // Half a unit of the last digit on each axis: linear directly, angular through the arms between the
  // rotary axes and the tip (at most the pivot, the tool and the part's reach, well under 1 m).
  const double linear = 0.5 * std::pow(10.0, -m.linear_decimals);
  const double angular = 0.5 * std::pow(10.0, -m.angular_decimals) * std::numbers::pi / 180;
  EXPECT_LT(axis, 2 * angular + 1e-12);
  EXPECT_LT(tip, 2 * linear + 2 * angular * 1000);
}

TEST_P(ExampleMachine, PaperRunHoldsTheMotionWithOneSolutionPerPass) {
  // On head-table-bc.json the C limit of +-360 used to force the other solution in mid-pass (a G1 block
  // moving X by 310 mm, B changing sign and C turning 179 degrees): now each pass keeps one continuous
  // solution and the machine's joint-linear blocks stay within 0.01 mm of the planned motion.
  const Machine m = machine();
  const Toolpath& path = paper_run();
  const GcodeProgram program = post_gcode(path, kTorus, m, {});
  const test::Replay r = test::replay(m, path, program.text, false, 1e-2, 1e-3);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  EXPECT_EQ(r.solution_changes, 0);
  EXPECT_LE(r.tip_mm, 0.01 + 1e-6);
  EXPECT_LE(r.axis_rad, 0.1 * std::numbers::pi / 180 + 1e-8);
  EXPECT_TRUE(program.report.warnings.empty());
  EXPECT_GT(program.report.blocks_added, 0);
  for (std::size_t j = 1; j < r.records.size(); ++j)  // no C step over 90 degrees in a feed block
    if (r.records[j].g == 1 && r.records[j - 1].g == 1) {
      EXPECT_LE(std::abs(r.records[j].axes.c_deg - r.records[j - 1].axes.c_deg), 90.0) << j;
    }
}

INSTANTIATE_TEST_SUITE_P(DocsMachines, ExampleMachine, ::testing::Values("trunnion-ac.json", "head-table-bc.json"));

TEST(PaperRunApt, EveryGotoGivesBackTheTipAndAxis) {
  const Toolpath& path = paper_run();
  const AptOptions options;
  const std::string apt = toolpath_to_apt(path, kTorus, options);
  const double printed = 0.5 * std::pow(10.0, -options.decimals) + 1e-12;  // half the last digit
  std::istringstream lines(apt);
  std::string line;
  std::vector<std::array<double, 6>> gotos;
  while (std::getline(lines, line)) {
    if (line.rfind("GOTO/", 0) != 0) continue;
    std::array<double, 6> v{};
    std::istringstream fields(line.substr(5));
    for (double& x : v) {
      std::string f;
      std::getline(fields, f, ',');
      x = std::stod(f);
    }
    gotos.push_back(v);
  }
  // Each position's GOTO, in order, among the retract and approach records around each pass.
  std::size_t k = 0;
  int matched = 0;
  for (const ToolPosition& p : path.positions) {
    while (k < gotos.size()) {
      const auto& g = gotos[k++];
      const Vec3 tip(g[0], g[1], g[2]), axis(g[3], g[4], g[5]);
      if ((tip - p.tip).norm() < 1e-3 && angle_between(axis.normalized(), p.axis) < 1e-3) {
        EXPECT_LE((tip - p.tip).cwiseAbs().maxCoeff(), printed);
        EXPECT_LE((axis - p.axis).cwiseAbs().maxCoeff(), printed);
        ++matched;
        break;
      }
    }
  }
  EXPECT_EQ(matched, static_cast<int>(path.positions.size()));
}

}  // namespace
}  // namespace vcrf
