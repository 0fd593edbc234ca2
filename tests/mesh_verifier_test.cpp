// Tests of the gouge verifier on triangle meshes: closed-form answers on planes, a ridge, a spike and a
// wall (the deepest point in a face, on an edge, at a vertex, at the edge of the tool's reach), exact
// contact distances, a brute-force oracle on random triangles, and agreement with the Bézier verifier
// on a tessellated paper surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "verify/penetration.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/triangle_mesh.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

using verify::penetration_depth;

constexpr double kRo = 6.7, kRi = 6.0;
constexpr double kReach = kRo + kRi;
constexpr double kInf = std::numeric_limits<double>::infinity();

Cutter torus() { return Cutter{CutterKind::Torus, kRo, kRi}; }
Cutter bullnose() { return Cutter{CutterKind::Bullnose, kRo, kRi}; }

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

// ------------------------------------------------------------------------------------------ meshes

/// The square [x0, x0 + size] x [y0, y0 + size] at height z, as two triangles.
TriangleMesh square_mesh(double size = 40, double z = 0, double x0 = 0, double y0 = 0) {
  return TriangleMesh{{Vec3(x0, y0, z), Vec3(x0 + size, y0, z), Vec3(x0 + size, y0 + size, z), Vec3(x0, y0 + size, z)},
                      {{0, 1, 2}, {0, 2, 3}}};
}

/// A tent z = -k |x| over |x|, |y| <= half: a ridge along the y axis, four triangles, all six vertices
/// at |y| = half.
TriangleMesh tent_mesh(double k, double half) {
  const double low = -k * half;
  return TriangleMesh{{Vec3(0, -half, 0), Vec3(0, half, 0), Vec3(half, -half, low), Vec3(half, half, low),
                       Vec3(-half, -half, low), Vec3(-half, half, low)},
                      {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}}};
}

/// A (2 half + 1)^2 grid of vertices 1 mm apart at z = 0, two triangles per cell, with vertex (sx, sy)
/// (integers) raised to `spike_z`.
TriangleMesh spiked_grid(int half, int sx, int sy, double spike_z) {
  TriangleMesh m;
  const int side = 2 * half + 1;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int x = i - half, y = j - half;
      m.vertices.emplace_back(x, y, x == sx && y == sy ? spike_z : 0.0);
    }
  for (int i = 0; i + 1 < side; ++i)
    for (int j = 0; j + 1 < side; ++j) {
      const int v = i * side + j;
      m.triangles.push_back({v, v + side, v + side + 1});
      m.triangles.push_back({v, v + side + 1, v + 1});
    }
  return m;
}

/// The patch sampled on an n x n grid of parameters, two triangles per cell.
TriangleMesh tessellated(const BezierPatch& s, int n) {
  TriangleMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.vertices.push_back(s.point(static_cast<double>(i) / (n - 1), static_cast<double>(j) / (n - 1)));
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int v = i * n + j;
      m.triangles.push_back({v, v + n, v + n + 1});
      m.triangles.push_back({v, v + n + 1, v + 1});
    }
  return m;
}

// ---------------------------------------------------------------------------------- flat square

TEST(MeshVerifier, TorusTouchingFlatSquareHasZeroGougeAndContactOnBoth) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(20 + kRo, 20, 0);  // on the lowest circle of the tube
  const VerifyReport r = verify_toolpath(path_of({pos}), square_mesh(), torus());
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_NEAR(r.worst_gouge_mm, 0, 1e-9);
  EXPECT_EQ(r.worst_gouge_position, 0);
  EXPECT_NEAR(r.worst_gouge_point.z(), 0, 1e-12);
  EXPECT_NEAR((r.worst_gouge_point - Vec3(20, 20, 0)).norm(), kRo, 1e-3);  // somewhere on the circle
  const PositionCheck& c = r.checks[0];
  EXPECT_TRUE(c.has_p1);
  EXPECT_NEAR(c.p1_surface_mm, 0, 1e-12);
  EXPECT_NEAR(c.p1_tool_mm, 0, 1e-12);
  EXPECT_FALSE(c.gouge);
  EXPECT_FALSE(c.contact_off);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.checked, 1);
  EXPECT_EQ(r.grid_u, 2);  // the number of triangles
  EXPECT_EQ(r.grid_v, 0);
}

