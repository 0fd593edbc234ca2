// Planner::axial_gap against closed forms on a plane, and Planner::retilted: any tilt between 0 and the
// planned one about the pseudo-insert axis is gouge-free by the independent verifier and still touches
// at P.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vcrf/error.h"
#include "support/grid_mesh.h"
#include "vcrf/patch_surface.h"
#include "vcrf/smoothed_mesh_surface.h"
#include "vcrf/tessellate.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

BezierPatch plane_z0() {
  return BezierPatch({{Vec3(-60, -60, 0), Vec3(-60, 60, 0)}, {Vec3(60, -60, 0), Vec3(60, 60, 0)}});
}

ToolPosition pose(const Vec3& tip, const Vec3& axis) {
  ToolPosition p;
  p.tip = tip;
  p.axis = axis.normalized();
  return p;
}

TEST(AxialGap, VerticalTorusAbovePlaneIsTheTipHeight) {
  const PatchSurface surface(plane_z0(), 1.0);
  const Planner planner(surface, kTorus);
  for (double h : {3.0, 0.25, 1e-3, 0.0}) {
    const std::optional<double> gap = planner.axial_gap(pose(Vec3(1.3, -2.1, h), Vec3(0, 0, 1)));
    ASSERT_TRUE(gap);
    EXPECT_NEAR(*gap, h, 1e-9) << "tip height " << h;
  }
}

TEST(AxialGap, KnownGougeDepthIsNegative) {
  const PatchSurface surface(plane_z0(), 1.0);
  const Planner planner(surface, kTorus);
  const std::optional<double> gap = planner.axial_gap(pose(Vec3(4, 5, -0.3), Vec3(0, 0, 1)));
  ASSERT_TRUE(gap);
  EXPECT_NEAR(*gap, -0.3, 1e-9);
}

TEST(AxialGap, TiltedTorusAbovePlaneIsItsLowestPointOverTheAxisSlope) {
  // Axis at theta from the vertical: the insert-centre circle's lowest point is Ro sin(theta) below its
  // centre C = tip + Ri t, the torus's lowest point Ri below that; moving d along the axis lowers it by
  // d cos(theta).
  const PatchSurface surface(plane_z0(), 1.0);
  const Planner planner(surface, kTorus);
  for (double theta_deg : {5.0, 20.0, 40.0}) {
    for (double h : {10.0, 6.0}) {
      const double th = theta_deg * kDeg;
      const Vec3 axis(std::sin(th) * std::cos(0.7), std::sin(th) * std::sin(0.7), std::cos(th));
      const double lowest = h + kTorus.ri * std::cos(th) - kTorus.ro * std::sin(th) - kTorus.ri;
      const std::optional<double> gap = planner.axial_gap(pose(Vec3(2, -3, h), axis));
      ASSERT_TRUE(gap);
      EXPECT_NEAR(*gap, lowest / std::cos(th), 1e-7) << theta_deg << " deg, tip height " << h;
    }
  }
}

TEST(AxialGap, NoneFarFromThePart) {
  const PatchSurface surface(plane_z0(), 1.0);
  const Planner planner(surface, kTorus);
  EXPECT_FALSE(planner.axial_gap(pose(Vec3(500, 500, 1), Vec3(0, 0, 1))));
}

TEST(AxialGap, RefusesANonUnitAxis) {
  const PatchSurface surface(plane_z0(), 1.0);
  const Planner planner(surface, kTorus);
  ToolPosition p = pose(Vec3(0, 0, 1), Vec3(0, 0, 1));
  p.axis = Vec3(0, 0, 2);
  EXPECT_THROW((void)planner.axial_gap(p), InputError);
}

TEST(AxialGap, PlannedPositionsTouch) {
  const BezierPatch patch = paper_surface("concave");
  const PatchSurface surface(patch, 1.0);
  const Planner planner(surface, kTorus);
  for (const Vec2& xy : {Vec2(36, 40), Vec2(72, 76), Vec2(110, 20)}) {
    const ToolPosition p = planner.plan_position(xy).position;
    const std::optional<double> gap = planner.axial_gap(p);
    ASSERT_TRUE(gap);
    EXPECT_NEAR(*gap, 0, 1e-6) << "at " << xy.transpose();
  }
}

TEST(AxialGap, ASettleOfATenthOfAMicronReadsTheChordsGapsWithinAMicron) {
  // The motion between two planned neighbours (the chord check's poses): where tool and surface nearly
  // conform, the touch is flat along a curve; the search settled at 1e-7 mm ends there and reads the gap
  // high (a lower touch) by at most ten times that, never low.
  for (const char* name : {"convex", "concave", "saddle"}) {
    const BezierPatch patch = paper_surface(name);
    const PatchSurface surface(patch, 1.0);
    const Planner planner(surface, kTorus);
    for (const Vec2& xy : {Vec2(70, 70), Vec2(40, 110)}) {
      const ToolPosition a = planner.plan_position(xy).position, b = planner.plan_position(xy + Vec2(2, 0)).position;
      for (double s : {0.25, 0.5, 0.75}) {
        ToolPosition m = a;
        m.tip = (1 - s) * a.tip + s * b.tip;
        m.axis = ((1 - s) * a.axis + s * b.axis).normalized();
        const std::optional<double> exact = planner.axial_gap(m), settled = planner.axial_gap(m, 1e-7);
        ASSERT_TRUE(exact && settled);
        EXPECT_GE(*settled, *exact - 1e-12) << name << " at " << xy.transpose() << " s " << s;
        EXPECT_LE(*settled, *exact + 1e-6) << name << " at " << xy.transpose() << " s " << s;
      }
    }
  }
}

