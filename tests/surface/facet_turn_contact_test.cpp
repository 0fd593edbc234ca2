// The closed form of the circular ray's turn over a facet (surface/facet_turn_contact.h) against a dense
// scan of the facet with the rays themselves: random facets under random turning tools, both senses,
// both cutter kinds, facets met from either side of their plane. A missed turn is a gouge: where the
// scan finds a point inside the facet lower than its edges, the closed form must find it too.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rays/circular_ray.h"
#include "surface/facet_turn_contact.h"
#include "support/grid_mesh.h"
#include "vcrf/mesh_surface.h"

namespace vcrf {
namespace {

struct Scan {
  double inside = INFINITY, edges = INFINITY;
};

/// The facet's lowest cost inside and on its edges: a barycentric grid, then grids zoomed about the
/// best point (tenfold finer each time), and the same along each edge.
template <class F>
Scan scan_facet(const Vec3& a, const Vec3& b, const Vec3& c, F cost) {
  constexpr int kN = 240, kZoom = 20, kRounds = 6;
  const auto at = [&](double s, double t) { return cost(a + s * (b - a) + t * (c - a)); };
  Scan out;
  double best_s = 1.0 / 3, best_t = 1.0 / 3;
  for (int i = 1; i < kN; ++i)
    for (int j = 1; i + j < kN; ++j) {
      const double v = at(double(i) / kN, double(j) / kN);
      if (v < out.inside) out.inside = v, best_s = double(i) / kN, best_t = double(j) / kN;
    }
  double h = 1.0 / kN;
  for (int round = 0; round < kRounds && std::isfinite(out.inside); ++round, h /= 10) {
    const double s0 = best_s, t0 = best_t;
    for (int i = -kZoom; i <= kZoom; ++i)
      for (int j = -kZoom; j <= kZoom; ++j) {
        const double s = s0 + i * h / kZoom * 2, t = t0 + j * h / kZoom * 2;
        if (s <= 0 || t <= 0 || s + t >= 1) continue;
        const double v = at(s, t);
        if (v < out.inside) out.inside = v, best_s = s, best_t = t;
      }
  }
  const Vec3 corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = corners[k], q = corners[(k + 1) % 3];
    constexpr int kM = 4000;
    double best_w = 0, best = INFINITY;
    for (int i = 0; i <= kM; ++i) {
      const double v = cost(p + (double(i) / kM) * (q - p));
      if (v < best) best = v, best_w = double(i) / kM;
    }
    double step = 1.0 / kM;
    for (int round = 0; round < kRounds && std::isfinite(best); ++round, step /= 10) {
      const double w0 = best_w;
      for (int i = -kZoom; i <= kZoom; ++i) {
        const double w = std::clamp(w0 + i * step / kZoom * 2, 0.0, 1.0);
        const double v = cost(p + w * (q - p));
        if (v < best) best = v, best_w = w;
      }
    }
    out.edges = std::min(out.edges, best);
  }
  return out;
}

TEST(FacetTurnContact, TheFirstTurnOntoAFacetIsFoundWhereverTheScanFindsOneInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0, on_edges = 0, searched = 0, tried = 0, skipped_touched = 0, skipped_unreached = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Cutter cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 4 + 3 * std::abs(u(rng)),
                        2 + 4 * std::abs(u(rng))};
    // A random orthonormal pivot frame somewhere in space.
    TurnTouchShape shape;
    shape.origin = Vec3(50 * u(rng), 50 * u(rng), 50 * u(rng));
    shape.t = Vec3(0.4 * u(rng), 0.4 * u(rng), 1).normalized();
    shape.e = shape.t.cross(Vec3(u(rng), u(rng), u(rng))).normalized();
    shape.a = shape.e.cross(shape.t);
    shape.ro = cutter.ro, shape.ri = cutter.ri;
    shape.sense = trial % 4 < 2 ? 1 : -1;
    shape.max_turn = (20 + 60 * std::abs(u(rng))) * M_PI / 180;
    shape.excluded_centre = shape.origin + Vec3(500, 0, 0);
    shape.excluded_radius = 1e-3;
    const auto world = [&](double x, double y, double s) { return shape.origin + x * shape.e + y * shape.t + s * shape.a; };
    // Half the facets lie in a plane the tool touches at a turn b* (tangent at a random point of its
    // lower outer half), about that point or shifted off it; half anywhere below the tool.
    const double reach = cutter.ro + cutter.ri;
    Vec3 corner[3];
    if (trial % 2 == 0) {
      const double phi = M_PI * u(rng), theta = -M_PI / 2 * (0.1 + 0.85 * std::abs(u(rng)));
      const double turn = shape.sense * shape.max_turn * (0.05 + 0.9 * std::abs(u(rng)));
      const Vec3 radial(std::cos(phi), 0, std::sin(phi));
      const Vec3 normal = std::cos(theta) * radial + std::sin(theta) * Vec3::UnitY();
      const Vec3 point = Vec3(-cutter.ro, 0, 0) + cutter.ro * radial + cutter.ri * normal;
      const auto turned = [&](const Vec3& v) {
        return Vec3(v.x() * std::cos(turn) - v.y() * std::sin(turn), v.x() * std::sin(turn) + v.y() * std::cos(turn), v.z());
      };
      const Vec3 m = turned(normal), q = turned(point);
      const Vec3 d1 = m.unitOrthogonal(), d2 = m.cross(d1);
      const double size = 1 + 15 * std::abs(u(rng)), shift = trial % 4 == 0 ? size : 0.3 * size;
      const Vec3 middle = q + shift * (u(rng) * d1 + u(rng) * d2);
      for (auto& k : corner) {
        const double angle = M_PI * u(rng);
        k = middle + size * (std::cos(angle) * d1 + std::sin(angle) * d2);
      }
    } else {
      const double x = shape.sense > 0 ? -cutter.ro - reach * std::abs(u(rng)) : cutter.ri * (0.2 + 0.8 * u(rng));
      const double bottom = shape.sense > 0 ? -cutter.ri : -std::sqrt(std::max(0.0, cutter.ri * cutter.ri - x * x));
      const Vec3 centre(x, bottom - 1.5 * std::abs(u(rng)) - 0.02, reach * u(rng));
      const double size = 2 + 20 * std::abs(u(rng)), slope = trial % 3 == 0 ? 1.0 : 0.15;
      for (auto& k : corner) k = centre + Vec3(size * u(rng), slope * size * u(rng), size * u(rng));
    }
    const Vec3 a = world(corner[0].x(), corner[0].y(), corner[0].z()), b = world(corner[1].x(), corner[1].y(), corner[1].z()),
               c = world(corner[2].x(), corner[2].y(), corner[2].z());
    const auto cost = [&](const Vec3& s) -> double {
      if ((s - shape.excluded_centre).norm() < shape.excluded_radius) return INFINITY;
      const Vec3 d = s - shape.origin;
      const double beta = fire_circular_ray(cutter, PivotPoint{d.dot(shape.e), d.dot(shape.t), d.dot(shape.a)}, shape.sense);
      return beta <= shape.max_turn ? beta : INFINITY;
    };
    const Scan scan = scan_facet(a, b, c, cost);
    // The tool must start clear of the facet (the planner's drop sees to it) and reach it.
    if (!(scan.inside > 1e-6) || !(scan.edges > 1e-6)) {
      ++skipped_touched;
      continue;
    }
    if (!std::isfinite(std::min(scan.inside, scan.edges))) {
      ++skipped_unreached;
      continue;
    }
    ++tried;
    const FacetTurnContact contact = facet_turn_contact(a, b, c, shape);
    const double lowest = std::min(scan.inside, scan.edges);
    if (contact.kind == FacetTurnContact::Kind::NoClosedForm) {
      ++searched;
      continue;
    }
    if (contact.kind == FacetTurnContact::Kind::Inside) {
      ++inside;
      const Vec3 n = (b - a).cross(c - a).normalized();
      EXPECT_NEAR(n.dot(contact.point - a), 0, 1e-9) << "on the facet's plane, trial " << trial;
      const double v = cost(contact.point);
      // A later touch inside may stand for the facet when its lowest point is on an edge; where a point
      // inside is lower than every edge's, the closed form must have it.
      if (scan.inside < scan.edges - 1e-9) {
        EXPECT_LE(v, scan.inside + 1e-10) << "no point inside is lower than the closed form's, trial " << trial;
      }
      EXPECT_GE(v, lowest - 1e-6) << "a real point of the facet, trial " << trial;
    } else {
      ++on_edges;
      // No interior minimum: the scan's inside is no lower than its edges (to the scan's resolution).
      EXPECT_GE(scan.inside, scan.edges - 1e-8) << "an interior turn was missed, trial " << trial << ": inside "
                                                << scan.inside << " edges " << scan.edges;
    }
  }
  EXPECT_GT(tried, 250) << skipped_touched << " started touched, " << skipped_unreached << " not reached";
  EXPECT_GT(inside, 40);
  EXPECT_GT(on_edges, 40);
  EXPECT_LT(searched, tried / 10) << "the closed form applies almost everywhere";
}

