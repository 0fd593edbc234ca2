// Tests of the independent gouge verifier: exact point depths for both cutters, then whole-toolpath
// checks on surfaces whose answer is known in closed form (planes, a parabolic cylinder) and against a
// brute-force search on a paper surface.
#include "vcrf/verifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "verify/penetration.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

using verify::distance_to_tool_surface;
using verify::penetration_depth;

constexpr double kRo = 6.7, kRi = 6.0;

Cutter torus() { return Cutter{CutterKind::Torus, kRo, kRi}; }
Cutter bullnose() { return Cutter{CutterKind::Bullnose, kRo, kRi}; }

/// Orthonormal frame (e1, e2, t) with t the given unit axis.
struct Frame {
  Vec3 e1, e2, t;
};
Frame frame_of(const Vec3& axis) {
  const Vec3 t = axis.normalized();
  const Vec3 helper = std::abs(t.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = t.cross(helper).normalized();
  return Frame{e1, t.cross(e1), t};
}

/// The point at distance rho from the axis, angle phi round it, height h along it, from centre c.
Vec3 at_cylindrical(const Vec3& c, const Frame& f, double rho, double phi, double h) {
  return c + rho * (std::cos(phi) * f.e1 + std::sin(phi) * f.e2) + h * f.t;
}

// ------------------------------------------------------------------------------------ penetration

TEST(Penetration, TorusVerticalAxisKnownPoints) {
  const Cutter cut = torus();
  const Vec3 c(1, 2, 3), z(0, 0, 1);
  // On the axis every point of the major circle is equally near: D = sqrt(Ro^2 + h^2).
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 0, -6)), 6 - std::sqrt(6.7 * 6.7 + 36), 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c), 6 - 6.7, 1e-12);  // the centre is in the hole
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 0, 10)), 6 - std::sqrt(6.7 * 6.7 + 100), 1e-12);
  // The lowest point of the tube, and points above it inside the insert.
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(6.7, 0, -6)), 0, 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, -6.7, -5.5)), 0.5, 1e-12);
  // In the plane of the major circle: D = |rho - Ro|.
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 8.7, 0)), 4, 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(1.8, 2.4, 0)), 6 - 3.7, 1e-12);  // rho = 3
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(20, 0, 0)), 6 - 13.3, 1e-12);
  // Off-plane, off-axis: rho = 5, h = -3 -> D = sqrt(1.7^2 + 9).
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(3, -4, -3)), 6 - std::sqrt(1.7 * 1.7 + 9), 1e-12);
}

TEST(Penetration, BullnoseVerticalAxisKnownPoints) {
  const Cutter cut = bullnose();
  const Vec3 c(-4, 0.5, 10), z(0, 0, 1);
  // Under the flat disk the distance is just the height: D = |h|.
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 0, -6)), 0, 1e-12);  // the tip
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 0, -5.9)), 0.1, 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(3, 4, -5.99)), 0.01, 1e-12);  // rho = 5 < Ro
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(0, 0, -7)), -1, 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c), 6, 1e-12);  // the centre is solid, unlike a torus
  // Beyond the disk rim the torus formula applies: rho = 9.7, h = -4 -> D = 5.
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(9.7, 0, -4)), 1, 1e-12);
  EXPECT_NEAR(penetration_depth(cut, c, z, c + Vec3(-10, 0, -2)), 6 - std::sqrt(3.3 * 3.3 + 4), 1e-12);
}

TEST(Penetration, DistanceToToolSurfaceIsTheAbsoluteDepth) {
  for (const Cutter& cut : {torus(), bullnose()}) {
    const Vec3 c(0, 0, 0), z(0, 0, 1);
    EXPECT_NEAR(distance_to_tool_surface(cut, c, z, Vec3(6.7, 0, -5.5)), 0.5, 1e-12);
    EXPECT_NEAR(distance_to_tool_surface(cut, c, z, Vec3(6.7, 0, -6.25)), 0.25, 1e-12);
    EXPECT_NEAR(distance_to_tool_surface(cut, c, z, Vec3(0, 12.7, 0)), 0, 1e-12);
    EXPECT_NEAR(distance_to_tool_surface(cut, c, z, Vec3(0, 20, 0)), 7.3, 1e-12);
  }
}