TEST(MeshVerifier, TorusLoweredIntoFlatSquareGougesByTheDrop) {
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(20, 20, -0.01))}), square_mesh(), torus());
  EXPECT_NEAR(r.worst_gouge_mm, 0.01, 1e-7);
  EXPECT_TRUE(r.checks[0].gouge);
  EXPECT_EQ(r.gouging, 1);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR((r.worst_gouge_point - Vec3(20, 20, 0)).norm(), kRo, 1e-3);
  EXPECT_NEAR(penetration_depth(torus(), Vec3(20, 20, kRi - 0.01), Vec3(0, 0, 1), r.worst_gouge_point),
              r.worst_gouge_mm, 1e-12);
}

TEST(MeshVerifier, BullnoseLoweredAtTheSquaresCornerStillFindsTheGouge) {
  // Only a quarter of the flat bottom lies over the mesh, and the corner vertex is under it.
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(0, 0, -0.02))}), square_mesh(), bullnose());
  EXPECT_NEAR(r.worst_gouge_mm, 0.02, 1e-9);
}

// ------------------------------------------------------------------------------- ridge: an edge

/// A bull-nose whose axis leans by `a` along the ridge of tent_mesh (about the x axis), placed so that
/// the lowest rim point of its disk is Ri - sink above the ridge.
///
/// The disk is C + u e_x + v e2, u^2 + v^2 <= Ro^2, with e2 = (0, cos a, -sin a): its lowest point is
/// C + Ro e2, at z = C_z - Ro sin a. A tent point X = (x, y, -k |x|) is at least z_min + k |x| from any
/// disk point (the z gap alone), z_min = C_z - Ro sin a, with equality only for x = 0 and y = C_y +
/// Ro cos a. So the deepest point is that ridge point, ON the edge shared by the two faces, and its
/// depth is Ri - z_min = sink for C_z = Ri + Ro sin a - sink.
struct RidgeSetUp {
  Vec3 axis, centre, deepest;
};
RidgeSetUp bullnose_on_ridge(double a, double sink) {
  const Vec3 axis(0, std::sin(a), std::cos(a));
  const Vec3 centre(0, 1.5, kRi + kRo * std::sin(a) - sink);
  return RidgeSetUp{axis, centre, Vec3(0, centre.y() + kRo * std::cos(a), 0)};
}

TEST(MeshVerifier, BullnoseTouchingARidgeIsDeepestOnTheEdge) {
  const TriangleMesh tent = tent_mesh(0.5, 60);
  const RidgeSetUp t = bullnose_on_ridge(0.25, 0);
  for (const Vec3& v : tent.vertices) ASSERT_GT((v - t.centre).norm(), kReach);  // no vertex in reach
  ToolPosition pos = cut_at(t.centre - kRi * t.axis, t.axis);
  pos.p1 = t.deepest;
  const VerifyReport r = verify_toolpath(path_of({pos}), tent, bullnose());
  EXPECT_EQ(r.checked, 1);
  EXPECT_NEAR(r.worst_gouge_mm, 0, 1e-9);
  EXPECT_NEAR(r.worst_gouge_point.x(), 0, 1e-9);  // on the ridge
  EXPECT_NEAR(r.worst_gouge_point.z(), 0, 1e-9);
  EXPECT_NEAR(r.worst_gouge_point.y(), t.deepest.y(), 1e-4);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0, 1e-12);
  EXPECT_NEAR(r.checks[0].p1_tool_mm, 0, 1e-12);
  EXPECT_TRUE(r.passed);
}