// A plane across the axis, delta below the tool's bottom: the tool turned by b lowers its far rim by
// 2 Ro sin b, so the first touch is at sin b = delta / (2 Ro), under the far rim, for either cutter.
TEST(FacetTurnContact, APlaneAcrossTheAxisIsTouchedByTheFarRimAtTheClosedFormTurn) {
  for (const CutterKind kind : {CutterKind::Torus, CutterKind::Bullnose}) {
    const Cutter cutter{kind, 6.7, 6.0};
    TurnTouchShape shape;
    shape.origin = Vec3(1, 2, 3);
    shape.e = Vec3(1, 0, 0), shape.t = Vec3(0, 0, 1), shape.a = shape.e.cross(shape.t);
    shape.ro = cutter.ro, shape.ri = cutter.ri, shape.sense = 1, shape.max_turn = 1;
    shape.excluded_centre = Vec3(1e3, 0, 0), shape.excluded_radius = 1e-3;
    for (const double delta : {0.01, 0.5, 3.0}) {
      const double z = shape.origin.z() - cutter.ri - delta;
      const Vec3 a(-40, -40, z), b(40, -40, z), c(0, 40, z);
      const FacetTurnContact contact = facet_turn_contact(a, b, c, shape);
      ASSERT_EQ(contact.kind, FacetTurnContact::Kind::Inside) << "delta " << delta;
      const double beta = std::asin(delta / (2 * cutter.ro));
      const Vec3 expected = shape.origin + Vec3(-2 * cutter.ro * std::cos(beta), 0, -2 * cutter.ro * std::sin(beta) - cutter.ri);
      EXPECT_NEAR((contact.point - expected).norm(), 0, 1e-9) << "delta " << delta;
      const Vec3 d = contact.point - shape.origin;
      EXPECT_NEAR(fire_circular_ray(cutter, PivotPoint{d.dot(shape.e), d.dot(shape.t), d.dot(shape.a)}, 1), beta, 1e-9);
      // The other sense lifts the far side as much as it lowers the axis's tilt: the hull's lowest point
      // stays delta above the plane (g(b) = delta for every b), so the plane is never met.
      shape.sense = -1;
      EXPECT_EQ(facet_turn_contact(a, b, c, shape).kind, FacetTurnContact::Kind::NoInteriorMinimum) << "delta " << delta;
      shape.sense = 1;
    }
  }
}

