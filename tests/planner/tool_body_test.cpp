// The tool's body, shank and holder (vcrf/tool_body.h): the model's validation, the planner refusing
// poses whose body meets the part, the verifier finding them with its own points, and the default body
// leaving the paper's plan untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/grid_mesh.h"
#include "vcrf/error.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/motion.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/tool_body.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

const Cutter kCutter{CutterKind::Torus, 6.7, 6.0};  // open centre: radius Ro - Ri = 0.7 mm
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Appends an axis-aligned box's top and four walls (no bottom: it stands on the sheet).
void add_box(TriangleMesh& m, double x0, double x1, double y0, double y1, double height) {
  const int b = static_cast<int>(m.vertices.size());
  for (const double z : {0.0, height}) {
    m.vertices.emplace_back(x0, y0, z);
    m.vertices.emplace_back(x1, y0, z);
    m.vertices.emplace_back(x1, y1, z);
    m.vertices.emplace_back(x0, y1, z);
  }
  m.triangles.push_back({b + 4, b + 5, b + 6});
  m.triangles.push_back({b + 4, b + 6, b + 7});
  for (int k = 0; k < 4; ++k) {
    const int a = b + k, c = b + (k + 1) % 4;
    m.triangles.push_back({a, c, c + 4});
    m.triangles.push_back({a, c + 4, a + 4});
  }
}

/// A 60 x 60 mm plane at z = 0 with a square pin of side 0.8 mm (half-diagonal 0.57 mm, inside the
/// ring's 0.7 mm open centre) and 20 mm high at the origin.
TriangleMesh pin_on_plane() {
  TriangleMesh m = test::grid_mesh([](double, double) { return 0.0; }, -30, 30, -30, 30, 12);
  add_box(m, -0.4, 0.4, -0.4, 0.4, 20);
  return m;
}

/// The plane with a wall 2 mm thick and 30 mm high along y at x = 20 .. 22.
TriangleMesh wall_beside_plane() {
  TriangleMesh m = test::grid_mesh([](double, double) { return 0.0; }, -30, 30, -30, 30, 12);
  add_box(m, 20, 22, -30, 30, 30);
  return m;
}

/// A pocket 32 x 32 mm and 30 mm deep (floor z = 0 at |x|, |y| <= 16, the rim at z = 30 out to 40 mm).
TriangleMesh deep_pocket() {
  TriangleMesh m = test::grid_mesh([](double, double) { return 0.0; }, -40, 40, -40, 40, 16);
  add_box(m, -40, -16, -40, 40, 30);
  add_box(m, 16, 40, -40, 40, 30);
  add_box(m, -16, 16, -40, -16, 30);
  add_box(m, -16, 16, 16, 40, 30);
  return m;
}

ToolPosition vertical_cut_at(const Vec3& tip) {
  ToolPosition p;
  p.kind = PositionKind::Cut;
  p.footprint = tip.head<2>();
  p.tip = tip;
  p.drop_z = tip.z();
  return p;
}

VerifyOptions positions_only(const ToolBody& body = {}) {
  VerifyOptions vo;
  vo.check_motion = false;
  vo.body = body;
  return vo;
}

TEST(ToolBody, DefaultsCloseTheRingAtTheInsertCentresAndStandABodyOfRadiusRoWithoutEnd) {
  const std::vector<ToolCylinder> stack = ToolBody{}.cylinders(kCutter);
  ASSERT_EQ(stack.size(), 1u);
  EXPECT_EQ(stack[0].name, "body");
  EXPECT_EQ(stack[0].radius_mm, kCutter.ro);
  EXPECT_EQ(stack[0].from_mm, kCutter.ri);
  EXPECT_EQ(stack[0].to_mm, kInf);

  ToolBody full;
  full.body_face_mm = 2;
  full.body_length_mm = 10;
  full.shank = CylinderSection{16, 30};
  full.holder = CylinderSection{50, 60};
  const std::vector<ToolCylinder> s = full.cylinders(kCutter);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].name, "body face");
  EXPECT_NEAR(s[0].radius_mm, kCutter.ro - kCutter.ri, 1e-15);
  EXPECT_EQ(s[0].from_mm, 2);
  EXPECT_EQ(s[0].to_mm, kCutter.ri);
  EXPECT_EQ(s[1].to_mm, 16);  // Ri + body length
  EXPECT_EQ(s[2].name, "shank");
  EXPECT_EQ(s[2].radius_mm, 8);
  EXPECT_EQ(s[2].from_mm, 16);
  EXPECT_EQ(s[2].to_mm, 46);
  EXPECT_EQ(s[3].name, "holder");
  EXPECT_EQ(s[3].from_mm, 46);
  EXPECT_EQ(s[3].to_mm, 106);
}

