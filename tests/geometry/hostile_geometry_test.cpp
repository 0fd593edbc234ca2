// Hostile geometry (issue 10, item 6): steep and vertical walls, overhangs (several sheets over one XY
// point), holes in a mesh, very small and very large parts, a tool larger than the part. Each must give a
// correct pose (the independent verifier clean) or a clear per-position status (body collision, no
// surface), never a NaN and never a silent gouge.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "support/grid_mesh.h"
#include "support/toolpath_checks.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/footprint.h"
#include "vcrf/motion.h"
#include "vcrf/part.h"
#include "vcrf/planner.h"
#include "vcrf/planner_surface.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

const Cutter kPaperTorus{CutterKind::Torus, 6.7, 6.0};
const Cutter kPaperBullnose{CutterKind::Bullnose, 6.7, 6.0};

/// A flat quadrilateral face: the bilinear patch through four corners (a, b along u; a, c along v).
PartFace quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const std::string& label) {
  return PartFace{std::make_shared<BezierPatch>(std::vector<std::vector<Vec3>>{{a, c}, {b, d}}), {}, label};
}

/// Passes along x at y = 10, 20, 30 from x0 to x1, 2 mm apart.
std::vector<FootprintPoint> passes_along_x(double x0, double x1) {
  FootprintSpec f;
  f.axis = PassAxis::X;
  f.across_start = 10, f.across_end = 30, f.side_step = 10;
  f.along_start = x0, f.along_end = x1, f.forward_step = 2;
  return make_footprint(f);
}

VerifyOptions positions_only() {
  VerifyOptions vo;
  vo.check_motion = false;
  return vo;
}

/// Plans the footprint, checks every row finite and the verdict honest (test::expect_verified).
Toolpath plan_and_verify(const Part& part, const Cutter& cutter, const std::vector<FootprintPoint>& footprint,
                         double spacing_mm = 1.0, const VerifyOptions& vo = positions_only()) {
  const auto surface = planner_surface(part, spacing_mm);
  const Toolpath path = Planner(*surface, cutter).plan(footprint);
  test::expect_finite_rows(path);
  test::expect_verified(verify_toolpath(path, part, cutter, vo), path, vo);
  return path;
}

/// The planned motion over the part, verified with its moves (links included).
void plan_motion_and_verify(const Part& part, const Cutter& cutter, double side_step_mm) {
  const auto surface = planner_surface(part, 1.0);
  const Planner planner(*surface, cutter);
  MotionOptions mo;
  mo.side_step_mm = side_step_mm;
  mo.forward_step_mm = 3;
  const Toolpath path = plan_motion(planner, *surface, cutter, mo, {2, {}});
  test::expect_finite_rows(path);
  VerifyOptions vo;
  vo.sample_spacing_mm = 0.4;  // test time
  test::expect_verified(verify_toolpath(path, part, cutter, vo), path, vo);
}

// ---- steep and vertical walls ------------------------------------------------------------------------

/// A floor at z = 0 for x < 30, a wall from x = 30 to 30 + run up to z = 15, a plateau beyond, 40 mm
/// deep in y: three faces sharing their edges. run = 0: a vertical wall.
Part step_part(double run) {
  return Part::of_faces("step", {quad(Vec3(0, 0, 0), Vec3(30, 0, 0), Vec3(0, 40, 0), Vec3(30, 40, 0), "floor"),
                                 quad(Vec3(30, 0, 0), Vec3(30 + run, 0, 15), Vec3(30, 40, 0), Vec3(30 + run, 40, 15), "wall"),
                                 quad(Vec3(30 + run, 0, 15), Vec3(70, 0, 15), Vec3(30 + run, 40, 15), Vec3(70, 40, 15), "plateau")});
}

TEST(HostileGeometry, VerticalWallBetweenFloorAndPlateau) {
  for (const Cutter& cutter : {kPaperTorus, kPaperBullnose}) {
    SCOPED_TRACE(std::string(to_string(cutter.kind)));
    plan_and_verify(step_part(0), cutter, passes_along_x(0, 70));
  }
}

TEST(HostileGeometry, WallSteeperThanTheMaximumTilt) {
  // 80 degrees: steeper than the 60-degree tilt limit, so the tool cannot lie against it.
  plan_and_verify(step_part(15 / std::tan(80 * std::numbers::pi / 180)), kPaperTorus, passes_along_x(0, 70));
}

TEST(HostileGeometry, VerticalWallOnAMesh) {
  // The same step as triangles: floor and plateau grids joined by a vertical strip (no XY area).
  TriangleMesh m;
  test::add_sheet(m, [](double, double) { return 0.0; }, 0, 30, 0, 40, 10);
  test::add_sheet(m, [](double, double) { return 15.0; }, 30, 70, 0, 40, 10);
  const int base = static_cast<int>(m.vertices.size());
  for (const Vec3& v : {Vec3(30, 0, 0), Vec3(30, 40, 0), Vec3(30, 0, 15), Vec3(30, 40, 15)}) m.vertices.push_back(v);
  m.triangles.push_back({base, base + 1, base + 3});
  m.triangles.push_back({base, base + 3, base + 2});
  plan_and_verify(Part::of_mesh("step mesh", std::move(m)), kPaperTorus, passes_along_x(0, 70));
}