// A facet that reaches into the excluded ball with a narrow corner there (3 degrees, less than the rim
// scan's step of 7.5): the rim's arc inside it is found between the circle's crossings of its edges, and
// its lowest turn agrees with a dense scan of the arc.
TEST(FacetTurnContact, TheExcludedBallsRimIsSearchedInsideANarrowCorner) {
  const Cutter cutter{CutterKind::Torus, 6.7, 6.0};
  TurnTouchShape shape;
  shape.origin = Vec3(0, 0, 0);
  shape.e = Vec3(1, 0, 0), shape.t = Vec3(0, 0, 1), shape.a = shape.e.cross(shape.t);
  shape.ro = cutter.ro, shape.ri = cutter.ri, shape.sense = 1, shape.max_turn = 1;
  shape.excluded_radius = 0.5;
  const auto cost = [&](const Vec3& s) -> double {
    if ((s - shape.excluded_centre).norm() < shape.excluded_radius) return INFINITY;
    const double beta = fire_circular_ray(cutter, PivotPoint{s.dot(shape.e), s.dot(shape.t), s.dot(shape.a)}, 1);
    return beta <= shape.max_turn ? beta : INFINITY;
  };
  int checked = 0;
  for (const double heading : {0.1, 1.0, 2.0, 3.0, 4.0, 5.5}) {
    // The corner under the far side of the tool, 0.5 mm below its bottom, in a plane across the axis.
    const Vec3 apex(-2 * cutter.ro + 1, 0.3, -cutter.ri - 0.5);
    shape.excluded_centre = apex;
    const double opening = 3 * M_PI / 180;
    const Vec3 b = apex + 20 * Vec3(std::cos(heading), std::sin(heading), 0);
    const Vec3 c = apex + 20 * Vec3(std::cos(heading + opening), std::sin(heading + opening), 0);
    const FacetTurnContact contact = facet_turn_contact(apex, b, c, shape);
    EXPECT_TRUE(contact.reaches_excluded);
    const RimLowest rim = lowest_on_excluded_rim(apex, b, c, shape, cost, 1e-9);
    double scan = INFINITY;
    for (int k = 0; k <= 20000; ++k) {
      const double angle = heading + opening * k / 20000;
      scan = std::min(scan, cost(apex + shape.excluded_radius * (1 + 1e-6) * Vec3(std::cos(angle), std::sin(angle), 0)));
    }
    if (!std::isfinite(scan)) continue;
    ++checked;
    ASSERT_TRUE(std::isfinite(rim.value)) << "heading " << heading;
    EXPECT_LE(rim.value, scan + 1e-9) << "heading " << heading;
    EXPECT_GE((rim.point - apex).norm(), shape.excluded_radius) << "outside the ball";
    EXPECT_NEAR(rim.value, cost(rim.point), 1e-15);
  }
  EXPECT_GE(checked, 4);
}

