#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vcrf/error.h"
#include "vcrf/toolpath_io.h"

namespace vcrf {
namespace {

Toolpath sample_path() {
  // Built in place: copying a ToolPosition whose contacts are empty optionals makes GCC 12 at -O1 with
  // the sanitizers' instrumentation warn (-Wmaybe-uninitialized) about the Eigen storage the optional
  // does not hold (GCC bug 80635).
  Toolpath t;
  t.positions.resize(2);
  ToolPosition& a = t.positions[0];
  a.kind = PositionKind::Lift;
  a.status = ContactStatus::Lift;
  a.footprint = Vec2(0, -2);
  a.tip = Vec3(0, -2, 100);
  ToolPosition& b = t.positions[1];
  b.index = 1;
  b.footprint = Vec2(0, 0);
  b.tip = Vec3(0.123456789012, 1.0 / 3.0, 81.5);
  b.axis = Vec3(0.6, 0, 0.8);
  b.drop_z = 81.25;
  b.tilt_deg = -3.14159265358979;
  b.p1 = Vec3(1, 2, 3);
  b.p2 = Vec3(4, 5, 6);
  b.status = ContactStatus::TwoContacts;
  return t;
}

TEST(ToolpathIo, CsvHeaderIsExactlyTheDocumentedOne) {
  const std::string csv = toolpath_to_csv(sample_path());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "pass,index,kind,fx,fy,tip_x,tip_y,tip_z,axis_x,axis_y,axis_z,drop_z,tilt_deg,p1_x,p1_y,p1_z,p2_x,p2_y,p2_z");
  EXPECT_NE(csv.find("0,0,lift,0,-2,0,-2,100,0,0,1,0,0,,,,,,"), std::string::npos);
}

class RoundTrip : public ::testing::TestWithParam<ToolpathFormat> {};

TEST_P(RoundTrip, WritesAndReadsBackToTwelveDigits) {
  const auto file = std::filesystem::temp_directory_path() / ("vcrf_rt_" + std::to_string(int(GetParam())));
  write_toolpath(sample_path(), file, GetParam());
  const Toolpath back = read_toolpath(file);
  std::filesystem::remove(file);
  ASSERT_EQ(back.positions.size(), 2u);
  const ToolPosition& b = back.positions[1];
  EXPECT_NEAR(b.tip.y(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(b.tilt_deg, -3.14159265358979, 1e-11);
  ASSERT_TRUE(b.p2.has_value());
  EXPECT_EQ(*b.p2, Vec3(4, 5, 6));
  EXPECT_FALSE(back.positions[0].p1.has_value());
  EXPECT_EQ(back.positions[0].kind, PositionKind::Lift);
  EXPECT_EQ(b.status, ContactStatus::TwoContacts);
}

INSTANTIATE_TEST_SUITE_P(BothFormats, RoundTrip, ::testing::Values(ToolpathFormat::Csv, ToolpathFormat::Json));

TEST(ToolpathIo, MalformedFilesAreRefusedWithTheLine) {
  const auto file = std::filesystem::temp_directory_path() / "vcrf_bad.csv";
  {
    std::ofstream out(file);
    out << toolpath_csv_header() << "\n0,0,cut,1,2,3\n";
  }
  try {
    (void)read_toolpath(file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(ToolpathIo, FailedWriteLeavesNoFileBehind) {
  const auto dir = std::filesystem::temp_directory_path() / "vcrf_no_such_dir" / "x.csv";
  EXPECT_THROW(write_toolpath(sample_path(), dir, ToolpathFormat::Csv), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// Issue 10 item 8: toolpaths are written and read a position at a time. The streamed JSON is the
// document's own dump byte for byte (provenance, faces and an empty toolpath included).
TEST(ToolpathIo, StreamedJsonIsTheDocumentByteForByte) {
  Toolpath t = sample_path();
  t.positions[1].p1_face = 2;
  t.positions[1].p2_face = 0;
  t.provenance.surface = "part.json";
  t.provenance.options["positions"] = "[]";  // a look-alike of the positions key inside the provenance
  for (const Toolpath& path : {t, Toolpath{}}) {
    std::ostringstream streamed;
    write_toolpath_json(path, streamed);
    EXPECT_EQ(streamed.str(), toolpath_to_json(path));
  }
  std::ostringstream csv;
  write_toolpath_csv(t, csv);
  EXPECT_EQ(csv.str(), toolpath_to_csv(t));
}

TEST(ToolpathIo, StreamedJsonReadingRefusesPositionsThatAreNotObjects) {
  const auto file = std::filesystem::temp_directory_path() / "vcrf_positions_not_objects.json";
  for (const char* text : {R"({"positions": [1, 2]})", R"({"positions": {"a": 1}})", R"({"format": "x"})"}) {
    std::ofstream(file) << text;
    EXPECT_THROW((void)read_toolpath(file), InputError) << text;
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace vcrf