class Retilt : public ::testing::TestWithParam<const char*> {};

TEST_P(Retilt, AnyTiltBetweenZeroAndThePlannedOneIsGougeFreeAndTouchesAtP) {
  const BezierPatch patch = paper_surface(GetParam());
  const PatchSurface surface(patch, 1.0);
  const Planner planner(surface, kTorus);
  Toolpath path;
  int tilted = 0;
  for (double x = 10; x < 150; x += 27) {
    for (double y = 8; y < 150; y += 23) {
      const ToolPosition p = planner.plan_position(Vec2(x, y)).position;
      if (p.tilt_deg == 0) continue;
      ++tilted;
      EXPECT_EQ(planner.retilted(p, p.tilt_deg).status, p.status) << "an unchanged tilt keeps the position";
      for (double f : {0.0, 0.1, 0.5, 0.9, 0.999}) {
        const ToolPosition r = planner.retilted(p, f * p.tilt_deg);
        EXPECT_EQ(r.status, ContactStatus::Blended);
        EXPECT_FALSE(r.p2);
        EXPECT_NEAR(std::acos(r.axis.z()), std::abs(f * p.tilt_deg) * kDeg, 1e-12) << "tilted about a horizontal axis";
        const std::optional<double> gap = planner.axial_gap(r);
        ASSERT_TRUE(gap);
        EXPECT_NEAR(*gap, 0, 1e-6) << "still touching, at (" << x << ", " << y << ") f " << f;
        path.positions.push_back(r);
      }
    }
  }
  EXPECT_GT(tilted, 20);
  VerifyOptions vo;
  vo.tolerance_mm = 1e-3;
  vo.check_motion = false;  // unrelated poses side by side: each is judged, not the moves between them
  const VerifyReport report = verify_toolpath(path, patch, kTorus, vo);
  EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
  EXPECT_EQ(report.with_p1, static_cast<int>(path.positions.size()));
  EXPECT_LT(report.worst_gouge_mm, 1e-5);
  EXPECT_LT(report.worst_contact_error_mm, 1e-5) << "P stays on the tool";
}

INSTANTIATE_TEST_SUITE_P(PaperSurfaces, Retilt, ::testing::Values("convex", "concave", "saddle"));

TEST(AxialGap, OnAMeshModelIsMeasuredToTheMeshItself) {
  // A flat grid mesh at z = 2: its smooth model is the same plane, the gap is the tip's height over it.
  const TriangleMesh mesh = test::grid_mesh([](double, double) { return 2.0; }, -40, 40, -40, 40, 40);
  const SmoothedMeshSurface model(mesh, 1.0);
  const Planner planner(model, kTorus);
  const std::optional<double> gap = planner.axial_gap(pose(Vec3(0.3, 0.7, 2.5), Vec3(0, 0, 1)));
  ASSERT_TRUE(gap);
  EXPECT_NEAR(*gap, 0.5, 1e-9);
}

TEST(Retilt, OnAMeshModelTheTurnedPoseTouchesTheMeshWithoutGouging) {
  const TriangleMesh mesh = tessellate(paper_surface("concave"), 60, 60);
  const SmoothedMeshSurface model(mesh, 1.0);
  const Planner planner(model, kTorus);
  Toolpath path;
  for (const Vec2& xy : {Vec2(36, 40), Vec2(72, 76), Vec2(110, 60), Vec2(60, 120)}) {
    const ToolPosition p = planner.plan_position(xy).position;
    ASSERT_NE(p.tilt_deg, 0) << "at " << xy.transpose();
    for (double f : {0.0, 0.5, 0.9}) {
      const ToolPosition r = planner.retilted(p, f * p.tilt_deg);
      EXPECT_EQ(r.status, ContactStatus::Blended);
      const std::optional<double> gap = planner.axial_gap(r);
      ASSERT_TRUE(gap);
      EXPECT_NEAR(*gap, 0, 1e-6) << "touched to the mesh, at " << xy.transpose() << " f " << f;
      path.positions.push_back(r);
    }
  }
  VerifyOptions vo;
  vo.tolerance_mm = 1e-3;
  vo.check_motion = false;  // unrelated poses side by side: each is judged, not the moves between them
  const VerifyReport report = verify_toolpath(path, mesh, kTorus, vo);
  EXPECT_TRUE(report.passed) << format_verify_report(report, vo);
  EXPECT_LT(report.worst_gouge_mm, 1e-5);
}

TEST(Retilt, RefusesATiltBeyondThePlannedOneOrOfTheOtherSign) {
  const PatchSurface surface(paper_surface("concave"), 1.0);
  const Planner planner(surface, kTorus);
  const ToolPosition p = planner.plan_position(Vec2(72, 76)).position;
  ASSERT_NE(p.tilt_deg, 0);
  EXPECT_THROW((void)planner.retilted(p, -0.5 * p.tilt_deg), InputError);
  EXPECT_THROW((void)planner.retilted(p, 1.5 * p.tilt_deg), InputError);
  ToolPosition off = p;
  off.p1.reset();
  EXPECT_THROW((void)planner.retilted(off, 0), InputError);
}

}  // namespace
}  // namespace vcrf