// ---- overhangs: several sheets over one XY point -----------------------------------------------------

TEST(HostileGeometry, MeshThatFoldsBackOverItself) {
  // Floor z = 0 (x 0..40), up at x = 40 to z = 10, a shelf back over the floor to x = 20, up to z = 12
  // there and a top on to x = 60: over 20 < x < 40 three sheets (floor, shelf, top).
  TriangleMesh m;
  test::add_sheet(m, [](double, double) { return 0.0; }, 0, 40, 0, 40, 8);
  test::add_sheet(m, [](double, double) { return 10.0; }, 20, 40, 0, 40, 4);
  test::add_sheet(m, [](double, double) { return 12.0; }, 20, 60, 0, 40, 8);
  const auto strip = [&](double x, double z0, double z1) {
    const int b = static_cast<int>(m.vertices.size());
    for (const Vec3& v : {Vec3(x, 0, z0), Vec3(x, 40, z0), Vec3(x, 0, z1), Vec3(x, 40, z1)}) m.vertices.push_back(v);
    m.triangles.push_back({b, b + 1, b + 3});
    m.triangles.push_back({b, b + 3, b + 2});
  };
  strip(40, 0, 10);
  strip(20, 10, 12);
  plan_and_verify(Part::of_mesh("fold", std::move(m)), kPaperTorus, passes_along_x(-5, 65));
}

TEST(HostileGeometry, FacesOverlappingInXYAtTwoHeights) {
  // A floating plate at z = 8 over [20, 40]^2 above a floor at z = 0 over [0, 60]^2, nothing joining them:
  // tools beside the plate reach under it with their rims.
  const Part part = Part::of_faces(
      "plate over floor", {quad(Vec3(0, 0, 0), Vec3(60, 0, 0), Vec3(0, 60, 0), Vec3(60, 60, 0), "floor"),
                           quad(Vec3(20, 20, 8), Vec3(40, 20, 8), Vec3(20, 40, 8), Vec3(40, 40, 8), "plate")});
  FootprintSpec f;
  f.across_start = 5, f.across_end = 55, f.side_step = 12.5;
  f.along_start = 0, f.along_end = 60, f.forward_step = 2;
  for (const Cutter& cutter : {kPaperTorus, kPaperBullnose}) {
    SCOPED_TRACE(std::string(to_string(cutter.kind)));
    plan_and_verify(part, cutter, make_footprint(f));
  }
}

TEST(HostileGeometry, PlannedMotionBesideAFloatingPlate) {
  // The approach runs down the tool axis beside the plate: the verifier checks that move too.
  const Part part = Part::of_faces(
      "plate over floor", {quad(Vec3(0, 0, 0), Vec3(60, 0, 0), Vec3(0, 60, 0), Vec3(60, 60, 0), "floor"),
                           quad(Vec3(20, 20, 8), Vec3(40, 20, 8), Vec3(20, 40, 8), Vec3(40, 40, 8), "plate")});
  plan_motion_and_verify(part, kPaperTorus, 12);
}

// ---- holes in a mesh ---------------------------------------------------------------------------------

/// A gently curved 60 x 60 mm sheet, 2 mm cells, with the cells of [x0, x1] x [y0, y1] removed: an open
/// boundary inside the mesh.
Part sheet_with_hole(double x0, double x1, double y0, double y1) {
  TriangleMesh m = test::grid_mesh([](double x, double y) { return 0.002 * (x - 30) * (x - 30) + 0.001 * x * y; }, 0, 60, 0, 60, 30);
  std::erase_if(m.triangles, [&](const std::array<int, 3>& t) {
    Vec3 c = Vec3::Zero();
    for (int v : t) c += m.vertices[v] / 3;
    return c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1;
  });
  return Part::of_mesh("holed sheet", std::move(m));
}

TEST(HostileGeometry, MeshWithAHoleWiderThanTheTool) {
  // 32 mm across, the tool 25.4: over its middle there is no surface at all under the tool.
  FootprintSpec f;
  f.across_start = 14, f.across_end = 46, f.side_step = 8;
  f.along_start = 0, f.along_end = 60, f.forward_step = 2;
  const Toolpath path = plan_and_verify(sheet_with_hole(14, 46, 14, 46), kPaperTorus, make_footprint(f));
  int no_surface = 0;
  for (const ToolPosition& r : path.positions) no_surface += r.status == ContactStatus::NoSurface;
  EXPECT_GT(no_surface, 0);  // the middle of the hole says so
}

TEST(HostileGeometry, MeshWithAHoleNarrowerThanTheTool) {
  FootprintSpec f;
  f.across_start = 20, f.across_end = 40, f.side_step = 5;
  f.along_start = 10, f.along_end = 50, f.forward_step = 2;
  plan_and_verify(sheet_with_hole(26, 34, 26, 34), kPaperTorus, make_footprint(f));
}