TEST(ToolBody, RefusesBadValues) {
  const auto refused = [](ToolBody b) { EXPECT_THROW(b.validate(kCutter), InputError); };
  ToolBody b;
  b.body_face_mm = -0.1;
  refused(b);
  b.body_face_mm = kCutter.ri + 0.1;  // above the insert centres: the ring would have no open centre
  refused(b);
  b.body_face_mm = std::nan("");
  refused(b);
  b = {};
  b.body_length_mm = 0;
  refused(b);
  b.body_length_mm = std::nan("");
  refused(b);
  b = {};
  b.shank = CylinderSection{20, 40};  // on a body without end
  refused(b);
  b.body_length_mm = 10;
  EXPECT_NO_THROW(b.validate(kCutter));
  for (const CylinderSection bad : {CylinderSection{-20, 40}, CylinderSection{20, 0}, CylinderSection{20, kInf},
                                    CylinderSection{2e4, 40}, CylinderSection{std::nan(""), 40}}) {
    b.holder = bad;
    refused(b);
  }
  EXPECT_THROW((void)parse_cylinder_section("20", "shank"), InputError);
  EXPECT_THROW((void)parse_cylinder_section("20,x", "shank"), InputError);
  EXPECT_EQ(parse_cylinder_section("20,40.5", "shank").length_mm, 40.5);
  EXPECT_EQ(parse_length_or_inf("inf", "body-length"), kInf);
  EXPECT_THROW((void)parse_length_or_inf("nan", "body-length"), InputError);
}

TEST(ToolBody, PlannerRefusesThePosesOverAPinInsideTheRingAndKeepsThoseBesideIt) {
  const MeshSurface surface(pin_on_plane(), 0.2);
  const Planner planner(surface, kCutter);
  // Over the pin the torus drops to the plane: the pin passes through the ring's open centre into the body.
  const ToolPosition over = planner.plan_position(Vec2(0, 0)).position;
  EXPECT_EQ(over.status, ContactStatus::BodyCollision);
  EXPECT_NEAR(over.tip.z(), 0, 1e-3) << "the cutting edge alone rests on the plane";
  // Off centre by less than the hole's 0.7 mm less the pin's half-diagonal, the pin still passes through.
  const ToolPosition near = planner.plan_position(Vec2(0.05, -0.05)).position;
  EXPECT_EQ(near.status, ContactStatus::BodyCollision);
  // 1 mm off centre the ring's inner edge catches the pin's top: the cutting edge rests on it, a cut.
  const ToolPosition caught = planner.plan_position(Vec2(1, 0)).position;
  EXPECT_NE(caught.status, ContactStatus::BodyCollision);
  EXPECT_GT(caught.tip.z(), 10);
  // 15 mm away neither the torus (reach 12.7 mm) nor the body reaches the pin.
  const ToolPosition beside = planner.plan_position(Vec2(15, 0)).position;
  EXPECT_NE(beside.status, ContactStatus::BodyCollision);
  EXPECT_NE(beside.status, ContactStatus::NoSurface);
  // 10 mm away the ring itself rests on the pin's top, outside the body (radius 6.7 mm): a cut.
  const ToolPosition on_top = planner.plan_position(Vec2(10, 0)).position;
  EXPECT_NE(on_top.status, ContactStatus::BodyCollision);
  EXPECT_GT(on_top.tip.z(), 10) << "the ring rests on the pin's top";
}

TEST(ToolBody, VerifierFlagsAPoseWhoseBodyHoldsThePinAndPassesOneBesideIt) {
  const TriangleMesh mesh = pin_on_plane();
  Toolpath path;
  path.positions = {vertical_cut_at(Vec3(0, 0, 0))};
  ToolBody body;
  body.body_face_mm = 2;
  const VerifyReport bad = verify_toolpath(path, mesh, kCutter, positions_only(body));
  EXPECT_FALSE(bad.passed);
  ASSERT_EQ(bad.body_collisions.size(), 1u);
  const BodyCollisionCheck& c = bad.body_collisions[0];
  EXPECT_EQ(c.from, 0);
  EXPECT_EQ(c.to, -1);
  EXPECT_EQ(c.cylinder, "body") << "deepest in the body: 6.7 mm from its wall less the pin's 0.57";
  EXPECT_LT(std::hypot(c.point.x(), c.point.y()), 0.58);
  EXPECT_GT(c.depth_mm, 6.7 - 0.58);
  EXPECT_NE(format_verify_report(bad, positions_only(body)).find("the body meets the part"), std::string::npos);

  // A pin 4 mm high reaches above a body face at 2 mm but not the insert centres: the face alone.
  TriangleMesh low = test::grid_mesh([](double, double) { return 0.0; }, -30, 30, -30, 30, 12);
  add_box(low, -0.4, 0.4, -0.4, 0.4, 4);
  const VerifyReport face = verify_toolpath(path, low, kCutter, positions_only(body));
  ASSERT_EQ(face.body_collisions.size(), 1u);
  EXPECT_EQ(face.body_collisions[0].cylinder, "body face");
  EXPECT_TRUE(verify_toolpath(path, low, kCutter, positions_only()).body_collisions.empty())
      << "with the default face at the insert centres a low pin stays in the open ring";

  path.positions = {vertical_cut_at(Vec3(15, 0, 0))};
  const VerifyReport ok = verify_toolpath(path, mesh, kCutter, positions_only(body));
  EXPECT_TRUE(ok.body_collisions.empty());
  EXPECT_TRUE(ok.passed) << format_verify_report(ok, positions_only(body));
}

