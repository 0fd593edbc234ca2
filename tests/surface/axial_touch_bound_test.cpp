// The bounds of the axial touch over an edge or a facet (surface/axial_touch_bound.h) against a dense
// scan of the touch itself, on facets hugging the tool's lower sheet (where the touch inside a facet
// rises above its vertices', the case the curvature term answers for): a bound below the scan would let
// the final check skip a facet that gouges. Near the contact the bound must also be tight, or it prunes
// nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "planner/axial_clearance.h"
#include "rays/vertical_ray.h"
#include "support/grid_mesh.h"
#include "surface/axial_touch_bound.h"
#include "vcrf/mesh_surface.h"

namespace vcrf {
namespace {

/// The highest touch over the facet a, b, c: a barycentric grid, then grids zoomed about the best point.
template <class F>
double scan_facet(const Vec3& a, const Vec3& b, const Vec3& c, F touch) {
  constexpr int kN = 120, kZoom = 10, kRounds = 5;
  double best = -INFINITY, best_s = 0, best_t = 0;
  for (int i = 0; i <= kN; ++i)
    for (int j = 0; i + j <= kN; ++j) {
      const double v = touch(a + double(i) / kN * (b - a) + double(j) / kN * (c - a));
      if (v > best) best = v, best_s = double(i) / kN, best_t = double(j) / kN;
    }
  double h = 1.0 / kN;
  for (int round = 0; round < kRounds && std::isfinite(best); ++round, h /= 5) {
    const double s0 = best_s, t0 = best_t;
    for (int i = -kZoom; i <= kZoom; ++i)
      for (int j = -kZoom; j <= kZoom; ++j) {
        const double s = s0 + i * h / kZoom, t = t0 + j * h / kZoom;
        if (s < 0 || t < 0 || s + t > 1) continue;
        const double v = touch(a + s * (b - a) + t * (c - a));
        if (v > best) best = v, best_s = s, best_t = t;
      }
  }
  return best;
}

template <class F>
double scan_edge(const Vec3& p, const Vec3& q, F touch) {
  constexpr int kN = 2000;
  double best = -INFINITY;
  for (int i = 0; i <= kN; ++i) best = std::max(best, touch(p + double(i) / kN * (q - p)));
  return best;
}

struct Case {
  Cutter cutter;
  ToolPosition pose;
  Vec3 v[3];
  double size;
};

/// A random tool and a facet of about `size` whose corners lie on the tool's lower sheet, or up to
/// 0.02 mm below it (some beyond its rim, where they lie below the rim's height).
Case random_case(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(0, 1);
  Case k;
  k.cutter = Cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 2 + 6 * u(rng), 1 + 5 * u(rng)};
  const double tilt = 0.6 * u(rng), turn = 6.3 * u(rng);
  k.pose.axis = Vec3(std::sin(tilt) * std::cos(turn), std::sin(tilt) * std::sin(turn), std::cos(tilt));
  k.pose.tip = Vec3(u(rng), u(rng), u(rng));
  const double sizes[] = {0.02, 0.05, 0.3, 2.0, 25.0};  // the last larger than the tool: the far bound's
  k.size = sizes[(trial / 2) % 5];
  const ToolFrame frame(k.cutter, k.pose);
  const double reach = k.cutter.ro + k.cutter.ri;
  const double rho0 = reach * 1.02 * std::sqrt(u(rng)), phi0 = 6.3 * u(rng);
  for (int i = 0; i < 3; ++i) {
    const double rho = std::abs(rho0 + (i ? k.size * (2 * u(rng) - 1) : 0));
    const double phi = phi0 + (i ? k.size * (2 * u(rng) - 1) / std::max(rho0, 1.0) : 0);
    const double depth = lower_sheet_depth(k.cutter, rho);
    const double z = (std::isnan(depth) ? -0.5 * k.cutter.ri : -depth) - 0.02 * u(rng) * (u(rng) < 0.5);
    k.v[i] = frame.centre + rho * (std::cos(phi) * frame.u + std::sin(phi) * frame.w) + z * frame.axis;
  }
  return k;
}

TEST(AxialTouchBound, NoPointOfAFacetTouchesAboveItsBound) {
  std::mt19937 rng(11);
  int rising = 0, near_contact = 0;
  for (int trial = 0; trial < 1600; ++trial) {
    const Case k = random_case(rng, trial);
    const ToolFrame frame(k.cutter, k.pose);
    const auto touch = [&](const Vec3& s) { return frame.touch(k.cutter, s); };
    const double scanned = scan_facet(k.v[0], k.v[1], k.v[2], touch);
    const double bound = facet_touch_bound(k.v[0], k.v[1], k.v[2], frame.shape(k.cutter));
    if (!std::isfinite(scanned)) continue;
    EXPECT_GE(bound, scanned - 1e-12) << "trial " << trial;
    // Asked only whether it can rise above a level, it answers as the full bound does.
    for (const double enough : {scanned - 1e-3, scanned + 1e-5, scanned + 1e-2}) {
      const double early = facet_touch_bound(k.v[0], k.v[1], k.v[2], frame.shape(k.cutter), enough);
      EXPECT_GE(early, scanned - 1e-12) << "trial " << trial;
      EXPECT_EQ(early > enough, bound > enough) << "trial " << trial;
    }
    const double corners = std::max({touch(k.v[0]), touch(k.v[1]), touch(k.v[2])});
    if (scanned > corners + 1e-6) ++rising;
    // Near the contact on a small facet (its corners well inside the rim), the bound is within a few
    // micrometres of the truth; the far bound alone is off by about the facet's size times its slope.
    double rho_max = 0;
    for (const Vec3& v : k.v) rho_max = std::max(rho_max, (v - frame.centre - (v - frame.centre).dot(frame.axis) * frame.axis).norm());
    if (k.size <= 0.05 && rho_max < k.cutter.ro + 0.7 * k.cutter.ri && rho_max > k.cutter.ro + 0.2 * k.cutter.ri) {
      ++near_contact;
      EXPECT_LE(bound - scanned, 2e-3) << "trial " << trial;
    }
  }
  EXPECT_GT(rising, 200);  // facets whose inside touches above their corners: the curvature's case
  EXPECT_GT(near_contact, 50);
}

TEST(AxialTouchBound, NoPointOfAnEdgeTouchesAboveItsBound) {
  std::mt19937 rng(12);
  int rising = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Case k = random_case(rng, trial);
    const ToolFrame frame(k.cutter, k.pose);
    const auto touch = [&](const Vec3& s) { return frame.touch(k.cutter, s); };
    const double scanned = scan_edge(k.v[0], k.v[1], touch);
    if (!std::isfinite(scanned)) continue;
    EXPECT_GE(edge_touch_bound(k.v[0], k.v[1], frame.shape(k.cutter)), scanned - 1e-12) << "trial " << trial;
    if (scanned > std::max(touch(k.v[0]), touch(k.v[1])) + 1e-6) ++rising;
  }
  EXPECT_GT(rising, 500);
}

