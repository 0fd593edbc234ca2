// Machine files: the test machines and the examples in docs/machines/ are read; bad files are refused
// with a message naming the problem.
#include <gtest/gtest.h>

#include "post/test_machines.h"
#include "vcrf/error.h"
#include "vcrf/post/machine.h"

namespace vcrf {
namespace {

std::string refusal(const std::string& text) {
  try {
    (void)machine_from_json(text, "m.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(MachineFile, TestMachinesAreRead) {
  const Machine m = test::test_machine(KinematicFamily::HeadTableBC);
  EXPECT_EQ(m.family, KinematicFamily::HeadTableBC);
  EXPECT_EQ(m.head_pivot_length_mm, 180.0);
  EXPECT_EQ(m.tool_length_mm, 95.5);
  EXPECT_EQ(m.limits.tilt.max, 120.0);
  EXPECT_EQ(m.linear_decimals, 7);
  EXPECT_FALSE(m.rapid_feed_mm_per_min);
}

TEST(MachineFile, PlungeFeedIsOptionalAndPositive) {
  EXPECT_FALSE(test::test_machine(KinematicFamily::TableTableAC).plunge_feed_mm_per_min);
  const std::string text = test::machine_json(KinematicFamily::TableTableAC);
  const Machine m = machine_from_json(
      replaced(text, "\"cut_mm_per_min\": 800", "\"cut_mm_per_min\": 800, \"plunge_mm_per_min\": 250"), "m.json");
  EXPECT_EQ(m.plunge_feed_mm_per_min, 250.0);
  EXPECT_NE(refusal(replaced(text, "\"cut_mm_per_min\": 800", "\"cut_mm_per_min\": 800, \"plunge_mm_per_min\": 0"))
                .find("plunge_mm_per_min"),
            std::string::npos);
}

TEST(MachineFile, ExampleMachinesAreRead) {
  const Machine ac = read_machine(VCRF_SOURCE_DIR "/docs/machines/trunnion-ac.json");
  EXPECT_EQ(ac.family, KinematicFamily::TableTableAC);
  const Machine ht = read_machine(VCRF_SOURCE_DIR "/docs/machines/head-table-bc.json");
  EXPECT_EQ(ht.family, KinematicFamily::HeadTableBC);
}

TEST(MachineFile, BadFilesAreRefusedByName) {
  const std::string good = test::machine_json(KinematicFamily::TableTableAC);
  EXPECT_EQ(refusal(good), "(accepted)");
  EXPECT_NE(refusal(replaced(good, "table-table-ac", "table-table-xy")).find("unknown kinematic family \"table-table-xy\""),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("tool_length_mm": 95.5,)", "")).find("missing key \"tool_length_mm\""),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, "95.5", "\"nan\"")).find("\"tool_length_mm\" must be a number"), std::string::npos);
  EXPECT_NE(refusal(replaced(good, "95.5", "NaN")).find("malformed JSON"), std::string::npos);
  EXPECT_NE(refusal(replaced(good, "95.5", "-1")).find("\"tool_length_mm\" must be positive"), std::string::npos);
  EXPECT_NE(refusal(replaced(good, "[12.5, -20.25, 140.0]", "[12.5, -20.25]")).find("\"part_origin_mm\" must be [x, y, z]"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("A": [-120, 120])", R"("B": [-120, 120])")).find("unknown key \"B\""),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("A": [-120, 120])", R"("A": [120, -120])")).find("min must not exceed max"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("tilt_axis_point_mm")", R"("head_pivot_length_mm": 3, "tilt_axis_point_mm")"))
                .find("unknown key \"head_pivot_length_mm\""),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("safe_z_mm": 900)", R"("safe_z_mm": 9000)")).find("\"safe_z_mm\" is outside the Z limits"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, R"("linear_decimals": 7)", R"("linear_decimals": 2.5)")).find("\"linear_decimals\""),
            std::string::npos);
  EXPECT_NE(refusal(replaced(good, "800", "1e999")).find("m.json"), std::string::npos);
  EXPECT_NE(refusal("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_THROW((void)read_machine("/nonexistent/machine.json"), InputError);
}

}  // namespace
}  // namespace vcrf
