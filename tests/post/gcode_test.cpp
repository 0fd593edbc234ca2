// G-code: whole programs for a tiny toolpath against golden files, the retract and re-entry between
// passes, feeds, and the refusals that name the position and the axis.
#include <gtest/gtest.h>

#include "post/gcode_reader.h"
#include "post/golden_file.h"
#include "post/machine_replay.h"
#include "post/test_machines.h"
#include "post/tiny_toolpath.h"
#include "vcrf/error.h"
#include "vcrf/post/gcode.h"

namespace vcrf {
namespace {

/// A plain A/C trunnion: every rotary axis through the machine origin, the part origin there too.
Machine plain_trunnion() {
  return machine_from_json(R"({"name": "plain trunnion", "family": "table-table-ac", "tool_length_mm": 100,
      "tilt_axis_point_mm": [0, 0, 0], "c_axis_point_mm": [0, 0, 0], "part_origin_mm": [0, 0, 0],
      "limits": {"X": [-500, 500], "Y": [-500, 500], "Z": [-500, 500], "A": [-90, 90], "C": [-720, 720]},
      "feeds": {"cut_mm_per_min": 500}, "spindle_rpm": 1000, "safe_z_mm": 300,
      "number_format": {"linear_decimals": 3, "angular_decimals": 3}})",
                           "plain trunnion");
}

/// A B head 150 mm from pivot to gauge point on a C table at (100, 50), moving at 5000 mm/min between passes.
Machine plain_head_table() {
  return machine_from_json(R"({"name": "plain head-table", "family": "head-table-bc", "tool_length_mm": 100,
      "head_pivot_length_mm": 150, "c_axis_point_mm": [100, 50, 0], "part_origin_mm": [100, 50, 0],
      "limits": {"X": [-500, 500], "Y": [-500, 500], "Z": [-500, 500], "B": [-90, 90], "C": [-360, 360]},
      "feeds": {"cut_mm_per_min": 500, "rapid_mm_per_min": 5000}, "safe_z_mm": 300,
      "number_format": {"linear_decimals": 3, "angular_decimals": 3}})",
                           "plain head-table");
}

TEST(Gcode, TinyToolpathOnATrunnionMatchesTheGoldenFile) {
  EXPECT_EQ(toolpath_to_gcode(test::tiny_toolpath(), Cutter{}, plain_trunnion()), test::golden("tiny_trunnion_ac.nc"));
}

TEST(Gcode, TinyToolpathOnAHeadTableMatchesTheGoldenFile) {
  EXPECT_EQ(toolpath_to_gcode(test::tiny_toolpath(), Cutter{}, plain_head_table()), test::golden("tiny_head_table_bc.nc"));
}

TEST(Gcode, PassesAreJoinedByARetractARotationAndAnApproachAtSafeZ) {
  const Machine m = plain_trunnion();
  const Toolpath path = test::tiny_toolpath();
  const test::Replay r = test::replay(m, path, toolpath_to_gcode(path, Cutter{}, m), false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  const auto& moves = r.records;
  // G0 Z, then per pass: G0 rotaries, G0 above the first row, G1 down to it, the rows (with the
  // intermediate poses of subdivision between them), G0 retract.
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{2}, r.row_record[3] + 1, r.row_record[3] + 2,
                        r.row_record[3] + 3, r.row_record.back() + 1}) {
    EXPECT_EQ(moves[i].g, 0) << i;
    EXPECT_DOUBLE_EQ(moves[i].axes.z, m.safe_z_mm) << i;
  }
  EXPECT_EQ(r.row_record[0], 3u);
  EXPECT_EQ(r.row_record[4], r.row_record[3] + 4);
  EXPECT_EQ(moves.size(), r.row_record.back() + 2);
  // The retract after pass 0 and the approach of pass 1 share the safe Z; the approach is straight above
  // the first position of pass 1 (a vertical lift: table-table moves only Z along the tool axis).
  EXPECT_DOUBLE_EQ(moves[r.row_record[4] - 1].axes.x, moves[r.row_record[4]].axes.x);
  EXPECT_DOUBLE_EQ(moves[r.row_record[4] - 1].axes.y, moves[r.row_record[4]].axes.y);
  EXPECT_EQ(moves[r.row_record[4]].g, 1);
  // Pass 1 is vertical throughout: nothing to subdivide there.
  EXPECT_EQ(r.row_record[6] - r.row_record[4], 2u);
}

TEST(Gcode, CTurnsAtTheSafeZNotBesideThePart) {
  // The vertical lift opening pass 0 leaves C free: it takes the C of the first tilted position (90 on
  // the head-table), so the turn happens in the rotaries-only record at the safe Z.
  const Toolpath path = test::tiny_toolpath();
  const Machine m = plain_head_table();
  const test::Replay r = test::replay(m, path, toolpath_to_gcode(path, Cutter{}, m), false);
  ASSERT_TRUE(r.problem.empty()) << r.problem;
  const auto& moves = r.records;
  EXPECT_DOUBLE_EQ(moves[1].axes.c_deg, 90);                // rotaries only, at the safe Z
  EXPECT_DOUBLE_EQ(moves[r.row_record[0]].axes.c_deg, 90);  // the lift
  EXPECT_DOUBLE_EQ(moves[r.row_record[1]].axes.c_deg, 90);  // the first cut, tilted
  EXPECT_DOUBLE_EQ(moves[r.row_record[1]].axes.tilt_deg, 36.87);
}

TEST(Gcode, PositionOutsideTheLinearLimitsIsRefusedNamingPositionAndAxis) {
  Machine m = plain_trunnion();
  m.limits.y = {-40, 40};
  try {
    (void)toolpath_to_gcode(test::tiny_toolpath(), Cutter{}, m);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pass 0 index 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Y = 48 mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Y limits [-40, 40]"), std::string::npos) << e.what();
  }
}

TEST(Gcode, PositionWithNoRotarySolutionInLimitsIsRefusedNamingTheAxis) {
  Machine m = plain_trunnion();
  m.limits.tilt = {-20, 20};
  try {
    (void)toolpath_to_gcode(test::tiny_toolpath(), Cutter{}, m);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pass 0 index 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no rotary solution within the limits: A = 36.8"), std::string::npos) << e.what();
  }
}

TEST(Gcode, RetractOutsideTheLimitsIsRefused) {
  Machine m = plain_head_table();
  m.limits.x = {-500, 45};
  EXPECT_THROW((void)toolpath_to_gcode(test::tiny_toolpath(), Cutter{}, m), InputError);
}

}  // namespace
}  // namespace vcrf
