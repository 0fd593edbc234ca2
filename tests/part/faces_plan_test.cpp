// Planning on parts of faces: a NURBS cylinder against the closed-form drop, and a trimmed face whose
// hole is not part of the surface (the tool sinks into it and rests on its edges, never inside).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "vcrf/bezier_patch.h"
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
/// eq. 7.33), its middle control point at rc / cos(theta) above the axis. With `extra_knot` a knot is
/// inserted in v by hand: the same surface.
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

}  // namespace
}  // namespace vcrf