TEST(Penetration, HorizontalAxisKnownPoints) {
  // Axis along x: h = x, rho = |(y, z)|.
  const Vec3 c(0, 0, 0), ax(1, 0, 0);
  EXPECT_NEAR(penetration_depth(torus(), c, ax, Vec3(-6, 6.7, 0)), 0, 1e-12);
  EXPECT_NEAR(penetration_depth(torus(), c, ax, Vec3(0, 0, 7.7)), 5, 1e-12);
  EXPECT_NEAR(penetration_depth(torus(), c, ax, Vec3(-6, 0, 0)), 6 - std::sqrt(6.7 * 6.7 + 36), 1e-12);
  EXPECT_NEAR(penetration_depth(bullnose(), c, ax, Vec3(-6, 0, 0)), 0, 1e-12);
  EXPECT_NEAR(penetration_depth(bullnose(), c, ax, Vec3(5.5, 3, 4)), 0.5, 1e-12);
}

TEST(Penetration, TiltedAxesDependOnlyOnRhoAndHeight) {
  struct Case {
    double rho, h, torus_depth, bullnose_depth;
  };
  const Case cases[] = {
      {6.7, -6, 0, 0},
      {0, -6, 6 - std::sqrt(6.7 * 6.7 + 36), 0},
      {0, 0, 6 - 6.7, 6},
      {8.7, 0, 4, 4},
      {3, -5, 6 - std::sqrt(3.7 * 3.7 + 25), 1},
      {9.7, 4, 1, 1},
      {20, -1, 6 - std::sqrt(13.3 * 13.3 + 1), 6 - std::sqrt(13.3 * 13.3 + 1)},
  };
  const Vec3 c(12, -7, 40);
  for (const Vec3& axis : {Vec3(std::sin(0.3), 0, std::cos(0.3)), Vec3(0.2, -0.5, 0.8).normalized(),
                           Vec3(-0.6, 0.1, 0.3).normalized()}) {
    const Frame f = frame_of(axis);
    for (const Case& k : cases)
      for (double phi : {0.0, 1.1, 2.9, 4.4}) {
        const Vec3 x = at_cylindrical(c, f, k.rho, phi, k.h);
        EXPECT_NEAR(penetration_depth(torus(), c, f.t, x), k.torus_depth, 1e-11);
        EXPECT_NEAR(penetration_depth(bullnose(), c, f.t, x), k.bullnose_depth, 1e-11);
        EXPECT_NEAR(distance_to_tool_surface(torus(), c, f.t, x), std::abs(k.torus_depth), 1e-11);
      }
  }
}

// --------------------------------------------------------------------------------------- surfaces

/// Bilinear (degree 1 x 1) patch over [x0, x0 + size] x [y0, y0 + size] on the plane z = m x.
BezierPatch plane_patch(double m = 0, double size = 40, double x0 = 0, double y0 = 0) {
  auto p = [&](double x, double y) { return Vec3(x, y, m * x); };
  return BezierPatch({{p(x0, y0), p(x0, y0 + size)}, {p(x0 + size, y0), p(x0 + size, y0 + size)}});
}

/// z = -k x^2 over x in [-half, half], y in [0, length]: degree 2 in u (a parabola is a quadratic
/// Bézier curve; the middle control point is where the end tangents meet, z = +k half^2), degree 1 in v.
BezierPatch parabolic_cylinder(double k, double half, double length) {
  const double zc = k * half * half;
  std::vector<std::vector<Vec3>> net{{Vec3(-half, 0, -zc), Vec3(-half, length, -zc)},
                                     {Vec3(0, 0, zc), Vec3(0, length, zc)},
                                     {Vec3(half, 0, -zc), Vec3(half, length, -zc)}};
  return BezierPatch(std::move(net));
}