// Through the mesh surface: lowest_near with the turn's shape (closed forms inside the facets, the rim of
// the excluded ball about P) finds the neighbourhood's lowest turn at least as well as the barycentric
// searches without it. The tool touches a coarse dome's apex P with the bottom of its insert (clear of
// the dome elsewhere, as after the drop), pivots of random direction, both senses and cutters: the
// lowest turns lie on the ball's rim or at vertices (a convex polyhedron), and P's own facets, whose
// planes cut the tool at P's vertex, fall back to the search. This checks the wiring end to end; the
// closed form's inside and the rim's arcs are checked against dense scans above.
TEST(FacetTurnContact, AMeshNeighbourhoodsLowestTurnIsNoWorseWithTheClosedForm) {
  const TriangleMesh mesh = test::grid_mesh([](double x, double y) { return -0.03 * (x * x + 0.5 * y * y); }, -15, 15, -15, 15, 6);
  const MeshSurface surface(mesh, 0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0, on_rim = 0;
  const Vec3 p(0, 0, 0);  // the apex, a vertex of the mesh
  for (int trial = 0; trial < 60; ++trial) {
    const Cutter cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 4 + 2 * std::abs(u(rng)), 2 + 3 * std::abs(u(rng))};
    TurnTouchShape shape;
    shape.t = Vec3::UnitZ();
    shape.e = Vec3(u(rng), u(rng), 0).normalized();
    shape.a = shape.e.cross(shape.t);
    shape.origin = p + cutter.ri * shape.t;
    shape.ro = cutter.ro, shape.ri = cutter.ri, shape.sense = trial % 4 < 2 ? 1 : -1, shape.max_turn = 0.8;
    shape.excluded_centre = p, shape.excluded_radius = trial % 3 ? 1e-3 : 0.3;
    const auto cost = [&](const Vec3& s) -> double {
      if ((s - shape.excluded_centre).norm() < shape.excluded_radius) return INFINITY;
      const Vec3 d = s - shape.origin;
      const double beta = fire_circular_ray(cutter, PivotPoint{d.dot(shape.e), d.dot(shape.t), d.dot(shape.a)}, shape.sense);
      return beta <= shape.max_turn ? beta : INFINITY;
    };
    const Vec2 from_xy = -3 * shape.e.head<2>();
    const SurfacePoint from{surface.point(from_xy), from_xy, false, 0};
    const SurfacePoint with = surface.lowest_near(from, cost, 12, 1e-7, &shape);
    const SurfacePoint without = surface.lowest_near(from, cost, 12, 1e-7);
    if (!std::isfinite(cost(without.p))) continue;
    ++compared;
    EXPECT_LE(cost(with.p), cost(without.p) + 1e-7) << "trial " << trial;
    if ((with.p - p).norm() < 1.01 * shape.excluded_radius) ++on_rim;
  }
  EXPECT_GE(compared, 25);
  EXPECT_GT(on_rim, 3) << "neighbourhoods whose lowest turn is on the excluded ball's rim";
}

}  // namespace
}  // namespace vcrf