TEST(MeshVerifier, BullnoseSunkIntoARidgeGougesByTheSinkOnTheEdge) {
  // Away from the ridge the depth falls by k per mm, so a verifier that looked only inside the faces
  // would be short by k times its distance to the edge, and one that looked only at vertices would
  // see no surface at all.
  const TriangleMesh tent = tent_mesh(0.5, 60);
  for (const double sink : {0.05, 0.3}) {
    const RidgeSetUp t = bullnose_on_ridge(0.25, sink);
    const VerifyReport r = verify_toolpath(path_of({cut_at(t.centre - kRi * t.axis, t.axis)}), tent, bullnose());
    EXPECT_NEAR(r.worst_gouge_mm, sink, 1e-9);
    EXPECT_NEAR(r.worst_gouge_point.x(), 0, 1e-9);
    EXPECT_NEAR(r.worst_gouge_point.y(), t.deepest.y(), 1e-4);
    EXPECT_TRUE(r.checks[0].gouge);
  }
}

// ------------------------------------------------------------------------------- spike: a vertex

TEST(MeshVerifier, SpikeVertexPokingIntoTheFlatBottomIsFound) {
  // Under the flat disk (rho < Ro) the depth is Ri - |h|: the spike at z = 0.52 is 0.02 inside a
  // bull-nose whose tip is at z = 0.5; the plane z = 0 around it is 0.5 clear.
  const Vec3 spike(3, -2, 0.52);
  const TriangleMesh mesh = spiked_grid(12, 3, -2, spike.z());
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(0, 0, 0.5))}), mesh, bullnose());
  EXPECT_NEAR(r.worst_gouge_mm, 0.02, 1e-9);
  EXPECT_NEAR((r.worst_gouge_point - spike).norm(), 0, 1e-9);
  EXPECT_TRUE(r.checks[0].gouge);
}

TEST(MeshVerifier, SpikeVertexPokingIntoTheTubeIsFound) {
  // The spike lies under the tube's lowest circle (rho = Ro), where the depth is Ri - |h| as well.
  const Vec3 spike(3, -2, 0.52);
  const TriangleMesh mesh = spiked_grid(12, 3, -2, spike.z());
  const VerifyReport r = verify_toolpath(path_of({cut_at(Vec3(3 - kRo, -2, 0.5))}), mesh, torus());
  EXPECT_NEAR(r.worst_gouge_mm, 0.02, 1e-9);
  EXPECT_NEAR((r.worst_gouge_point - spike).norm(), 0, 1e-9);
}

// ------------------------------------------------------------------------- the edge of the reach

TEST(MeshVerifier, TorusFlankAgainstAVerticalWallAtTheEdgeOfItsReach) {
  // The wall x = 0 is Ro + Ri - 0.01 from the axis: only the outer flank of the tube cuts it, by 0.01
  // at the height of C, where the wall is just inside the ball of radius Ro + Ri around C.
  const TriangleMesh wall{{Vec3(0, -20, -20), Vec3(0, 20, -20), Vec3(0, 20, 20), Vec3(0, -20, 20)}, {{0, 1, 2}, {0, 2, 3}}};
  ToolPosition pos = cut_at(Vec3(kReach - 0.01, 0, -kRi));
  pos.p1 = Vec3(0, 0, 0);
  const VerifyReport r = verify_toolpath(path_of({pos}), wall, torus());
  EXPECT_EQ(r.checked, 1);
  EXPECT_NEAR(r.worst_gouge_mm, 0.01, 1e-9);
  EXPECT_NEAR(r.worst_gouge_point.norm(), 0, 1e-4);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0, 1e-12);
  EXPECT_NEAR(r.checks[0].p1_tool_mm, 0.01, 1e-9);
  // Moved away by 0.02 the wall is out of reach: nothing checked.
  const VerifyReport out = verify_toolpath(path_of({cut_at(Vec3(kReach + 0.01, 0, -kRi))}), wall, torus());
  EXPECT_EQ(out.checked, 0);
  EXPECT_EQ(out.worst_gouge_mm, -kInf);
  EXPECT_TRUE(out.passed);
}

// ------------------------------------------------------------------------------------- contacts

