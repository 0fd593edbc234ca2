#include "io/face_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "vcrf/error.h"
#include "vcrf/surface_io.h"

namespace vcrf {
namespace {

using nlohmann::json;

// The example of docs/file-formats.md: a quarter cylinder of radius 20 about the y axis, 40 long.
const char* kQuarterCylinder = R"({
  "type": "nurbs",
  "degree": [2, 1],
  "knots_u": [0, 0, 0, 1, 1, 1],
  "knots_v": [0, 0, 1, 1],
  "control_points": [
    [[20, 0, 0], [20, 40, 0]],
    [[20, 0, 20], [20, 40, 20]],
    [[0, 0, 20], [0, 40, 20]]
  ],
  "weights": [[1, 1], [0.7071067811865476, 0.7071067811865476], [1, 1]]
})";

std::string message(const std::string& text) {
  try {
    (void)face_from_json(json::parse(text), "part.json: patches[1]");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FaceJson, ReadsTheDocumentedNurbsExample) {
  const auto face = face_from_json(json::parse(kQuarterCylinder), "example");
  EXPECT_EQ(face->kind(), "nurbs");
  EXPECT_EQ(face->param_lo(), Vec2(0, 0));
  EXPECT_EQ(face->param_hi(), Vec2(1, 1));
  for (int a = 0; a <= 10; ++a) {
    const Vec3 p = face->point(Vec2(a / 10.0, 0.25));
    EXPECT_NEAR(std::hypot(p.x(), p.z()), 20, 1e-12);
    EXPECT_NEAR(p.y(), 10, 1e-12);
  }
}

TEST(FaceJson, WeightsMayBeLeftOut) {
  json j = json::parse(kQuarterCylinder);
  j.erase("weights");
  const auto face = face_from_json(j, "example");
  EXPECT_EQ(face->kind(), "bspline");
  // The polynomial quadratic through the same net: the middle at (15, y, 15).
  EXPECT_LE((face->point(Vec2(0.5, 0)) - Vec3(15, 0, 15)).norm(), 1e-12);
}

TEST(FaceJson, BezierObjectIsTheBezierFileReader) {
  const std::string text = R"({"type": "bezier", "control_points": [[[0,0,0],[0,10,1]], [[10,0,1],[10,10,2]]]})";
  const auto face = face_from_json(json::parse(text), "t");
  const BezierPatch direct = parse_bezier_json(text, "t");
  EXPECT_EQ(face->kind(), "bezier");
  EXPECT_LE((face->point(Vec2(0.3, 0.6)) - direct.point(0.3, 0.6)).norm(), 0);
  EXPECT_NE(message(R"({"type": "bezier", "control_points": [[[0,0,0],[1,0,0]],[[0,1,"nan"],[1,1,0]]]})")
                .find("part.json: patches[1]: control_points[1][0] coordinate 2 is not a number"),
            std::string::npos);
}

TEST(FaceJson, MessagesNameTheJsonPath) {
  const auto with = [](const std::string& key, const json& value) {
    json j = json::parse(kQuarterCylinder);
    j[key] = value;
    return message(j.dump());
  };
  const auto expect = [](const std::string& got, const std::string& text) {
    EXPECT_NE(got.find("part.json: patches[1]: " + text), std::string::npos) << got;
  };
  expect(message("[1, 2]"), "expected a JSON object with a \"type\"");
  expect(message(R"({"control_points": []})"), "\"type\" is missing");
  expect(message(R"({"type": 5})"), "\"type\" must be \"bezier\" or \"nurbs\", not 5");
  expect(message(R"({"type": "nurb"})"), "\"type\" must be \"bezier\" or \"nurbs\", not \"nurb\"");
  expect(with("degree", 2), "\"degree\" must be [p, q]");
  expect(with("degree", json::array({2, 1.5})), "degree[1] is not an integer");
  expect(with("degree", json::array({2, 10000000000LL})), "degree[1] is out of range");
  expect(with("degree", json::array({3, 1})), "degree_u 3 needs at least 4 control points along u");
  expect(with("degree", json::array({1, 1})),
         "knots_u has 6 knots; 3 control points along u of degree 1 need 3 + 1 + 1 = 5");
  expect(with("knots_u", "0 0 0 1 1 1"), "\"knots_u\" must be an array of numbers");
  expect(with("knots_v", json::array({0, 0, "1", 1})), "knots_v[2] is not a number");
  expect(with("knots_u", json::array({0, 0, 0.5, 0.2, 1, 1})), "knots_u[3] is smaller than knots_u[2]");
  expect(with("weights", 1), "\"weights\" must be an array of rows of numbers");
  expect(with("weights", json::array({json::array({1, 1}), 2, json::array({1, 1})})), "weights[1] is not an array");
  expect(with("weights", json::array({json::array({1, 1}), json::array({1, nullptr}), json::array({1, 1})})),
         "weights[1][1] is not a number");
  expect(with("weights", json::array({json::array({1, 1}), json::array({1, 0}), json::array({1, 1})})),
         "weights[1][1] is 0: weights must be positive");
  expect(with("control_points", json::array()), "control_points is empty");
  expect(with("control_points", 3), "\"control_points\" must be an array of rows");
  json j = json::parse(kQuarterCylinder);
  j.erase("knots_v");
  expect(message(j.dump()), "\"knots_v\" is missing");
}

}  // namespace
}  // namespace vcrf
