// Regression tests for the hostile probe's findings (issue 10) outside the mesh readers: each named
// after what the probe did, each asserting the refusal's message or the bounded, correct result.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "post/tiny_toolpath.h"
#include "simulate/tool_lower_sheet.h"
#include "vcrf/error.h"
#include "vcrf/post/gcode.h"
#include "vcrf/post/machine.h"
#include "vcrf/surface_io.h"
#include "vcrf/toolpath_io.h"

namespace vcrf {
namespace {

template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::filesystem::path temp_file(const std::string& name, const std::string& contents) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("vcrf_hostile_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(file, std::ios::binary) << contents;
  return file;
}

// ---- surface JSON -----------------------------------------------------------------------------------

TEST(HostileInput, BezierWithCoordinatesNear1e300IsRefused) {
  // Planned, then the verifier met infinite squared distances and dereferenced a null nearest point.
  const std::string msg = refusal([] {
    (void)parse_bezier_json(R"({"type": "bezier", "control_points": [[[0,0,0],[1e300,0,0]],[[0,1,0],[1,1,1e300]]]})", "far.json");
  });
  EXPECT_NE(msg.find("control_points[0][1] is too far out"), std::string::npos) << msg;
  EXPECT_NE(msg.find("overflow"), std::string::npos) << msg;
}

// ---- toolpath files ---------------------------------------------------------------------------------

std::string json_toolpath_with_pass(const std::string& pass) {
  return R"({"positions": [{"pass": )" + pass + R"(, "index": 0, "kind": "cut", "status": "two-contacts",
      "footprint": [0, 0], "tip": [0, 0, 0], "axis": [0, 0, 1], "drop_z": 0, "tilt_deg": 0, "p1": null, "p2": null}]})";
}

TEST(HostileInput, JsonToolpathPass1e20IsRefusedNotCoerced) {
  const auto file = temp_file("pass.json", json_toolpath_with_pass("1e20"));
  const std::string msg = refusal([&] { (void)read_toolpath(file); });
  std::filesystem::remove(file);
  EXPECT_NE(msg.find("field 'pass' must be an integer from"), std::string::npos) << msg;
}

TEST(HostileInput, JsonToolpathFractionalOrTextPassIsRefused) {
  for (const std::string pass : {"2.5", "\"3\"", "-3000000000"}) {
    const auto file = temp_file("pass2.json", json_toolpath_with_pass(pass));
    const std::string msg = refusal([&] { (void)read_toolpath(file); });
    std::filesystem::remove(file);
    EXPECT_NE(msg.find("field 'pass' must be an integer"), std::string::npos) << pass << ": " << msg;
  }
}

TEST(HostileInput, JsonToolpathIntegralPassIsRead) {
  const auto file = temp_file("pass3.json", json_toolpath_with_pass("7"));
  const Toolpath path = read_toolpath(file);
  std::filesystem::remove(file);
  ASSERT_EQ(path.positions.size(), 1u);
  EXPECT_EQ(path.positions[0].pass, 7);
}

TEST(HostileInput, CsvToolpathIsStreamedAndStillChecked) {
  // read_toolpath reads a CSV line by line; an error still names its line.
  std::string text = toolpath_csv_header() + "\n";
  for (int i = 0; i < 1000; ++i) text += "0," + std::to_string(i) + ",cut,0,0,0,0,0,0,0,1,0,0,,,,,,\n";
  text += "0,1000,cut,0,0,0,0,0,0,0,1,0,0,,,,,\n";  // 18 fields
  const auto file = temp_file("stream.csv", text);
  const std::string msg = refusal([&] { (void)read_toolpath(file); });
  std::filesystem::remove(file);
  EXPECT_NE(msg.find(":1002: expected 19 fields, found 18"), std::string::npos) << msg;
}

// ---- machine files and G-code comments --------------------------------------------------------------