/// z = k x^2 over x in [x0, x1], y in [0, length]: the middle control point is where the end
/// tangents meet, z = k x0 x1.
BezierPatch parabolic_trough(double k, double x0, double x1, double length) {
  auto row = [&](double x, double z) { return std::vector<Vec3>{Vec3(x, 0, z), Vec3(x, length, z)}; };
  return BezierPatch({row(x0, k * x0 * x0), row(0.5 * (x0 + x1), k * x0 * x1), row(x1, k * x1 * x1)});
}

/// A wall through the line {s along, |s| <= 20}, rising with horizontal lean `lean` per mm of height
/// towards the horizontal unit normal `side`: Q(s, z) = s along + z (e_z + lean side), |z| <= 20.
BezierPatch wall(const Vec3& along, const Vec3& side, double lean) {
  auto q = [&](double s, double z) { return Vec3(s * along + z * (Vec3(0, 0, 1) + lean * side)); };
  return BezierPatch({{q(-20, -20), q(20, -20)}, {q(-20, 20), q(20, 20)}});
}

ToolPosition cut_at(const Vec3& tip, const Vec3& axis = Vec3(0, 0, 1)) {
  ToolPosition p;
  p.kind = PositionKind::Cut;
  p.tip = tip;
  p.axis = axis;
  p.footprint = Vec2(tip.x(), tip.y());
  p.drop_z = tip.z();
  return p;
}

Toolpath path_of(std::vector<ToolPosition> positions) { Toolpath path; path.positions = std::move(positions); return path; }

/// max over (u, v) of the depth, by a 300 x 300 scan of the parameter box around (u0, v0) and then a
/// 160 x 160 scan of +-2 coarse steps around the best, with the library's own patch evaluation.
double brute_force_depth(const BezierPatch& s, const Cutter& cut, const Vec3& centre, const Vec3& axis, double u0,
                         double v0, double half) {
  double best = -1e300, bu = u0, bv = v0;
  auto scan = [&](double ulo, double uhi, double vlo, double vhi, int n) {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double u = std::clamp(ulo + (uhi - ulo) * i / n, 0.0, 1.0);
        const double v = std::clamp(vlo + (vhi - vlo) * j / n, 0.0, 1.0);
        const double d = penetration_depth(cut, centre, axis, s.point(u, v));
        if (d > best) {
          best = d;
          bu = u;
          bv = v;
        }
      }
  };
  scan(u0 - half, u0 + half, v0 - half, v0 + half, 300);
  const double step = 2 * half / 300;
  const double cu = bu, cv = bv;
  scan(cu - 2 * step, cu + 2 * step, cv - 2 * step, cv + 2 * step, 160);
  return best;
}

// ----------------------------------------------------------------------------------------- verify

TEST(Verifier, TorusTouchingFlatPlaneHasZeroGougeAndContactOnBothSurfaces) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(20 + kRo, 20, 0);  // on the lowest circle of the tube
  const VerifyReport r = verify_toolpath(path_of({pos}), plane_patch(), torus());
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_NEAR(r.worst_gouge_mm, 0, 1e-9);
  EXPECT_EQ(r.worst_gouge_position, 0);
  EXPECT_NEAR(r.worst_gouge_point.z(), 0, 1e-12);
  EXPECT_NEAR((r.worst_gouge_point - Vec3(20, 20, 0)).norm(), kRo, 1e-3);  // somewhere on the circle
  const PositionCheck& c = r.checks[0];
  EXPECT_TRUE(c.has_p1);
  EXPECT_FALSE(c.has_p2);
  EXPECT_NEAR(c.p1_surface_mm, 0, 1e-9);
  EXPECT_NEAR(c.p1_tool_mm, 0, 1e-12);
  EXPECT_FALSE(c.gouge);
  EXPECT_FALSE(c.contact_off);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.positions, 1);
  EXPECT_EQ(r.cut_positions, 1);
  EXPECT_EQ(r.checked, 1);
  EXPECT_EQ(r.with_p1, 1);
  EXPECT_EQ(r.with_p2, 0);
  EXPECT_EQ(r.gouging, 0);
}