TEST(MeshVerifier, ContactsAreMeasuredExactlyToTheTriangles) {
  ToolPosition pos = cut_at(Vec3(20, 20, 0));
  pos.p1 = Vec3(20 + kRo, 20, 0);
  pos.p2 = Vec3(20 - kRo, 20, 0.05);  // 0.05 above the square, and 0.05 inside the tube
  const VerifyReport r = verify_toolpath(path_of({pos}), square_mesh(), torus());
  const PositionCheck& c = r.checks[0];
  EXPECT_NEAR(c.p2_surface_mm, 0.05, 1e-12);
  EXPECT_NEAR(c.p2_tool_mm, 0.05, 1e-9);
  EXPECT_TRUE(c.contact_off);
  EXPECT_FALSE(c.gouge);
  EXPECT_EQ(r.contacts_off, 1);
  EXPECT_EQ(r.with_p1, 1);
  EXPECT_EQ(r.with_p2, 1);
  EXPECT_NEAR(r.worst_contact_error_mm, 0.05, 1e-9);
  EXPECT_FALSE(r.passed);
  // Beyond the square's edge x = 40: nearest point (40, 20, 0); beyond its corner: (40, 40, 0); far
  // from the tool: (0, 0, 0).
  pos.p1 = Vec3(45, 20, 3);
  pos.p2 = Vec3(43, 44, -12);
  const VerifyReport edge = verify_toolpath(path_of({pos}), square_mesh(), torus());
  EXPECT_NEAR(edge.checks[0].p1_surface_mm, std::sqrt(34.0), 1e-12);
  EXPECT_NEAR(edge.checks[0].p2_surface_mm, 13, 1e-12);
  pos.p1 = Vec3(-300, -400, 0);
  EXPECT_NEAR(verify_toolpath(path_of({pos}), square_mesh(), torus()).checks[0].p1_surface_mm, 500, 1e-9);
}

TEST(MeshVerifier, ContactDistanceIsThatOfTheNearestTriangle) {
  // The tent's two faces: p above the right face is nearer it than the ridge; p above the ridge.
  const TriangleMesh tent = tent_mesh(0.5, 60);
  const double k = 0.5;
  ToolPosition pos = cut_at(Vec3(0, 0, 1));
  pos.p1 = Vec3(10, 3, 2);  // distance to the plane z = -k x: (z + k x) / sqrt(1 + k^2)
  pos.p2 = Vec3(0, -4, 1);  // straight above the ridge: both faces fall away, nearest point (0, -4, 0)
  const VerifyReport r = verify_toolpath(path_of({pos}), tent, torus());
  EXPECT_NEAR(r.checks[0].p1_surface_mm, (2 + k * 10) / std::sqrt(1 + k * k), 1e-12);
  EXPECT_NEAR(r.checks[0].p2_surface_mm, 1, 1e-12);
}

// ---------------------------------------------------------------------------- the whole report

TEST(MeshVerifier, WorstPositionIsTheDeepestAndLiftsAreSkipped) {
  ToolPosition lift = cut_at(Vec3(20, 20, -3));
  lift.kind = PositionKind::Lift;
  lift.status = ContactStatus::Lift;
  ToolPosition a = cut_at(Vec3(10, 10, 0)), b = cut_at(Vec3(20, 20, -0.03)), c = cut_at(Vec3(30, 30, -0.005));
  b.pass = 3;
  b.index = 17;
  const VerifyReport r = verify_toolpath(path_of({a, lift, b, c}), square_mesh(), torus());
  EXPECT_EQ(r.positions, 4);
  EXPECT_EQ(r.cut_positions, 3);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_EQ(r.checks[1].position, 2);
  EXPECT_EQ(r.gouging, 2);
  EXPECT_EQ(r.worst_gouge_position, 2);
  EXPECT_NEAR(r.worst_gouge_mm, 0.03, 1e-7);
  EXPECT_NEAR(r.checks[2].max_penetration_mm, 0.005, 1e-7);
  const std::string text = format_verify_report(r, VerifyOptions{});
  EXPECT_NE(text.find("FAILED"), std::string::npos) << text;
  EXPECT_NE(text.find("position 2 (pass 3, index 17)"), std::string::npos) << text;
}

