#include <gtest/gtest.h>

#include "vcrf/error.h"
#include "vcrf/part_io.h"
#include "vcrf/surface_io.h"

namespace vcrf {
namespace {

TEST(SurfaceIo, ReadsABezierNetOfAnyDegrees) {
  const BezierPatch p = parse_bezier_json(
      R"({"type": "bezier", "control_points": [[[0,0,0],[0,10,1],[0,20,0]], [[10,0,1],[10,10,2],[10,20,1]]]})", "t");
  EXPECT_EQ(p.degree_u(), 1);
  EXPECT_EQ(p.degree_v(), 2);
  EXPECT_NEAR(p.point(1, 0.5).z(), 1.5, 1e-12);
}

TEST(SurfaceIo, MalformedInputNamesTheProblem) {
  auto message = [](const std::string& text) {
    try {
      (void)parse_bezier_json(text, "part.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\"type\": \"bezier\", ").find("malformed JSON"), std::string::npos);
  EXPECT_NE(message(R"({"type": "nurbs", "control_points": []})").find("\"type\""), std::string::npos);
  EXPECT_NE(message(R"({"type": "bezier", "control_points": [[[0,0,0],[1,0,0]],[[0,1,"nan"],[1,1,0]]]})").find("not a number"),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "bezier", "control_points": [[[0,0,0],[1,0,0]],[[0,1,0]]]})").find("rectangular"),
            std::string::npos);
  EXPECT_NE(message(R"({"type": "bezier", "control_points": [[[0,0,0],[1,0,0]],[[0,1,1e999],[1,1,0]]]})").find("overflow"),
            std::string::npos);
  EXPECT_THROW((void)load_part("/no/such/file.json"), InputError);
}

}  // namespace
}  // namespace vcrf