TEST(Verifier, TorusLoweredIntoFlatPlaneGougesByTheDrop) {
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(20, 20, -0.01))}), plane_patch(), torus());
  EXPECT_NEAR(r.worst_gouge_mm, 0.01, 1e-7);
  EXPECT_NEAR(r.checks[0].max_penetration_mm, 0.01, 1e-7);
  EXPECT_TRUE(r.checks[0].gouge);
  EXPECT_EQ(r.gouging, 1);
  EXPECT_FALSE(r.passed);
  // The deepest points of a torus in a plane lie under the tube, on the circle rho = Ro.
  EXPECT_NEAR((r.worst_gouge_point - Vec3(20, 20, 0)).norm(), kRo, 1e-3);
}

TEST(Verifier, GougeBelowToleranceIsNotFlagged) {
  VerifyOptions opt;
  opt.tolerance_mm = 0.02;
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(20, 20, -0.01))}), plane_patch(), torus(), opt);
  EXPECT_NEAR(r.worst_gouge_mm, 0.01, 1e-7);
  EXPECT_FALSE(r.checks[0].gouge);
  EXPECT_TRUE(r.passed);
}

TEST(Verifier, TorusLoweredAtThePatchCornerStillFindsTheGouge) {
  // Only a quarter of the tube's circle lies over the patch: the search is clamped to [0, 1]^2.
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(0, 0, -0.02))}), plane_patch(), torus());
  EXPECT_NEAR(r.worst_gouge_mm, 0.02, 1e-7);
}

TEST(Verifier, BullnoseNormalToTiltedPlaneLiesFlatOnIt) {
  const double m = 0.4;
  const Vec3 n = Vec3(-m, 0, 1).normalized();  // normal of z = m x
  const Vec3 tip(30, 20, m * 30);
  ToolPosition pos = cut_at(tip, n);
  pos.p1 = tip;
  const BezierPatch plane = plane_patch(m, 60);
  const VerifyReport flat = verify_toolpath(path_of({pos}), plane, bullnose());
  EXPECT_NEAR(flat.worst_gouge_mm, 0, 1e-9);
  EXPECT_NEAR(flat.checks[0].p1_surface_mm, 0, 1e-9);
  EXPECT_NEAR(flat.checks[0].p1_tool_mm, 0, 1e-9);
  EXPECT_TRUE(flat.passed);

  const VerifyReport torus_touch = verify_toolpath(path_of({pos}), plane, torus());  // touches on its circle
  EXPECT_NEAR(torus_touch.worst_gouge_mm, 0, 1e-9);
  EXPECT_TRUE(torus_touch.checks[0].contact_off);  // the tip is not on a torus
  EXPECT_NEAR(torus_touch.checks[0].p1_tool_mm, std::sqrt(kRo * kRo + kRi * kRi) - kRi, 1e-9);

  const VerifyReport sunk = verify_toolpath(path_of({cut_at(tip - 0.01 * n, n)}), plane, bullnose());
  EXPECT_NEAR(sunk.worst_gouge_mm, 0.01, 1e-7);
  EXPECT_FALSE(sunk.passed);
}