TEST(AxialTouchBound, NoPointOfACylinderTouchesAboveItsBound) {
  // Cylinders about points on or near the tool's lower sheet, flat or thick, along random normals near
  // the axis (as a block of a part's facets lies): random points inside and on the rims.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  int tight = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Case k = random_case(rng, trial);
    const ToolFrame frame(k.cutter, k.pose);
    const AxialTouchShape shape = frame.shape(k.cutter);
    const Vec3 centre = k.v[0];
    const Vec3 normal = (frame.axis + 0.5 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)).normalized();
    const double radius = std::min(k.size, 3.0), half = (trial % 3) * 0.02 * radius;
    const double bound = cylinder_touch_bound(centre, normal, half, radius, shape);
    const Vec3 e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
    double highest = -INFINITY;
    for (int i = 0; i < 4000; ++i) {
      const double r = radius * (i % 4 == 0 ? 1.0 : std::sqrt(u(rng))), phi = 6.3 * u(rng), h = half * (2 * u(rng) - 1);
      highest = std::max(highest, frame.touch(k.cutter, centre + r * (std::cos(phi) * e1 + std::sin(phi) * e2) + h * normal));
    }
    if (!std::isfinite(highest)) continue;
    EXPECT_GE(bound, highest - 1e-12) << "trial " << trial;
    if (bound - highest < 0.05 * radius) ++tight;
  }
  EXPECT_GT(tight, 50);
}

TEST(AxialTouchBound, PruningAFineMeshsFacetsLosesNoTouch) {
  // 0.1 mm facets of a gently curved part under tilted tools that nearly conform to it: thousands of
  // facets near each point, of which the bound keeps only those near the contact.
  const TriangleMesh mesh = test::grid_mesh([](double x, double y) { return -(x * x + 0.6 * y * y) / 80 + 0.02 * std::sin(3 * x); },
                                      -4, 4, -4, 4, 80);
  const MeshSurface surface(mesh, 0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 12; ++trial) {
    const Cutter cutter{trial % 2 ? CutterKind::Bullnose : CutterKind::Torus, 6.7, 6.0};
    ToolPosition pose;
    pose.axis = Vec3(0.15 * u(rng), 0.15 * u(rng), 1).normalized();
    pose.tip = Vec3(u(rng), u(rng), 0);
    const ToolFrame frame(cutter, pose);
    const auto cost = [&](const Vec3& s) { return -frame.touch(cutter, s); };
    const AxialTouchShape shape = frame.shape(cutter);
    const Vec2 xy = pose.tip.head<2>() + 3 * Vec2(u(rng), u(rng)).cwiseAbs().cwiseMin(0.8);
    const SurfacePoint from{surface.point(xy), xy, false, 0};
    const SurfacePoint pruned = surface.lowest_near(from, cost, 1.5, 1e-9, &shape);
    const SurfacePoint every = surface.lowest_near(from, cost, 1.5, 1e-9);  // no bounds: every facet searched
    EXPECT_LE(cost(pruned.p), cost(every.p) + 1e-9) << "trial " << trial;
    // Resolving only costs below a level: exact where the lowest is below it, never better than the
    // truth nor worse than the start where it is not.
    for (const double level : {cost(every.p) + 1e-3, cost(every.p) - 1e-3}) {
      const SurfacePoint resolved = surface.lowest_near(from, cost, 1.5, 1e-9, &shape, level);
      if (cost(every.p) < level) {
        EXPECT_LE(cost(resolved.p), cost(every.p) + 1e-9) << "trial " << trial;
      }
      EXPECT_GE(cost(resolved.p), cost(every.p) - 1e-9) << "trial " << trial;
      EXPECT_LE(cost(resolved.p), cost(from.p)) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace vcrf