TEST(ToolBody, HolderWiderThanTheTorusMeetsATallWallBesideThePass) {
  const MeshSurface surface(wall_beside_plane(), 0.2);
  ToolBody body;
  body.body_length_mm = 10;
  body.holder = CylinderSection{50, 60};  // radius 25 mm, from 16 to 76 mm above the tip
  PlanOptions with_holder;
  with_holder.body = body;
  const Planner bare(surface, kCutter), held(surface, kCutter, with_holder);
  // At x = 0 the torus (to x = 12.7) and the body (6.7) are clear of the wall at x = 20; the holder is not.
  EXPECT_NE(bare.plan_position(Vec2(0, 0)).position.status, ContactStatus::BodyCollision);
  EXPECT_EQ(held.plan_position(Vec2(0, 0)).position.status, ContactStatus::BodyCollision);
  EXPECT_NE(held.plan_position(Vec2(-10, 0)).position.status, ContactStatus::BodyCollision)
      << "30 mm from the wall the holder is clear";

  Toolpath path;
  path.positions = {vertical_cut_at(Vec3(0, 0, 0))};
  const VerifyReport report = verify_toolpath(path, wall_beside_plane(), kCutter, positions_only(body));
  ASSERT_EQ(report.body_collisions.size(), 1u);
  EXPECT_EQ(report.body_collisions[0].cylinder, "holder");
  EXPECT_GE(report.body_collisions[0].point.x(), 20 - 1e-9);
}

TEST(ToolBody, AThinRibIsCaughtByTheRingUnlessItIsShorterThanTheOpenCentre) {
  // A rib 0.4 mm thick and 20 mm high along y: narrower than the open centre (radius 0.7 mm), but
  // 40 mm long, so it also passes under the ring, which rests on its top: a cut, the body clear.
  TriangleMesh long_rib = test::grid_mesh([](double, double) { return 0.0; }, -30, 30, -30, 30, 12);
  add_box(long_rib, -0.2, 0.2, -20, 20, 20);
  const MeshSurface on_long(long_rib, 0.2);
  const ToolPosition over_long = Planner(on_long, kCutter).plan_position(Vec2(0, 0)).position;
  EXPECT_NE(over_long.status, ContactStatus::BodyCollision);
  EXPECT_NEAR(over_long.tip.z(), 20, 1e-3) << "the ring's bottom rests on the rib's top";
  Toolpath path;
  path.positions = {over_long};
  const VerifyReport long_report = verify_toolpath(path, long_rib, kCutter, positions_only());
  EXPECT_TRUE(long_report.body_collisions.empty());
  EXPECT_EQ(long_report.gouging, 0) << format_verify_report(long_report, positions_only());
  // 0.8 mm long (half-diagonal 0.45 mm) it fits the open centre whole: the torus drops to the plane
  // with the rib inside the body; the planner refuses the pose, the verifier names the body.
  TriangleMesh short_rib = test::grid_mesh([](double, double) { return 0.0; }, -30, 30, -30, 30, 12);
  add_box(short_rib, -0.2, 0.2, -0.4, 0.4, 20);
  const MeshSurface on_short(short_rib, 0.2);
  const ToolPosition over_short = Planner(on_short, kCutter).plan_position(Vec2(0, 0)).position;
  EXPECT_EQ(over_short.status, ContactStatus::BodyCollision);
  path.positions = {vertical_cut_at(Vec3(0, 0, 0))};
  const VerifyReport short_report = verify_toolpath(path, short_rib, kCutter, positions_only());
  ASSERT_EQ(short_report.body_collisions.size(), 1u);
  EXPECT_EQ(short_report.body_collisions[0].cylinder, "body");
  EXPECT_FALSE(short_report.passed);
}