TEST(Verifier, TiltedBullnoseOnTiltedPlaneTouchesAtTheRim) {
  // Axis tilted by 'a' from the plane normal n, within the x z plane: the solid (disk + ball of radius
  // Ri) reaches Ro sin a + Ri below C along -n (the low point of the disk rim, then the insert radius).
  const double m = -0.25, a = 0.2;
  const Vec3 n = Vec3(-m, 0, 1).normalized();
  const Vec3 along = Vec3(1, 0, m).normalized();  // in the plane, in the x z plane
  const Vec3 axis = std::cos(a) * n + std::sin(a) * along;
  const Vec3 surface_point(25, 25, m * 25);
  const Vec3 centre = surface_point + (kRi + kRo * std::sin(a)) * n;
  const Vec3 tip = centre - kRi * axis;
  const VerifyReport r = verify_toolpath(path_of({cut_at(tip, axis)}), plane_patch(m, 50), bullnose());
  EXPECT_NEAR(r.worst_gouge_mm, 0, 1e-9);
  const VerifyReport sunk = verify_toolpath(path_of({cut_at(tip - 0.05 * n, axis)}), plane_patch(m, 50), bullnose());
  EXPECT_NEAR(sunk.worst_gouge_mm, 0.05, 1e-7);
}

TEST(Verifier, BullnoseOnTheCrestOfAConvexParabolicCylinder) {
  // z = -k x^2 lies below the tip plane z = 0 and touches it along the crest x = 0.
  const BezierPatch crest = parabolic_cylinder(0.01, 30, 40);
  ToolPosition pos = cut_at(Vec3(0, 20, 0));
  pos.p1 = Vec3(0, 20 + 3, 0);
  const VerifyReport r = verify_toolpath(path_of({pos}), crest, bullnose());
  EXPECT_NEAR(r.worst_gouge_mm, 0, 1e-9);
  EXPECT_NEAR(r.worst_gouge_point.x(), 0, 1e-3);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0, 1e-9);
  EXPECT_TRUE(r.passed);
  // Lowered by 0.01, the deepest point is still on the crest.
  const VerifyReport sunk = verify_toolpath(path_of({cut_at(Vec3(0, 20, -0.01))}), crest, bullnose());
  EXPECT_NEAR(sunk.worst_gouge_mm, 0.01, 1e-7);
  // A point 0.05 above the crest is 0.05 from the surface (the closest point is on the crest).
  ToolPosition off = pos;
  off.p1 = Vec3(0, 18, 0.05);
  const VerifyReport o = verify_toolpath(path_of({off}), crest, bullnose());
  EXPECT_NEAR(o.checks[0].p1_surface_mm, 0.05, 1e-9);
}

TEST(Verifier, TorusFlankAgainstAVerticalWall) {
  // The wall x = 0 is Ro + Ri - 0.01 from the axis: only the outer flank of the tube, at the edge of
  // the tool's reach, cuts it, by 0.01 at the height of C.
  const double gap = kRo + kRi - 0.01;
  ToolPosition pos = cut_at(Vec3(gap, 0, -kRi));
  pos.p1 = Vec3(0, 0, 0);
  const VerifyReport r = verify_toolpath(path_of({pos}), wall(Vec3(0, 1, 0), Vec3(1, 0, 0), 0), torus());
  EXPECT_EQ(r.checked, 1);
  EXPECT_NEAR(r.worst_gouge_mm, 0.01, 1e-7);
  EXPECT_NEAR(r.worst_gouge_point.norm(), 0, 1e-3);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0, 1e-9);
  EXPECT_NEAR(r.checks[0].p1_tool_mm, 0.01, 1e-9);
}