TEST(MeshVerifier, ClearPositionPassesAndOneOutOfReachIsNotChecked) {
  const VerifyReport clear = verify_toolpath(path_of({cut_at(Vec3(20, 20, 0.5))}), square_mesh(), bullnose());
  EXPECT_NEAR(clear.worst_gouge_mm, -0.5, 1e-9);
  EXPECT_TRUE(clear.passed);
  EXPECT_NE(format_verify_report(clear, VerifyOptions{}).find("PASSED"), std::string::npos);
  const VerifyReport far = verify_toolpath(path_of({cut_at(Vec3(500, 20, 0))}), square_mesh(), torus());
  EXPECT_EQ(far.checked, 0);
  EXPECT_EQ(far.checks[0].max_penetration_mm, -kInf);
  EXPECT_EQ(far.worst_gouge_position, -1);
  EXPECT_TRUE(far.passed);
}

// ------------------------------------------------------------- two gouges in one triangle

TEST(MeshVerifier, FindsTheDeeperOfTwoGougesInOneTriangle) {
  // A vertical torus about the z axis (C at the origin) and a large right triangle in the plane y = 0,
  // where D = sqrt((|x| - Ro)^2 + z^2): the major circle crosses the triangle at (Ro, 0, 0), depth Ri,
  // and passes 0.02 beyond its edge x = -Ro + 0.02 at (-Ro, 0, 0), where the depth on the triangle
  // peaks at Ri - 0.02. Both peaks are cones, so which one the nearest samples rate deeper depends on
  // where the grid falls: over a dozen shifts of the triangle, the deepest sample is near the wrong
  // peak in some. Refining only the deepest sample would then stop at Ri - 0.02.
  const Vec3 axis(0, 0, 1), tip(0, 0, -kRi);
  for (int shift = 0; shift < 12; ++shift) {
    const double x0 = -kRo + 0.02, z0 = -3 - 0.0137 * shift, leg = 20 + 0.0131 * shift;
    const TriangleMesh mesh{{Vec3(x0, 0, z0), Vec3(x0 + leg, 0, z0), Vec3(x0, 0, z0 + leg)}, {{0, 1, 2}}};
    const VerifyReport r = verify_toolpath(path_of({cut_at(tip, axis)}), mesh, torus());
    EXPECT_NEAR(r.worst_gouge_mm, kRi, 1e-8) << "shift " << shift;
    EXPECT_NEAR((r.worst_gouge_point - Vec3(kRo, 0, 0)).norm(), 0, 1e-7) << "shift " << shift;
  }
}

// ------------------------------------------------------------------- oracle: random triangles

/// max of the depth over a triangle by a (n + 1)(n + 2) / 2 point barycentric scan: a lower bound of
/// the true maximum, and within |longest edge| / n of it (the depth is 1-Lipschitz).
double scanned_depth(const Cutter& cut, const Vec3& centre, const Vec3& axis, const Vec3& a, const Vec3& b,
                     const Vec3& c, int n) {
  double best = -kInf;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const Vec3 x = a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a);
      best = std::max(best, penetration_depth(cut, centre, axis, x));
    }
  return best;
}

