// Planning on parts of faces: a NURBS cylinder against the closed-form drop, and a trimmed face whose
// hole is not part of the surface (the tool sinks into it and rests on its edges, never inside).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/nurbs_shapes.h"
#include "support/part_shapes.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/footprint.h"
#include "vcrf/nurbs_patch.h"
#include "vcrf/part.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"

namespace vcrf {
namespace {

constexpr double kDropTol = 1e-6;

PlanOptions tight() {
  PlanOptions o;
  o.drop_tolerance_mm = 1e-6;
  return o;
}

/// The cylinder y^2 + (z - zc)^2 = rc^2, x in [-30, 30], over the arc of +-theta about its top: along u
/// a line (degree 1), along v the rational quadratic arc with middle weight cos(theta) (The NURBS Book,
/// eq. 7.33), its middle control point at rc / cos(theta) above the axis.
NurbsData cylinder(double zc, double rc, double theta) {
  NurbsData d;
  d.degree_u = 1, d.degree_v = 2;
  d.knots_u = {0, 0, 1, 1};
  d.knots_v = {0, 0, 0, 1, 1, 1};
  const double s = std::sin(theta), c = std::cos(theta);
  for (double x : {-30.0, 30.0}) {
    d.control_points.push_back({Vec3(x, -rc * s, zc + rc * c), Vec3(x, 0, zc + rc / c), Vec3(x, rc * s, zc + rc * c)});
    d.weights.push_back({1, c, 1});
  }
  return d;
}

std::vector<PartFace> one_face(std::shared_ptr<const Face> f, std::vector<ParamLoop> trim = {}) {
  return {PartFace{std::move(f), std::move(trim), "face"}};
}

class DropOnNurbsCylinder : public ::testing::TestWithParam<std::tuple<CutterKind, double>> {};

TEST_P(DropOnNurbsCylinder, IsTheClosedFormDrop) {
  const auto [kind, fy] = GetParam();
  const Cutter cutter{kind, 6.7, 6.0};
  const double rc = 35, zc = 5;
  const PatchSurface surface(one_face(std::make_shared<NurbsPatch>(cylinder(zc, rc, M_PI / 3))), 0.8);
  const Planner planner(surface, cutter, tight());
  const PositionReport r = planner.plan_position(Vec2(1.5, fy));
  // The major circle's nearest point is Ri from the cylinder: (rc + Ri)^2 = lateral^2 + (h - zc)^2.
  const double lateral = std::max(std::abs(fy) - cutter.ro, 0.0);
  const double h = zc + std::sqrt((rc + cutter.ri) * (rc + cutter.ri) - lateral * lateral);
  EXPECT_NEAR(r.position.drop_z + cutter.ri, h, kDropTol);
  ASSERT_TRUE(r.position.p1.has_value());
  EXPECT_NEAR(std::hypot(r.position.p1->y(), r.position.p1->z() - zc), rc, 1e-9) << "P is on the cylinder";
}

INSTANTIATE_TEST_SUITE_P(BothCutters, DropOnNurbsCylinder,
                         ::testing::Combine(::testing::Values(CutterKind::Torus, CutterKind::Bullnose),
                                            ::testing::Values(0.0, 4.0, 11.0, -9.0)));

/// The plane z = 0 over [0, 100]^2 as a bilinear Bézier, with a square hole [40, 60]^2 cut by its trim.
PatchSurface plane_with_hole(double spacing) {
  auto plane = std::make_shared<BezierPatch>(std::vector<std::vector<Vec3>>{{Vec3(0, 0, 0), Vec3(0, 100, 0)},
                                                                            {Vec3(100, 0, 0), Vec3(100, 100, 0)}});
  const ParamLoop outer{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  const ParamLoop hole{Vec2(0.4, 0.4), Vec2(0.6, 0.4), Vec2(0.6, 0.6), Vec2(0.4, 0.6)};
  return PatchSurface(one_face(plane, {outer, hole}), spacing);
}

TEST(TrimmedFace, TheToolSinksIntoAHoleAndRestsOnItsEdges) {
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const PatchSurface surface = plane_with_hole(1.0);
  const Planner planner(surface, cutter, tight());
  for (const Vec2& f : {Vec2(50, 50), Vec2(48.5, 51)}) {
    const PositionReport r = planner.plan_position(f);
    // The insert tube (radius Ri about the circle of radius Ro) meets the nearest hole edge, at
    // horizontal distance h from the axis: insert centres sqrt(Ri^2 - (h - Ro)^2) above the plane.
    const double h = std::min({f.x() - 40, 60 - f.x(), f.y() - 40, 60 - f.y()});
    EXPECT_NEAR(r.position.drop_z, std::sqrt(cutter.ri * cutter.ri - (h - cutter.ro) * (h - cutter.ro)) - cutter.ri,
                kDropTol)
        << "at (" << f.x() << ", " << f.y() << ")";
    ASSERT_TRUE(r.position.p1.has_value());
    const Vec3 p = *r.position.p1;
    EXPECT_NEAR(p.z(), 0, 1e-12);
    EXPECT_NEAR(std::max(std::abs(p.x() - 50), std::abs(p.y() - 50)), 10, 1e-6) << "P on the hole's edge";
    EXPECT_FALSE(std::abs(p.x() - 50) < 10 - 1e-6 && std::abs(p.y() - 50) < 10 - 1e-6) << "P is never in the hole";
  }
  EXPECT_FALSE(surface.height_at(Vec2(50, 50)).has_value()) << "no part over the hole";
  EXPECT_TRUE(surface.height_at(Vec2(30, 50)).has_value());
}

TEST(TrimmedFace, SamplesLieInsideTheTrimOrOnIt) {
  const PatchSurface surface = plane_with_hole(2.0);
  for (const Vec3& p : surface.samples().points)
    EXPECT_FALSE(std::abs(p.x() - 50) < 10 - 1e-9 && std::abs(p.y() - 50) < 10 - 1e-9) << p.transpose();
  int on_hole_edge = 0;
  for (const Vec3& p : surface.samples().points)
    on_hole_edge += std::abs(std::max(std::abs(p.x() - 50), std::abs(p.y() - 50)) - 10) < 1e-9;
  EXPECT_GE(on_hole_edge, 4 * 10) << "the hole's edges are sampled about a spacing apart";
}

/// The paper's footprint planned on `surface` with tight tolerances.
Toolpath paper_plan(const PartSurface& surface, const Cutter& cutter) {
  return Planner(surface, cutter, tight()).plan(make_footprint(paper_footprint()));
}

/// The same surface written differently plans to the same toolpath: the same statuses, tips within
/// `tip_mm` and axes within `axis_rad` (the planner converges to its tolerances from other samples).
void expect_same_toolpath(const Toolpath& a, const Toolpath& b, double tip_mm, double axis_rad) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  int differ = 0;
  for (std::size_t k = 0; k < a.positions.size(); ++k) {
    const ToolPosition &x = a.positions[k], &y = b.positions[k];
    const bool same = x.status == y.status && (x.tip - y.tip).norm() < tip_mm && (x.axis - y.axis).norm() < axis_rad &&
                      x.p2.has_value() == y.p2.has_value();
    if (!same && ++differ <= 5) {
      ADD_FAILURE() << "position " << k << " at (" << x.footprint.transpose() << "): tips " << x.tip.transpose()
                    << " / " << y.tip.transpose() << ", tilts " << x.tilt_deg << " / " << y.tilt_deg << ", statuses "
                    << to_string(x.status) << " / " << to_string(y.status);
    }
  }
  EXPECT_EQ(differ, 0);
}

class SameSurfaceWrittenDifferently : public ::testing::TestWithParam<const char*> {};

TEST_P(SameSurfaceWrittenDifferently, SplitIntoFourPatchesPlansTheSameToolpath) {
  const BezierPatch whole = paper_surface(GetParam());
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const Toolpath reference = paper_plan(PatchSurface(whole, 1.0), cutter);
  // Cut off the centre lines (where the paper's surfaces are symmetric), so that contacts fall on both
  // sides of the seams and on them.
  const Part split = test::part_of_patches(test::split_bezier(whole, 0.37, 0.61));
  const PatchSurface surface(split.faces(), 1.0);
  const Toolpath path = paper_plan(surface, cutter);
  expect_same_toolpath(reference, path, 1e-5, 1e-5);
  // Each contact is named on the face it lies on: its XY is over that sub-patch's part of the square.
  int on_each[4] = {0, 0, 0, 0};
  for (const ToolPosition& p : path.positions) {
    if (!p.p1) continue;
    ASSERT_GE(p.p1_face, 0);
    ++on_each[p.p1_face];
    const Vec2 uv = p.p1->head<2>() / 150;  // the paper's square: x = 150 u, y = 150 v
    const int expected = (uv.x() > 0.37 ? 2 : 0) + (uv.y() > 0.61 ? 1 : 0);  // split_bezier's order
    const bool on_seam = std::abs(uv.x() - 0.37) < 1e-6 || std::abs(uv.y() - 0.61) < 1e-6;
    if (!on_seam) {
      EXPECT_EQ(p.p1_face, expected) << "P at " << p.p1->transpose();
    }
  }
  for (int f = 0; f < 4; ++f) {
    EXPECT_GT(on_each[f], 20) << "face " << f;
  }
}

TEST_P(SameSurfaceWrittenDifferently, AsABsplineWithInsertedKnotsPlansTheSameToolpath) {
  const BezierPatch whole = paper_surface(GetParam());
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  const Toolpath reference = paper_plan(PatchSurface(whole, 1.0), cutter);
  NurbsData d = test::bezier_as_bspline(whole);
  d = test::insert_knot_u(test::insert_knot_u(d, 0.3), 0.3);  // a double interior knot
  d = test::insert_knot_v(d, 0.55);
  const Toolpath path = paper_plan(PatchSurface(one_face(std::make_shared<NurbsPatch>(d)), 1.0), cutter);
  expect_same_toolpath(reference, path, 1e-5, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(PaperSurfaces, SameSurfaceWrittenDifferently, ::testing::Values("convex", "concave", "saddle"));

}  // namespace
}  // namespace vcrf