TEST(Verifier, TorusFlankAgainstLeaningWallsOnEverySide) {
  // Walls leaning towards or away from a vertical torus whose axis is 12.2 mm away: the gouge lies
  // at the edge of the tool's reach, in each of the four horizontal directions from C in turn (so
  // every side of the bucket search is needed). Checked against a brute-force scan.
  struct Case {
    Vec3 along, side;
    double lean;
  };
  const Case cases[] = {{Vec3(0, 1, 0), Vec3(1, 0, 0), 0.5},  {Vec3(0, 1, 0), Vec3(1, 0, 0), -0.5},
                        {Vec3(0, 1, 0), Vec3(-1, 0, 0), 0.5}, {Vec3(1, 0, 0), Vec3(0, 1, 0), 0.5},
                        {Vec3(1, 0, 0), Vec3(0, -1, 0), 0.5}, {Vec3(1, 0, 0), Vec3(0, -1, 0), -0.3}};
  for (const Case& k : cases) {
    const BezierPatch w = wall(k.along, k.side, k.lean);
    const Vec3 centre = 12.2 * k.side, z(0, 0, 1);
    const VerifyReport r = verify_toolpath(path_of({cut_at(centre - kRi * z, z)}), w, torus());
    const double expected = brute_force_depth(w, torus(), centre, z, 0.5, 0.5, 0.3);
    EXPECT_GT(expected, 0.05);
    EXPECT_NEAR(r.worst_gouge_mm, expected, 2e-6) << k.side.transpose() << " lean " << k.lean;
  }
}

/// (x, y, z) turned by `quarters` quarter turns about the z axis, exactly (no rounding).
Vec3 quarter_turn(const Vec3& p, int quarters) {
  Vec3 q = p;
  for (int k = 0; k < quarters; ++k) q = Vec3(-q.y(), q.x(), q.z());
  return q;
}

BezierPatch quarter_turn(const BezierPatch& s, int quarters) {
  std::vector<std::vector<Vec3>> net(s.degree_u() + 1, std::vector<Vec3>(s.degree_v() + 1));
  for (int i = 0; i <= s.degree_u(); ++i)
    for (int j = 0; j <= s.degree_v(); ++j) net[i][j] = quarter_turn(s.control_point(i, j), quarters);
  return BezierPatch(std::move(net));
}

TEST(Verifier, FindsTheDeeperOfTwoNearlyEqualGouges) {
  // A vertical torus in a concave trough z = k x^2 cuts both flanks, near x = +-7.58; shifted by e the
  // two depths differ by ~1e-4 only, less than the sampling error, and on this (deliberately
  // asymmetric) grid the deepest sample lies on the shallower side. Refining several separated
  // maxima must still return the deeper one. The set-up is turned to face the four directions.
  const BezierPatch trough = parabolic_trough(0.01, -29.92, 30.05, 40);
  const Vec3 tip(-0.0004, 20, 0.4), z(0, 0, 1);
  const Vec3 centre = tip + kRi * z;
  auto u_of = [](double x) { return (x + 29.92) / (30.05 + 29.92); };
  const double left = brute_force_depth(trough, torus(), centre, z, u_of(-7.58), 0.5, 0.02);
  const double right = brute_force_depth(trough, torus(), centre, z, u_of(7.58), 0.5, 0.02);
  ASSERT_GT(left - right, 5e-5);  // the set-up: the left flank is the deeper one
  for (int quarters = 0; quarters < 4; ++quarters) {
    const VerifyReport r =
        verify_toolpath(path_of({cut_at(quarter_turn(tip, quarters), z)}), quarter_turn(trough, quarters), torus());
    EXPECT_NEAR(r.worst_gouge_mm, left, 2e-7) << quarters << " quarter turns";
    EXPECT_LT(quarter_turn(r.worst_gouge_point, 4 - quarters).x(), 0) << quarters << " quarter turns";
  }
}

TEST(Verifier, SecondContactOffTheSurfaceIsFlagged) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(20 + kRo, 20, 0);
  pos.p2 = Vec3(20 - kRo, 20, 0.05);  // 0.05 above the plane, and 0.05 inside the tube
  const VerifyReport r = verify_toolpath(path_of({pos}), plane_patch(), torus());
  const PositionCheck& c = r.checks[0];
  EXPECT_TRUE(c.has_p2);
  EXPECT_NEAR(c.p2_surface_mm, 0.05, 1e-9);
  EXPECT_NEAR(c.p2_tool_mm, 0.05, 1e-9);
  EXPECT_NEAR(c.p1_surface_mm, 0, 1e-9);
  EXPECT_TRUE(c.contact_off);
  EXPECT_FALSE(c.gouge);
  EXPECT_EQ(r.contacts_off, 1);
  EXPECT_EQ(r.with_p2, 1);
  EXPECT_NEAR(r.worst_contact_error_mm, 0.05, 1e-9);
  EXPECT_EQ(r.worst_contact_position, 0);
  EXPECT_FALSE(r.passed);
}