TEST(MeshVerifier, NeverShallowerThanADenseScanOfRandomTriangles) {
  // Large random triangles through a tilted tool cut it in several separate places (a plane section
  // of a torus has up to two loops): the verifier must find the deepest of them.
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const Cutter& cut : {torus(), bullnose()})
    for (int trial = 0; trial < 6; ++trial) {
      const Vec3 axis = Vec3(0.4 * unit(rng), 0.4 * unit(rng), 1).normalized();
      const Vec3 centre(unit(rng), unit(rng), kRi);
      TriangleMesh mesh;
      for (int t = 0; t < 4; ++t) {
        for (int k = 0; k < 3; ++k)
          mesh.vertices.push_back(centre + Vec3(14 * unit(rng), 14 * unit(rng), -kRi + 3 * unit(rng)));
        mesh.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
      }
      const VerifyReport r = verify_toolpath(path_of({cut_at(centre - kRi * axis, axis)}), mesh, cut);
      const Vec3* v = mesh.vertices.data();
      double scanned = -kInf;
      for (int t = 0; t < 4; ++t)
        scanned = std::max(scanned, scanned_depth(cut, centre, axis, v[3 * t], v[3 * t + 1], v[3 * t + 2], 1000));
      const double reported = r.checks[0].max_penetration_mm;
      EXPECT_GE(reported, scanned - 1e-12) << to_string(cut.kind) << " trial " << trial;
      EXPECT_LE(reported, scanned + 40.1 / 1000) << to_string(cut.kind) << " trial " << trial;  // edges <= 40.1
      EXPECT_NEAR(penetration_depth(cut, centre, axis, r.checks[0].worst_point), reported, 1e-12);
    }
}

TEST(MeshVerifier, NeverShallowerThanAScanOfEveryTriangleOfABumpyMesh) {
  // 3200 small triangles with random heights (slopes up to ~1): many vertices poke into the tool by
  // nearly the same depth, so a bound that skipped a triangle it should not is caught.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> height(0, 0.6), unit(-1, 1);
  TriangleMesh mesh = spiked_grid(20, 100, 100, 0);  // 41 x 41 vertices 1 mm apart, no spike
  for (Vec3& v : mesh.vertices) v = Vec3(0.5 * v.x(), 0.5 * v.y(), height(rng));
  for (const Cutter& cut : {torus(), bullnose()})
    for (int trial = 0; trial < 4; ++trial) {
      const Vec3 axis = Vec3(0.5 * unit(rng), 0.5 * unit(rng), 1).normalized();
      // The lowest point of either solid is Ro sin(tilt) + Ri below C: put it at z = 0.45.
      const double sin_tilt = std::hypot(axis.x(), axis.y());
      const Vec3 centre(3 * unit(rng), 3 * unit(rng), 0.45 + kRi + kRo * sin_tilt);
      const VerifyReport r = verify_toolpath(path_of({cut_at(centre - kRi * axis, axis)}), mesh, cut);
      double scanned = -kInf;
      for (const auto& t : mesh.triangles)
        scanned = std::max(scanned, scanned_depth(cut, centre, axis, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                  mesh.vertices[t[2]], 16));
      const double reported = r.checks[0].max_penetration_mm;
      EXPECT_GT(scanned, 0) << "set-up: the tool cuts the bumps";
      EXPECT_GE(reported, scanned - 1e-12) << to_string(cut.kind) << " trial " << trial;
      EXPECT_LE(reported, scanned + 0.71 / 16) << to_string(cut.kind) << " trial " << trial;
      EXPECT_NEAR(penetration_depth(cut, centre, axis, r.checks[0].worst_point), reported, 1e-12);
    }
}

// ---------------------------------------------------------------- agreement with the patch verifier

/// A tool touching the surface point S with normal n from the side of n, its axis turned by beta from
/// n towards the tangent f: axis = cos(beta) n + sin(beta) f; the contact lies on the tube, on the
/// radial direction r = cos(beta) f - sin(beta) n, so that n = cos(beta) axis - sin(beta) r: the
/// insert centre is K = S + Ri n, C = K - Ro r. Then lowered by `sink` along -n.
ToolPosition touching(const BezierPatch& s, double u, double v, double beta, double sink) {
  const Vec3 n = s.normal(u, v);
  const Vec3 f = (s.jet(u, v).su - s.jet(u, v).su.dot(n) * n).normalized();
  const Vec3 axis = std::cos(beta) * n + std::sin(beta) * f;
  const Vec3 r = std::cos(beta) * f - std::sin(beta) * n;
  const Vec3 centre = s.point(u, v) + kRi * n - kRo * r - sink * n;
  ToolPosition pos = cut_at(centre - kRi * axis, axis);
  pos.p1 = s.point(u, v);
  return pos;
}