TEST(HostileGeometry, PlannedMotionOverAMeshWithAHole) {
  plan_motion_and_verify(sheet_with_hole(14, 46, 14, 46), kPaperTorus, 9);
}

// ---- very small and very large parts -----------------------------------------------------------------

/// The paper's convex part, tool and footprint (three passes through the middle, 16 positions each)
/// scaled by s, with every length of the planner and the verifier scaled with it; the toolpath must be
/// the paper's scaled, to the planner's accuracy (tests/property/metamorphic_test.cpp derives the bound).
void expect_scaled_paper_plan(double s) {
  SCOPED_TRACE("scale " + std::to_string(s));
  const Part paper = Part::of_faces("convex", {PartFace{std::make_shared<BezierPatch>(paper_surface("convex")), {}, "patch"}});
  const Part part = moved(paper, Similarity{s, 0, Vec3::Zero()});
  const Cutter cutter{CutterKind::Torus, 6.7 * s, 6.0 * s};
  FootprintSpec f;
  f.across_start = 54 * s, f.across_end = 90 * s, f.side_step = 18 * s;
  f.along_start = 40 * s, f.along_end = 100 * s, f.forward_step = 4 * s;
  PlanOptions po;
  po.drop_tolerance_mm *= s;
  po.lift_clearance_mm *= s;
  const auto surface = planner_surface(part, 1.0 * s);
  const Toolpath path = Planner(*surface, cutter, po).plan(make_footprint(f));
  test::expect_finite_rows(path);
  VerifyOptions vo = positions_only();
  vo.tolerance_mm *= s;
  vo.sample_spacing_mm *= s;
  test::expect_verified(verify_toolpath(path, part, cutter, vo), path, vo);

  // The paper's own plan of the same footprint, scaled.
  FootprintSpec f1 = f;
  f1.across_start /= s, f1.across_end /= s, f1.side_step /= s, f1.along_start /= s, f1.along_end /= s, f1.forward_step /= s;
  const auto paper_surface_1 = planner_surface(paper, 1.0);
  const Toolpath one = Planner(*paper_surface_1, Cutter{CutterKind::Torus, 6.7, 6.0}).plan(make_footprint(f1));
  ASSERT_EQ(one.positions.size(), path.positions.size());
  const double tilt_tol = PlanOptions{}.tilt_tolerance_deg * std::numbers::pi / 180;
  const double tip_tol = s * (2 * PlanOptions{}.drop_tolerance_mm + 2 * tilt_tol * std::hypot(6.7, 6.0));
  for (std::size_t k = 0; k < path.positions.size(); ++k) {
    EXPECT_EQ(to_string(one.positions[k].status), to_string(path.positions[k].status)) << "row " << k;
    EXPECT_LE((s * one.positions[k].tip - path.positions[k].tip).norm(), tip_tol) << "row " << k;
    EXPECT_LE((one.positions[k].axis - path.positions[k].axis).norm(), 2 * tilt_tol) << "row " << k;
  }
}

TEST(HostileGeometry, PaperPartScaledToAThousandthOfAMillimetrePerMillimetre) { expect_scaled_paper_plan(1e-3); }
TEST(HostileGeometry, PaperPartScaledByAHundredth) { expect_scaled_paper_plan(1e-2); }
TEST(HostileGeometry, PaperPartScaledTenThousandTimes) { expect_scaled_paper_plan(1e4); }

// ---- a tool larger than the part ---------------------------------------------------------------------

TEST(HostileGeometry, ToolWiderThanThePart) {
  // A 10 x 10 mm dome under a tool 70 mm across: every cut rests on the part's edges or corners.
  std::vector<std::vector<Vec3>> net(3, std::vector<Vec3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) net[i][j] = Vec3(5.0 * i, 5.0 * j, (i == 1 && j == 1) ? 3 : 0);
  const Part part = Part::of_faces("small dome", {PartFace{std::make_shared<BezierPatch>(net), {}, "dome"}});
  FootprintSpec f;
  f.across_start = -20, f.across_end = 30, f.side_step = 5;
  f.along_start = -20, f.along_end = 30, f.forward_step = 2.5;
  for (const Cutter& cutter : {Cutter{CutterKind::Torus, 20, 15}, Cutter{CutterKind::Bullnose, 20, 15},
                               Cutter{CutterKind::Torus, 4, 15}}) {
    SCOPED_TRACE(std::string(to_string(cutter.kind)) + " Ro " + std::to_string(cutter.ro));
    plan_and_verify(part, cutter, make_footprint(f), 0.5);
  }
}

TEST(HostileGeometry, PlannedMotionWithAToolWiderThanThePartIsCleanOrRefused) {
  std::vector<std::vector<Vec3>> net(3, std::vector<Vec3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) net[i][j] = Vec3(5.0 * i, 5.0 * j, (i == 1 && j == 1) ? 3 : 0);
  const Part part = Part::of_faces("small dome", {PartFace{std::make_shared<BezierPatch>(net), {}, "dome"}});
  const Cutter cutter{CutterKind::Torus, 20, 15};
  try {
    plan_motion_and_verify(part, cutter, 2);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segment"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vcrf
