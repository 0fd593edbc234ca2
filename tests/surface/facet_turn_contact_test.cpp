// The closed form of the circular ray's turn over a facet (surface/facet_turn_contact.h) against a dense
// scan of the facet with the rays themselves: random facets under random turning tools, both senses,
// both cutter kinds, facets met from either side of their plane. A missed turn is a gouge: where the
// scan finds a point inside the facet lower than its edges, the closed form must find it too.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rays/circular_ray.h"
#include "surface/facet_turn_contact.h"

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
      // The other sense lifts the far rim: the plane is met under P's side, or not at all.
      shape.sense = -1;
      const FacetTurnContact other = facet_turn_contact(a, b, c, shape);
      if (other.kind == FacetTurnContact::Kind::Inside) {
        const Vec3 o = other.point - shape.origin;
        EXPECT_GT(o.x(), -cutter.ro) << "delta " << delta;
      }
      shape.sense = 1;
    }
  }
}

}  // namespace
}  // namespace vcrf