TEST(MeshVerifier, AgreesWithThePatchVerifierOnATessellatedPaperSurface) {
  // 200 x 200 vertices on 150 x 150 mm: cells of 0.75 mm, whose chords stray from the patch by a
  // few 1e-4 mm at most; the depths must agree to that.
  const BezierPatch s = paper_surface("saddle");
  const TriangleMesh mesh = tessellated(s, 200);
  for (const Cutter& cut : {torus(), bullnose()}) {
    Toolpath path;
    for (const auto& [u, v, beta] : std::vector<std::array<double, 3>>{
             {0.5, 0.4, 0.15}, {0.2, 0.7, -0.2}, {0.8, 0.15, 0.3}, {0.35, 0.55, 0.0}, {0.65, 0.8, 0.1}})
      path.positions.push_back(touching(s, u, v, beta, 0.005));
    const VerifyReport on_mesh = verify_toolpath(path, mesh, cut);
    const VerifyReport on_patch = verify_toolpath(path, s, cut);
    ASSERT_EQ(on_mesh.checks.size(), on_patch.checks.size());
    for (size_t k = 0; k < on_mesh.checks.size(); ++k) {
      const PositionCheck &m = on_mesh.checks[k], &p = on_patch.checks[k];
      EXPECT_GE(p.max_penetration_mm, 0.005 - 1e-9) << to_string(cut.kind) << " position " << k;
      EXPECT_NEAR(m.max_penetration_mm, p.max_penetration_mm, 1e-3) << to_string(cut.kind) << " position " << k;
      EXPECT_LT(m.p1_surface_mm, 1e-3);  // p1 lies on the patch: off the mesh by the chord error only
      EXPECT_EQ(m.gouge, p.gouge);
    }
  }
}

// -------------------------------------------------------------------------------------- bad input

TEST(MeshVerifier, RejectsBadMeshesPositionsAndOptions) {
  const Toolpath ok = path_of({cut_at(Vec3(20, 20, 0))});
  EXPECT_THROW((void)verify_toolpath(ok, TriangleMesh{}, torus()), InputError);
  TriangleMesh no_triangles = square_mesh();
  no_triangles.triangles.clear();
  EXPECT_THROW((void)verify_toolpath(ok, no_triangles, torus()), InputError);
  TriangleMesh bad_index = square_mesh();
  bad_index.triangles[1][2] = 4;
  EXPECT_THROW((void)verify_toolpath(ok, bad_index, torus()), InputError);
  TriangleMesh nan_vertex = square_mesh();
  nan_vertex.vertices[2].z() = std::nan("");
  EXPECT_THROW((void)verify_toolpath(ok, nan_vertex, torus()), InputError);
  EXPECT_THROW((void)verify_toolpath(ok, square_mesh(), torus(), VerifyOptions{1e-3, 0.0, -1, {}, true, {}}), InputError);
  EXPECT_THROW((void)verify_toolpath(ok, square_mesh(), Cutter{CutterKind::Torus, 0.0, 6.0}), InputError);

  ToolPosition nan_tip = cut_at(Vec3(20, std::nan(""), 0));
  nan_tip.pass = 3;
  nan_tip.index = 7;
  try {
    (void)verify_toolpath(path_of({cut_at(Vec3(20, 20, 0)), nan_tip}), square_mesh(), torus());
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("position 1 (pass 3, index 7)"), std::string::npos) << what;
    EXPECT_NE(what.find("tip"), std::string::npos) << what;
  }
  ToolPosition bad_axis = cut_at(Vec3(20, 20, 0), Vec3(0, std::numeric_limits<double>::infinity(), 1));
  bad_axis.kind = PositionKind::Lift;  // checked even on a lift
  EXPECT_THROW((void)verify_toolpath(path_of({bad_axis}), square_mesh(), torus()), InputError);
  EXPECT_THROW((void)verify_toolpath(path_of({cut_at(Vec3(20, 20, 0), Vec3(0, 0, 1.01))}), square_mesh(), torus()),
               InputError);
}

}  // namespace
}  // namespace vcrf