TEST(ToolBody, AHolderMeetsADeepPocketsRimUnlessALongShankLiftsItAbove) {
  const TriangleMesh mesh = deep_pocket();
  const MeshSurface surface(mesh, 0.4);
  // At the floor's centre the torus (reach 12.7 mm) and the body (radius 6.7) clear the walls 16 mm
  // away; a holder of radius 25 from 16 mm above the tip reaches over the rim (30 mm high).
  ToolBody short_body;
  short_body.body_length_mm = 10;
  short_body.holder = CylinderSection{50, 60};
  ToolBody long_shank = short_body;
  long_shank.shank = CylinderSection{10, 40};  // radius 5 from 16 to 56 mm: the holder from 56 mm
  PlanOptions with_holder, with_shank;
  with_holder.body = short_body;
  with_shank.body = long_shank;
  const ToolPosition bare = Planner(surface, kCutter).plan_position(Vec2(0, 0)).position;
  EXPECT_NE(bare.status, ContactStatus::BodyCollision);
  EXPECT_NEAR(bare.tip.z(), 0, 1e-6) << "on the floor";
  EXPECT_EQ(Planner(surface, kCutter, with_holder).plan_position(Vec2(0, 0)).position.status,
            ContactStatus::BodyCollision);
  EXPECT_NE(Planner(surface, kCutter, with_shank).plan_position(Vec2(0, 0)).position.status,
            ContactStatus::BodyCollision);
  Toolpath path;
  path.positions = {vertical_cut_at(Vec3(0, 0, 0))};
  VerifyOptions vo = positions_only(short_body);
  vo.sample_spacing_mm = 0.4;
  const VerifyReport caught = verify_toolpath(path, mesh, kCutter, vo);
  ASSERT_FALSE(caught.body_collisions.empty());
  EXPECT_EQ(caught.body_collisions[0].cylinder, "holder");
  EXPECT_GE(std::abs(caught.body_collisions[0].point.x()) + std::abs(caught.body_collisions[0].point.y()), 16 - 1e-9)
      << "on the rim or the walls' tops";
  vo.body = long_shank;
  const VerifyReport clear = verify_toolpath(path, mesh, kCutter, vo);
  EXPECT_TRUE(clear.body_collisions.empty()) << format_verify_report(clear, vo);
  EXPECT_TRUE(clear.passed) << format_verify_report(clear, vo);
}

TEST(ToolBody, MotionSkipsTheStationsOverThePinAndItsLinksClearTheHolder) {
  const TriangleMesh mesh = pin_on_plane();
  const MeshSurface surface(mesh, 0.4);
  ToolBody body;
  body.body_length_mm = 10;
  body.holder = CylinderSection{40, 50};
  PlanOptions opt;
  opt.body = body;
  const Planner planner(surface, kCutter, opt);
  MotionOptions mo;
  mo.side_step_mm = 10;
  mo.forward_step_mm = 2;
  MotionReport report;
  const Toolpath path = plan_motion(planner, surface, kCutter, mo, {}, &report);
  EXPECT_GT(report.body_collisions, 0);
  ASSERT_TRUE(report.first_body_collision);
  for (const ToolPosition& p : path.positions) {
    EXPECT_NE(p.status, ContactStatus::BodyCollision);
    if (p.kind == PositionKind::Retract || p.kind == PositionKind::Rapid) {  // the pin's top 20 + clearance 5
      EXPECT_GE(lowest_assembly_z(kCutter, planner.tool_body(), p.tip, p.axis), 25 - 1e-9);
    }
  }
  VerifyOptions vo;
  vo.body = body;
  vo.sample_spacing_mm = 0.4;
  const VerifyReport verified = verify_toolpath(path, mesh, kCutter, vo);
  EXPECT_TRUE(verified.body_collisions.empty()) << format_verify_report(verified, vo);
}

TEST(ToolBody, DefaultBodyLeavesThePaperConvexPlanUnchanged) {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  ToolBody none;  // a body 1 nm long above the insert centres: nothing of the part can be inside it
  none.body_length_mm = 1e-6;
  PlanOptions without;
  without.body = none;
  const auto footprint = make_footprint(paper_footprint());
  const Toolpath with_body = Planner(surface, kCutter).plan(footprint);
  const Toolpath bare = Planner(surface, kCutter, without).plan(footprint);
  ASSERT_EQ(with_body.positions.size(), bare.positions.size());
  for (std::size_t k = 0; k < bare.positions.size(); ++k) {
    EXPECT_EQ(with_body.positions[k].status, bare.positions[k].status) << k;
    EXPECT_EQ(with_body.positions[k].tip, bare.positions[k].tip) << k;
  }
  const VerifyReport report = verify_toolpath(with_body, paper_surface("convex"), kCutter, positions_only());
  EXPECT_TRUE(report.body_collisions.empty());
}

}  // namespace
}  // namespace vcrf