std::string machine_named(const std::string& name_json) {
  return R"({"name": )" + name_json + R"(, "family": "table-table-ac", "tool_length_mm": 100,
      "tilt_axis_point_mm": [0, 0, 0], "c_axis_point_mm": [0, 0, 0], "part_origin_mm": [0, 0, 0],
      "limits": {"X": [-500, 500], "Y": [-500, 500], "Z": [-500, 500], "A": [-90, 90], "C": [-720, 720]},
      "feeds": {"cut_mm_per_min": 500}, "safe_z_mm": 300})";
}

TEST(HostileInput, MachineNameWithANewlineIsRefused) {
  // The probe's name "x\nM30\n%" wrote an end of program into the G-code's first comment.
  const std::string msg = refusal([] { (void)machine_from_json(machine_named(R"("x\nM30\n%")"), "m.json"); });
  EXPECT_NE(msg.find("\"name\" must be one line"), std::string::npos) << msg;
}

TEST(HostileInput, MachineNameWithParenthesesCannotNestTheGcodeComment) {
  const Machine m = machine_from_json(machine_named(R"("mill (left) ) M30 (")"), "m.json");
  const std::string gcode = toolpath_to_gcode(test::tiny_toolpath(), Cutter{CutterKind::Torus, 6.7, 6.0}, m);
  const std::string first_comment = gcode.substr(gcode.find('('), gcode.find('\n', gcode.find('(')) - gcode.find('('));
  EXPECT_EQ(first_comment, "(vcrf 5-axis program, machine mill [left] ] M30 [, family table-table-ac)");
  for (std::size_t at = 0, end; (end = gcode.find('\n', at)) != std::string::npos; at = end + 1) {
    const std::string line = gcode.substr(at, end - at);
    if (line.empty() || line[0] != '(') continue;
    // A comment line holds exactly one opening and one closing parenthesis, the last character.
    EXPECT_EQ(std::count(line.begin(), line.end(), '('), 1) << line;
    EXPECT_EQ(std::count(line.begin(), line.end(), ')'), 1) << line;
    EXPECT_EQ(line.back(), ')') << line;
  }
}

TEST(HostileInput, SafeZBelowThePartIsRefusedAtPostTime) {
  // safe_z_mm 150 with a 100 mm tool: a vertical tip at safe Z is at 50 mm, the tiny toolpath cuts at 80.
  std::string text = machine_named(R"("low")");
  text.replace(text.find("\"safe_z_mm\": 300"), 16, "\"safe_z_mm\": 150");
  const Machine m = machine_from_json(text, "m.json");
  const std::string msg = refusal([&] { (void)toolpath_to_gcode(test::tiny_toolpath(), Cutter{CutterKind::Torus, 6.7, 6.0}, m); });
  EXPECT_NE(msg.find("\"safe_z_mm\" is below the part"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pass 0 index 0"), std::string::npos) << msg;
}

// ---- floating-point loops ---------------------------------------------------------------------------

TEST(HostileInput, EntryIntoAToolLiftedFarUpTerminatesAtTheSameHeight) {
  // entry_z's march stopped moving once its step fell below the spacing of doubles at z (tips ~1000 mm
  // up): verify --simulate, export and plot never finished.
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  for (double lift : {0.0, 1000.0, 1e5, 1e7}) {
    const simulate::Pose pose{0.3, -0.2, lift + 6.0, 0.28, 0.1, std::sqrt(1 - 0.28 * 0.28 - 0.01)};
    for (double x : {-10.0, -4.0, 2.0, 7.5, 11.0}) {
      const auto start = std::chrono::steady_clock::now();
      const double z = simulate::entry_z(cutter, pose, x, 1.0);
      EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << lift << " " << x;
      const simulate::Pose low{pose.cx, pose.cy, 6.0, pose.tx, pose.ty, pose.tz};
      const double z0 = simulate::entry_z(cutter, low, x, 1.0);
      ASSERT_EQ(std::isfinite(z), std::isfinite(z0)) << lift << " " << x;
      // The same entry, to the resolution of doubles at that height (and the march's own 1e-9).
      if (std::isfinite(z)) {
        EXPECT_NEAR(z - lift, z0, 1e-9 + 64 * lift * 2.3e-16) << lift << " " << x;
      }
    }
  }
}

}  // namespace
}  // namespace vcrf