TEST(Verifier, ContactJustWithinToleranceIsAccepted) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(20 + kRo, 20, 0.0005);  // 0.0005 from the plane and from the tube
  const VerifyReport r = verify_toolpath(path_of({pos}), plane_patch(), torus());
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0.0005, 1e-9);
  EXPECT_FALSE(r.checks[0].contact_off);
  EXPECT_TRUE(r.passed);
}

TEST(Verifier, ContactOffThePatchIsMeasuredToItsBoundary) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(-3, 20, 4);  // beyond the edge x = 0: nearest surface point (0, 20, 0), distance 5
  const VerifyReport r = verify_toolpath(path_of({pos}), plane_patch(), torus());
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 5, 1e-9);
  EXPECT_TRUE(r.checks[0].contact_off);
  // Far beyond the tool's reach from every sample horizontally: the nearest sample is searched for
  // among all of them. Nearest surface point (40, 0, 0).
  pos.p1 = Vec3(100, -80, 0);
  const VerifyReport far = verify_toolpath(path_of({pos}), plane_patch(), torus());
  EXPECT_NEAR(far.checks[0].p1_surface_mm, 100, 1e-9);
}

TEST(Verifier, WorstPositionIsTheDeepestAndLiftsAreSkipped) {
  ToolPosition lift = cut_at(Vec3(20, 20, -3));  // deep in the plane, but a lift: not checked
  lift.kind = PositionKind::Lift;
  lift.status = ContactStatus::Lift;
  ToolPosition a = cut_at(Vec3(10, 10, 0)), b = cut_at(Vec3(20, 20, -0.03)), c = cut_at(Vec3(30, 30, -0.005));
  b.pass = 3;
  b.index = 17;
  const VerifyReport r = verify_toolpath(path_of({a, lift, b, c}), plane_patch(), torus());
  EXPECT_EQ(r.positions, 4);
  EXPECT_EQ(r.cut_positions, 3);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_EQ(r.checks[0].position, 0);
  EXPECT_EQ(r.checks[1].position, 2);
  EXPECT_EQ(r.checks[2].position, 3);
  EXPECT_EQ(r.gouging, 2);
  EXPECT_EQ(r.worst_gouge_position, 2);
  EXPECT_NEAR(r.worst_gouge_mm, 0.03, 1e-7);
  EXPECT_NEAR(r.checks[2].max_penetration_mm, 0.005, 1e-7);
  const std::string text = format_verify_report(r, VerifyOptions{});
  EXPECT_NE(text.find("FAILED"), std::string::npos) << text;
  EXPECT_NE(text.find("position 2 (pass 3, index 17)"), std::string::npos) << text;
  EXPECT_NE(text.find("0.030000 mm"), std::string::npos) << text;
}

TEST(Verifier, PassingReportSaysSo) {
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(20, 20, 0.5))}), plane_patch(), bullnose());
  EXPECT_NEAR(r.worst_gouge_mm, -0.5, 1e-9);
  EXPECT_TRUE(r.passed);
  const std::string text = format_verify_report(r, VerifyOptions{});
  EXPECT_NE(text.find("PASSED"), std::string::npos) << text;
}

TEST(Verifier, PositionWithNoSurfaceInReachIsNotChecked) {
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(500, 20, 0))}), plane_patch(), torus());
  EXPECT_EQ(r.cut_positions, 1);
  EXPECT_EQ(r.checked, 0);
  EXPECT_EQ(r.checks[0].max_penetration_mm, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.worst_gouge_position, -1);
  EXPECT_TRUE(r.passed);
  EXPECT_NE(format_verify_report(r, VerifyOptions{}).find("none"), std::string::npos);
}

TEST(Verifier, AgreesWithBruteForceOnThePaperSurfaces) {
  for (const char* name : {"convex", "concave", "saddle"}) {
    const BezierPatch s = paper_surface(name);
    for (const Cutter& cut : {torus(), bullnose()}) {
      // At each (u, v): the axis is the surface normal turned by 'tilt' about y, and C is Ri - 0.3
      // above the surface point, so the tool cuts into the surface by some tenths of a millimetre.
      struct Probe {
        double u, v, tilt;
        Vec3 centre, axis;
      };
      std::vector<Probe> probes{{0.5, 0.4, 0.25, Vec3::Zero(), Vec3::Zero()}, {0.2, 0.7, -0.4, Vec3::Zero(), Vec3::Zero()},
                                {0.85, 0.1, 0.1, Vec3::Zero(), Vec3::Zero()}};
      Toolpath path;
      for (Probe& p : probes) {
        p.axis = Eigen::AngleAxisd(p.tilt, Vec3::UnitY()) * s.normal(p.u, p.v);
        p.centre = s.point(p.u, p.v) + (kRi - 0.3) * p.axis;
        path.positions.push_back(cut_at(p.centre - kRi * p.axis, p.axis));
      }
      const VerifyReport r = verify_toolpath(path, s, cut);  // one sample grid for all probes
      ASSERT_EQ(r.checks.size(), probes.size());
      for (size_t k = 0; k < probes.size(); ++k) {
        const Probe& p = probes[k];
        const PositionCheck& c = r.checks[k];
        const double expected = brute_force_depth(s, cut, p.centre, p.axis, p.u, p.v, 0.1);
        EXPECT_GT(expected, 0.05) << name;
        EXPECT_NEAR(c.max_penetration_mm, expected, 2e-6) << name << " " << to_string(cut.kind) << " probe " << k;
        EXPECT_NEAR(penetration_depth(cut, p.centre, p.axis, c.worst_point), c.max_penetration_mm, 1e-9);
      }
    }
  }
}

// -------------------------------------------------------------------------------------- bad input

TEST(Verifier, RejectsBadPositionsAndOptions) {
  const BezierPatch plane = plane_patch();
  ToolPosition long_axis = cut_at(Vec3(20, 20, 0), Vec3(0, 0, 1.01));
  EXPECT_THROW((void)verify_toolpath(path_of({long_axis}), plane, torus()), InputError);
  ToolPosition nan_tip = cut_at(Vec3(20, std::nan(""), 0));
  EXPECT_THROW((void)verify_toolpath(path_of({nan_tip}), plane, torus()), InputError);
  ToolPosition inf_p2 = cut_at(Vec3(20, 20, 0));
  inf_p2.p2 = Vec3(0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_THROW((void)verify_toolpath(path_of({inf_p2}), plane, torus()), InputError);
  ToolPosition bad_lift = cut_at(Vec3(20, 20, 0), Vec3(0, 0, 0));
  bad_lift.kind = PositionKind::Lift;
  EXPECT_THROW((void)verify_toolpath(path_of({bad_lift}), plane, torus()), InputError);
  const Toolpath ok = path_of({cut_at(Vec3(20, 20, 0))});
  EXPECT_THROW((void)verify_toolpath(ok, plane, torus(), VerifyOptions{1e-3, 0.0, -1, {}, true, {}}), InputError);
  EXPECT_THROW((void)verify_toolpath(ok, plane, torus(), VerifyOptions{-1.0, 0.2, -1, {}, true, {}}), InputError);
  EXPECT_THROW((void)verify_toolpath(ok, plane, Cutter{CutterKind::Torus, 0.0, 6.0}), InputError);
  try {
    (void)verify_toolpath(path_of({cut_at(Vec3(20, 20, 0)), long_axis}), plane, torus());
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("position 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vcrf
