#include "vcrf/nurbs_patch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <utility>

#include "support/nurbs_shapes.h"
#include "surface/bspline_basis.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

using test::bezier_as_bspline;
using test::insert_knot_u;
using test::insert_knot_v;

double distance(const Vec3& a, const Vec3& b) { return (a - b).norm(); }

/// Jets side by side: the largest difference of each quantity relative to `scale` (one per quantity).
struct JetScale {
  double p = 1, d1 = 1, d2 = 1;
};

void expect_same_jet(const SurfaceJet& a, const SurfaceJet& b, const JetScale& s, double rel,
                     const std::string& where) {
  EXPECT_LE(distance(a.p, b.p), rel * s.p) << where;
  EXPECT_LE(distance(a.su, b.su), rel * s.d1) << where;
  EXPECT_LE(distance(a.sv, b.sv), rel * s.d1) << where;
  EXPECT_LE(distance(a.suu, b.suu), rel * s.d2) << where;
  EXPECT_LE(distance(a.suv, b.suv), rel * s.d2) << where;
  EXPECT_LE(distance(a.svv, b.svv), rel * s.d2) << where;
}

BezierPatch random_bezier(std::mt19937& rng, int m, int n) {
  std::uniform_real_distribution<double> jitter(-8, 8), height(0, 40);
  std::vector<std::vector<Vec3>> net(m + 1, std::vector<Vec3>(n + 1));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) net[i][j] = Vec3(30.0 * i + jitter(rng), 25.0 * j + jitter(rng), height(rng));
  return BezierPatch(net);
}

/// A random patch of degrees (p, q) with unclamped knots (optionally one interior knot repeated
/// `repeat` times) and, when `rational`, weights in [0.3, 3].
NurbsData random_nurbs(std::mt19937& rng, int p, int q, int rows, int cols, bool rational, int repeat = 1) {
  std::uniform_real_distribution<double> unit(0, 1), coord(-50, 50), weight(0.3, 3);
  const auto knots = [&](int deg, int n) {
    std::vector<double> t;
    double x = -1 + unit(rng);
    const int count = n + deg + 1;
    const int repeated_at = (count / 2);
    while (static_cast<int>(t.size()) < count) {
      x += 0.2 + unit(rng);
      const int times = static_cast<int>(t.size()) == repeated_at ? repeat : 1;
      for (int k = 0; k < times && static_cast<int>(t.size()) < count; ++k) t.push_back(x);
    }
    return t;
  };
  NurbsData d;
  d.degree_u = p, d.degree_v = q;
  d.knots_u = knots(p, rows);
  d.knots_v = knots(q, cols);
  d.control_points.assign(rows, std::vector<Vec3>(cols));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      d.control_points[i][j] = Vec3(10.0 * i + coord(rng) / 5, 10.0 * j + coord(rng) / 5, coord(rng));
  if (rational) {
    d.weights.assign(rows, std::vector<double>(cols));
    for (auto& row : d.weights)
      for (double& w : row) w = weight(rng);
  }
  return d;
}

Vec2 lerp(const Face& f, double a, double b) {
  const Vec2 lo = f.param_lo(), hi = f.param_hi();
  return Vec2(lo.x() + a * (hi.x() - lo.x()), lo.y() + b * (hi.y() - lo.y()));
}

TEST(BsplineBasis, MatchesTheNurbsBookExamples) {
  // The NURBS Book, Ex. 2.3 and 2.4: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, u = 5/2 lies in span 4;
  // N_{2,2} = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8 with derivatives -1/2, 0, 1/2 and (the quadratics
  // (3-u)^2/2, ..., (u-2)^2/2 of the span) second derivatives 1, -2, 1.
  const std::vector<double> t{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
  const int p = 2, n = 8, first = 2, last = 7;
  EXPECT_EQ(find_span(t.data(), p, n, first, last, 2.5), 4);
  EXPECT_EQ(find_span(t.data(), p, n, first, last, 0.0), 2);
  EXPECT_EQ(find_span(t.data(), p, n, first, last, -1.0), 2);
  EXPECT_EQ(find_span(t.data(), p, n, first, last, 3.999), 5);
  EXPECT_EQ(find_span(t.data(), p, n, first, last, 4.0), 7);  // the empty span [4, 4) is skipped
  EXPECT_EQ(find_span(t.data(), p, n, first, last, 5.0), 7);  // the upper end: the last non-empty span
  EXPECT_EQ(find_span(t.data(), p, n, first, last, std::nan("")), 7);
  SpanBasis basis;
  basis_functions(t.data(), p, 4, 2.5, basis);
  SpanBasisDerivatives ders;
  basis_function_derivatives(t.data(), p, 4, 2.5, ders);
  const double want[3][3] = {{1 / 8.0, 6 / 8.0, 1 / 8.0}, {-0.5, 0, 0.5}, {1, -2, 1}};
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(basis[r], want[0][r], 1e-15);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(ders[d][r], want[d][r], 1e-14) << d << " " << r;
  }
  // With the span's reciprocals precomputed: the same values.
  std::array<double, 16> reciprocals;
  span_reciprocals(t.data(), p, 4, reciprocals.data());
  SpanBasis fast;
  basis_functions(t.data(), p, 4, 2.5, reciprocals.data(), fast);
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(fast[r], want[0][r], 1e-15);
  // Degree 1: the second derivatives are zero, not garbage.
  basis_function_derivatives(t.data() + 1, 1, 3, 2.5, ders);
  EXPECT_EQ(ders[2][0], 0);
  EXPECT_EQ(ders[2][1], 0);
}

TEST(NurbsPatch, BezierAsBsplineWithInsertedKnotsIsTheSameSurface) {
  std::mt19937 rng(11);
  const BezierPatch bezier = random_bezier(rng, 3, 4);
  NurbsData d = bezier_as_bspline(bezier);
  std::vector<NurbsData> variants{d};
  d = insert_knot_u(d, 0.3);
  d = insert_knot_v(d, 0.55);
  variants.push_back(d);
  d = insert_knot_u(d, 0.7);
  d = insert_knot_u(d, 0.7);  // a double knot (multiplicity 2 < 3)
  d = insert_knot_v(d, 0.2);
  d = insert_knot_v(d, 0.8);
  variants.push_back(d);
  d = insert_knot_u(d, 0.7);  // multiplicity 3 = p: C0 in knots, the surface still the cubic
  variants.push_back(d);
  // The same with equal weights 2: the rational code path on a polynomial surface.
  NurbsData weighted = d;
  weighted.weights.assign(d.control_points.size(), std::vector<double>(d.control_points[0].size(), 2.0));
  variants.push_back(weighted);
  // Unequal weights of a rational Bézier-as-B-spline that insertion must carry exactly.
  NurbsData rational = bezier_as_bspline(bezier);
  rational.weights = {{1, 2, 1, 1.5, 1}, {0.7, 1, 1.2, 1, 1}, {1, 1, 1, 0.5, 1}, {1, 1.3, 1, 1, 2}};
  const NurbsPatch rational_reference(rational);
  const NurbsPatch rational_refined(insert_knot_v(insert_knot_u(insert_knot_u(rational, 0.4), 0.4), 0.6));

  JetScale scale;
  scale.p = (bezier.control_box().max - bezier.control_box().min).norm();
  scale.d1 = bezier.speed_bound().maxCoeff();
  scale.d2 = 0;
  for (int a = 0; a <= 20; ++a)
    for (int b = 0; b <= 20; ++b) {
      const auto j = bezier.jet(a / 20.0, b / 20.0);
      scale.d2 = std::max({scale.d2, j.suu.norm(), j.suv.norm(), j.svv.norm()});
    }
  ASSERT_EQ(variants.back().knots_u.size(), 8u + 4u);
  for (size_t k = 0; k < variants.size(); ++k) {
    const NurbsPatch patch(variants[k]);
    EXPECT_EQ(patch.param_lo(), Vec2(0, 0));
    EXPECT_EQ(patch.param_hi(), Vec2(1, 1));
    EXPECT_FALSE(patch.rational());
    EXPECT_EQ(patch.kind(), "bspline");
    for (int a = 0; a <= 40; ++a)
      for (int b = 0; b <= 40; ++b) {
        const double u = a / 40.0, v = b / 40.0;  // includes 0, 1 and the inserted knots 0.2, 0.3, 0.7, 0.8
        const std::string where =
            "variant " + std::to_string(k) + " at " + std::to_string(u) + ", " + std::to_string(v);
        EXPECT_LE(distance(patch.point(Vec2(u, v)), bezier.point(u, v)), 1e-12 * scale.p) << where;
        expect_same_jet(patch.jet(Vec2(u, v)), bezier.jet(u, v), scale, 1e-12, where);
        if (k == 0) {
          expect_same_jet(rational_refined.jet(Vec2(u, v)), rational_reference.jet(Vec2(u, v)), scale, 1e-12, where);
        }
      }
  }
  EXPECT_TRUE(rational_refined.rational());
  EXPECT_EQ(rational_refined.kind(), "nurbs");
}

TEST(NurbsPatch, SplitBezierPatchesMeetTheOriginal) {
  std::mt19937 rng(5);
  const BezierPatch bezier = random_bezier(rng, 3, 2);
  const double us = 0.35, vs = 0.6;
  const auto parts = test::split_bezier(bezier, us, vs);
  ASSERT_EQ(parts.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const double u0 = k < 2 ? 0 : us, u1 = k < 2 ? us : 1, v0 = k % 2 == 0 ? 0 : vs, v1 = k % 2 == 0 ? vs : 1;
    for (double a : {0.0, 0.3, 1.0})
      for (double b : {0.0, 0.7, 1.0})
        EXPECT_LE(distance(parts[k].point(a, b), bezier.point(u0 + a * (u1 - u0), v0 + b * (v1 - v0))), 1e-12 * 100);
  }
}

TEST(NurbsPatch, DerivativesMatchFiniteDifferencesOnRandomRationalPatches) {
  std::mt19937 rng(3);
  const int degrees[][2] = {{1, 1}, {2, 1}, {2, 3}, {3, 3}, {4, 2}, {5, 4}};
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  for (const auto& dq : degrees) {
    for (int repeat : {1, 2}) {
      if (repeat > std::min(dq[0], dq[1])) continue;
      const int p = dq[0], q = dq[1];
      const NurbsPatch patch(random_nurbs(rng, p, q, p + 4, q + 3, true, repeat));
      ASSERT_TRUE(patch.rational());
      const Vec2 size = patch.param_hi() - patch.param_lo();
      const double hu = 1e-5 * size.x(), hv = 1e-5 * size.y();
      const auto near_knot = [&](const std::vector<double>& t, double x, double h) {
        for (double k : t)
          if (std::abs(x - k) < 10 * h) return true;
        return false;
      };
      double d1 = 0, d2 = 0;
      std::vector<Vec2> params;
      while (params.size() < 40) {
        const Vec2 uv = lerp(patch, unit(rng), unit(rng));
        if (near_knot(patch.data().knots_u, uv.x(), hu) || near_knot(patch.data().knots_v, uv.y(), hv)) continue;
        params.push_back(uv);
        const auto j = patch.jet(uv);
        d1 = std::max({d1, j.su.norm(), j.sv.norm()});
        d2 = std::max({d2, j.suu.norm(), j.suv.norm(), j.svv.norm()});
      }
      for (const Vec2& uv : params) {
        const auto j = patch.jet(uv);
        const Vec2 du(hu, 0), dv(0, hv);
        const std::string where = std::to_string(p) + "x" + std::to_string(q) + " repeat " + std::to_string(repeat);
        EXPECT_LE(distance(j.p, patch.point(uv)), 1e-12 * d1 * size.norm()) << where;
        EXPECT_LE(distance(j.su, (patch.point(uv + du) - patch.point(uv - du)) / (2 * hu)), 1e-6 * d1) << where;
        EXPECT_LE(distance(j.sv, (patch.point(uv + dv) - patch.point(uv - dv)) / (2 * hv)), 1e-6 * d1) << where;
        EXPECT_LE(distance(j.suu, (patch.jet(uv + du).su - patch.jet(uv - du).su) / (2 * hu)), 1e-5 * d2) << where;
        EXPECT_LE(distance(j.suv, (patch.jet(uv + dv).su - patch.jet(uv - dv).su) / (2 * hv)), 1e-5 * d2) << where;
        EXPECT_LE(distance(j.suv, (patch.jet(uv + du).sv - patch.jet(uv - du).sv) / (2 * hu)), 1e-5 * d2) << where;
        EXPECT_LE(distance(j.svv, (patch.jet(uv + dv).sv - patch.jet(uv - dv).sv) / (2 * hv)), 1e-5 * d2) << where;
      }
    }
  }
}

/// The Cox-de Boor recursion as written (N_i,0 the indicator of [t_i, t_i+1), 0/0 = 0): an oracle
/// that shares nothing with the triangle of A2.2.
double cox_de_boor(const std::vector<double>& t, int i, int p, double u) {
  if (p == 0) return t[i] <= u && u < t[i + 1] ? 1.0 : 0.0;
  double value = 0;
  if (t[i + p] > t[i]) value += (u - t[i]) / (t[i + p] - t[i]) * cox_de_boor(t, i, p - 1, u);
  if (t[i + p + 1] > t[i + 1])
    value += (t[i + p + 1] - u) / (t[i + p + 1] - t[i + 1]) * cox_de_boor(t, i + 1, p - 1, u);
  return value;
}

TEST(NurbsPatch, PointsMatchTheCoxDeBoorRecursionForUnclampedAndRepeatedKnots) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0, 1);
  const int degrees[][3] = {{1, 2, 1}, {2, 3, 2}, {3, 3, 3}, {4, 2, 2}, {5, 4, 3}};  // p, q, repeat
  for (const auto& c : degrees) {
    const NurbsData d = random_nurbs(rng, c[0], c[1], c[0] + 5, c[1] + 4, true, c[2]);
    const NurbsPatch patch(d);
    for (int k = 0; k < 50; ++k) {
      const Vec2 uv = lerp(patch, unit(rng), unit(rng));
      Vec3 sum = Vec3::Zero();
      double w = 0;
      for (size_t i = 0; i < d.control_points.size(); ++i)
        for (size_t j = 0; j < d.control_points[0].size(); ++j) {
          const double b = d.weights[i][j] * cox_de_boor(d.knots_u, static_cast<int>(i), c[0], uv.x()) *
                           cox_de_boor(d.knots_v, static_cast<int>(j), c[1], uv.y());
          sum += b * d.control_points[i][j];
          w += b;
        }
      EXPECT_LE(distance(patch.point(uv), sum / w), 1e-12 * 100) << c[0] << "x" << c[1];
    }
  }
}

TEST(NurbsPatch, UpperEndOfTheDomainIsTheLimitFromInside) {
  std::mt19937 rng(8);
  const NurbsPatch patch(random_nurbs(rng, 3, 2, 6, 5, true));
  const Vec2 hi = patch.param_hi(), lo = patch.param_lo();
  const Vec2 eps = 1e-9 * (hi - lo);
  for (const Vec2& corner : {hi, Vec2(hi.x(), lo.y()), Vec2(lo.x(), hi.y())}) {
    const Vec2 inside(corner.x() == hi.x() ? corner.x() - eps.x() : corner.x() + eps.x(),
                      corner.y() == hi.y() ? corner.y() - eps.y() : corner.y() + eps.y());
    EXPECT_LE(distance(patch.point(corner), patch.point(inside)), 1e-6);
  }
  // A NaN parameter gives a NaN point, not an index out of range.
  EXPECT_TRUE(patch.point(Vec2(std::nan(""), lo.y())).hasNaN());
  EXPECT_TRUE(patch.jet(Vec2(lo.x(), std::nan(""))).p.hasNaN());
  // A clamped patch ends at its corner control points.
  const NurbsPatch cylinder(test::half_cylinder(20, 50));
  EXPECT_LE(distance(cylinder.point(Vec2(1, 1)), Vec3(-20, 50, 0)), 1e-12);
  EXPECT_LE(distance(cylinder.point(Vec2(0, 0)), Vec3(20, 0, 0)), 1e-12);
}

TEST(NurbsPatch, CylinderIsExact) {
  const double r = 20, length = 50;
  const NurbsPatch cylinder(test::half_cylinder(r, length));
  EXPECT_TRUE(cylinder.rational());
  EXPECT_EQ(cylinder.kind(), "nurbs");
  EXPECT_LE(distance(cylinder.point(Vec2(0.5, 0.3)), Vec3(0, 0.3 * length, r)), 1e-12 * r);  // the double knot
  for (int a = 0; a <= 64; ++a)
    for (int b = 0; b <= 8; ++b) {
      const double u = a / 64.0, v = b / 8.0;
      const auto j = cylinder.jet(Vec2(u, v));
      const Vec3 radial(j.p.x(), 0, j.p.z());
      EXPECT_NEAR(radial.norm(), r, 1e-12 * r) << u;
      EXPECT_NEAR(j.p.y(), v * length, 1e-12 * length);
      EXPECT_GE(j.p.z(), -1e-12);
      Vec3 n;
      ASSERT_TRUE(upward_normal(j, n));
      if (j.p.z() > 1e-9) {
        EXPECT_LE(distance(n, radial / r), 1e-12) << u;
      }
      // Curvature across the axis: the normal curvature along S_u is 1/r (II/I with n inward = -radial).
      const Vec3 inward = -radial / r;
      EXPECT_NEAR(j.suu.dot(inward) / j.su.squaredNorm(), 1 / r, 1e-12 / r) << u;
      EXPECT_NEAR(j.svv.dot(inward), 0, 1e-12);
    }
}

TEST(NurbsPatch, SphereOctantIsExactWithCurvatureOneOverR) {
  const double r = 30;
  const NurbsPatch sphere(test::sphere_octant(r));
  for (int a = 0; a <= 32; ++a)
    for (int b = 0; b <= 32; ++b) {
      const double u = a / 32.0 * 0.97, v = b / 32.0;  // away from the pole u = 1, where S_v vanishes
      const auto j = sphere.jet(Vec2(u, v));
      EXPECT_NEAR(j.p.norm(), r, 1e-12 * r);
      EXPECT_GE(j.p.minCoeff(), -1e-12);
      const Vec3 n = j.su.cross(j.sv).normalized();
      EXPECT_LE(distance(n.dot(j.p) > 0 ? n : Vec3(-n), j.p / r), 1e-11);
      // The second fundamental form is kappa times the first, kappa = -1/r for the outward normal.
      const Vec3 outward = j.p / r;
      const double e = j.su.dot(j.su), f = j.su.dot(j.sv), g = j.sv.dot(j.sv);
      const double l = j.suu.dot(outward), m = j.suv.dot(outward), nn = j.svv.dot(outward);
      const double tol = 1e-11 * (e + g) / r;
      EXPECT_NEAR(l, -e / r, tol);
      EXPECT_NEAR(m, -f / r, tol);
      EXPECT_NEAR(nn, -g / r, tol);
      const double gauss = (l * nn - m * m) / (e * g - f * f);
      EXPECT_NEAR(gauss, 1 / (r * r), 1e-9 / (r * r));
    }
}

TEST(NurbsPatch, SpeedBoundHoldsOnRandomPatches) {
  std::mt19937 rng(21);
  const int degrees[][2] = {{1, 1}, {2, 2}, {3, 2}, {5, 4}, {2, 5}};
  for (const auto& dq : degrees)
    for (bool rational : {false, true})
      for (int repeat : {1, 2}) {
        if (repeat > std::min(dq[0], dq[1])) continue;
        const NurbsPatch patch(random_nurbs(rng, dq[0], dq[1], dq[0] + 3, dq[1] + 4, rational, repeat));
        const Vec2 bound = patch.speed_bound();
        double su = 0, sv = 0;
        for (int a = 0; a <= 60; ++a)
          for (int b = 0; b <= 60; ++b) {
            const auto j = patch.jet(lerp(patch, a / 60.0, b / 60.0));
            su = std::max(su, j.su.norm());
            sv = std::max(sv, j.sv.norm());
          }
        EXPECT_GE(bound.x(), su) << dq[0] << "x" << dq[1] << " rational " << rational;
        EXPECT_GE(bound.y(), sv) << dq[0] << "x" << dq[1] << " rational " << rational;
        // Tight as well (measured: within 1.05 of the grid's maximum for these B-splines, 2 for these
        // rational patches with neighbouring weights up to 10 apart).
        const double slack = rational ? 2.5 : 1.2;
        EXPECT_LE(bound.x(), slack * su) << dq[0] << "x" << dq[1] << " rational " << rational;
        EXPECT_LE(bound.y(), slack * sv) << dq[0] << "x" << dq[1] << " rational " << rational;
      }
  // The exact cylinder (measured: 1.08 and 1.10 times the true maxima).
  const NurbsPatch cylinder(test::half_cylinder(20, 50));
  double su = 0;
  for (int a = 0; a <= 200; ++a) su = std::max(su, cylinder.jet(Vec2(a / 200.0, 0.5)).su.norm());
  EXPECT_GE(cylinder.speed_bound().x(), su);
  EXPECT_LE(cylinder.speed_bound().x(), 1.15 * su);
  // The straight extrusion: |S_v| = 50 everywhere; the rational bound keeps part of a window's weight ratio.
  EXPECT_GE(cylinder.speed_bound().y(), 50);
  EXPECT_LE(cylinder.speed_bound().y(), 1.15 * 50);
}

/// The largest |S_uu|, |S_uv|, |S_vv| on a grid of (n + 1)^2 parameters.
Vec3 sampled_second_derivatives(const Face& patch, int n) {
  Vec3 out = Vec3::Zero();
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const auto j = patch.jet(lerp(patch, a / double(n), b / double(n)));
      out = out.cwiseMax(Vec3(j.suu.norm(), j.suv.norm(), j.svv.norm()));
    }
  return out;
}

TEST(NurbsPatch, SecondDerivativeBoundHoldsOnRandomPatches) {
  std::mt19937 rng(33);
  const int degrees[][2] = {{2, 2}, {3, 2}, {5, 4}, {2, 5}, {3, 3}};
  for (const auto& dq : degrees)
    for (bool rational : {false, true})
      for (int repeat : {1, 2}) {
        if (repeat >= std::min(dq[0], dq[1])) continue;  // a knot of multiplicity the degree is a crease
        for (int copy = 0; copy < 3; ++copy) {
          const NurbsPatch patch(random_nurbs(rng, dq[0], dq[1], dq[0] + 3, dq[1] + 4, rational, repeat));
          const std::optional<Vec3> bound = patch.second_derivative_bound();
          ASSERT_TRUE(bound.has_value()) << dq[0] << "x" << dq[1];
          const Vec3 sampled = sampled_second_derivatives(patch, 80);
          const std::string what = std::to_string(dq[0]) + "x" + std::to_string(dq[1]) + (rational ? " rational" : "") +
                                   " repeat " + std::to_string(repeat);
          for (int k = 0; k < 3; ++k) {
            EXPECT_GE((*bound)[k], sampled[k]) << what << " component " << k;
            // Tight enough to be useful (measured: B-splines within 1.06 of the grid's maximum, these
            // rational patches, weights 0.3 to 3 at random, within 1.3 to 5.7).
            EXPECT_LE((*bound)[k], (rational ? 8 : 1.2) * sampled[k] + 1e-9) << what << " component " << k;
          }
        }
      }
}

TEST(NurbsPatch, SecondDerivativeBoundOfTheCylinderAndCreases) {
  const NurbsPatch cylinder(test::half_cylinder(20, 50));
  const std::optional<Vec3> bound = cylinder.second_derivative_bound();
  ASSERT_TRUE(bound.has_value());
  const Vec3 sampled = sampled_second_derivatives(cylinder, 200);
  EXPECT_GE(bound->x(), sampled.x());
  EXPECT_LE(bound->x(), 2 * sampled.x());  // measured 1.8
  EXPECT_GE(bound->y(), sampled.y());  // S_uv: the extrusion's is zero, the bound need not be
  EXPECT_LE(bound->z(), 1e-9);         // straight along v: S_vv = 0, and the weights do not vary along v
  // The cylinder's arcs meet at a double knot, tangent: not a crease.
  EXPECT_FALSE(cylinder.creased_within(cylinder.param_lo(), cylinder.param_hi()));
  // Random control points at a double knot in degree 2 (or any knot in degree 1) make one: S_u jumps
  // there, and the bound holds on either side (sampled within each span), not across.
  std::mt19937 rng(5);
  for (const auto& [p, repeat] : {std::pair{2, 2}, std::pair{1, 1}}) {
    const NurbsPatch creased(random_nurbs(rng, p, 3, 6, 7, false, repeat));
    const auto& t = creased.data().knots_u;
    double knot = 0, last = 0;  // the first and last interior knots that are creases
    for (int k = p + 1; k < 6; ++k)
      if (t[k] > t[p] && t[k] < t[6] && std::count(t.begin(), t.end(), t[k]) >= p) {
        if (knot == 0) knot = t[k];
        last = t[k];
      }
    ASSERT_NE(knot, 0);
    const Vec2 lo = creased.param_lo(), hi = creased.param_hi();
    EXPECT_TRUE(creased.creased_within(lo, hi)) << "degree " << p;
    EXPECT_FALSE(creased.creased_within(lo, Vec2(knot, hi.y()))) << "a crease on the rectangle's edge is not inside it";
    EXPECT_FALSE(creased.creased_within(Vec2(last, lo.y()), hi));
    EXPECT_TRUE(creased.creased_within(Vec2(knot - 1e-9, lo.y()), Vec2(knot + 1e-9, hi.y())));
    const std::optional<Vec3> creased_bound = creased.second_derivative_bound();
    ASSERT_TRUE(creased_bound.has_value());
    const double eps = 1e-9 * (hi.x() - lo.x());
    const auto below = creased.jet(Vec2(knot - eps, 0.5 * (lo.y() + hi.y()))).su;
    const auto above = creased.jet(Vec2(knot + eps, 0.5 * (lo.y() + hi.y()))).su;
    EXPECT_GT((above - below).norm(), 1e-3 * above.norm()) << "S_u jumps at the crease";
    const Vec3 creased_sampled = sampled_second_derivatives(creased, 80);
    for (int k = 0; k < 3; ++k)
      EXPECT_GE((*creased_bound)[k], creased_sampled[k]) << "degree " << p << " component " << k;
  }
}

TEST(NurbsPatch, RationalRowsEachSmoothAtADoubleKnotCanStillMakeACrease) {
  // A review's counterexample: along u one row is the exact half circle (two tangent quarter arcs at
  // the double knot 1/2), the other a straight line through the same knot; each row alone has a
  // continuous S_u, but the weights differ between the rows, so the patch between them does not.
  const double c = std::sqrt(0.5);
  NurbsData d;
  d.degree_u = 2, d.degree_v = 1;
  d.knots_u = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
  d.knots_v = {0, 0, 1, 1};
  const Vec3 circle[5] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0}};
  const double circle_w[5] = {1, c, 1, c, 1};
  const Vec3 line[5] = {{1, 0, 1}, {0.5, 0, 1}, {0, 0, 1}, {-0.5, 0, 1}, {-1, 0, 1}};
  for (int i = 0; i < 5; ++i) {
    d.control_points.push_back({circle[i], line[i]});
    d.weights.push_back({circle_w[i], 1});
  }
  const NurbsPatch patch(d);
  const Vec3 below = patch.jet(Vec2(0.5 - 1e-9, 0.5)).su, above = patch.jet(Vec2(0.5 + 1e-9, 0.5)).su;
  ASSERT_GT((above - below).norm(), 0.1) << "S_u jumps mid-way between the rows";
  EXPECT_TRUE(patch.creased_within(patch.param_lo(), patch.param_hi()));
  // The same patch far from the origin (the tolerance must not grow with the distance; a review found
  // a 4 % jump passing at 1e6 mm when the test was made in the file's frame), and a small crease
  // there: one weight of the extruded arcs' second row nudged by 1e-4.
  for (const double far : {1e6, 1e8}) {
    NurbsData moved = d;
    for (auto& row : moved.control_points)
      for (Vec3& p : row) p += Vec3(far, -far, far);
    EXPECT_TRUE(NurbsPatch(moved).creased_within(patch.param_lo(), patch.param_hi())) << far;
    NurbsData small = moved;
    for (int i = 0; i < 5; ++i) small.control_points[i][1] = small.control_points[i][0] + Vec3(0, 0, 2);  // an extrusion
    for (int i = 0; i < 5; ++i) small.weights[i][1] = small.weights[i][0];
    EXPECT_FALSE(NurbsPatch(small).creased_within(patch.param_lo(), patch.param_hi())) << "the extruded arcs, " << far;
    small.weights[3][1] *= 1 + 1e-4;  // the point kept, its weight nudged
    const NurbsPatch nudged(small);
    const Vec3 b = nudged.jet(Vec2(0.5 - 1e-9, 1.0)).su, a = nudged.jet(Vec2(0.5 + 1e-9, 1.0)).su;
    ASSERT_GT((a - b).norm(), 1e-6 * a.norm()) << "a small real jump at " << far;
    EXPECT_TRUE(nudged.creased_within(patch.param_lo(), patch.param_hi())) << "a small crease at " << far;
  }
  // Each row alone (the extrusion of either) is smooth there.
  for (int row = 0; row < 2; ++row) {
    NurbsData e = d;
    for (int i = 0; i < 5; ++i) {
      e.control_points[i] = {d.control_points[i][row], d.control_points[i][row] + Vec3(0, 0, 2)};
      e.weights[i] = {d.weights[i][row], d.weights[i][row]};
    }
    const NurbsPatch extrusion(e);
    EXPECT_FALSE(extrusion.creased_within(extrusion.param_lo(), extrusion.param_hi())) << "row " << row;
  }
}

TEST(NurbsPatch, HullBoxContainsTheSurface) {
  std::mt19937 rng(4);
  const NurbsPatch patch(random_nurbs(rng, 3, 3, 6, 6, true));
  const Box3 box = patch.hull_box();
  for (int a = 0; a <= 30; ++a)
    for (int b = 0; b <= 30; ++b) {
      const Vec3 p = patch.point(lerp(patch, a / 30.0, b / 30.0));
      EXPECT_TRUE((p.array() >= box.min.array() - 1e-9).all() && (p.array() <= box.max.array() + 1e-9).all());
    }
}

// --- validation: one test per kind of bad input -------------------------------------------------

NurbsData small_valid() {
  NurbsData d;
  d.degree_u = 2, d.degree_v = 1;
  d.knots_u = {0, 0, 0, 0.5, 1, 1, 1};
  d.knots_v = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) d.control_points.push_back({Vec3(10 * i, 0, i % 2), Vec3(10 * i, 10, 1)});
  return d;
}

std::string message(const NurbsData& d, const std::string& origin = "part.json: patches[1]") {
  try {
    const NurbsPatch patch(d, origin);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

#define EXPECT_MESSAGE(data, text)                                              \
  do {                                                                          \
    const std::string got = message(data);                                      \
    EXPECT_NE(got.find(text), std::string::npos) << got;                        \
    EXPECT_EQ(got.rfind("part.json: patches[1]: ", 0), 0u) << got;              \
  } while (0)

TEST(NurbsPatchValidation, AcceptsTheSmallValidPatch) { EXPECT_EQ(message(small_valid()), "(accepted)"); }

TEST(NurbsPatchValidation, DegreeBelowOne) {
  NurbsData d = small_valid();
  d.degree_v = 0;
  EXPECT_MESSAGE(d, "degree_v (degree[1]) is 0: degrees must be at least 1");
}

TEST(NurbsPatchValidation, DegreeAboveTheMaximum) {
  NurbsData d = small_valid();
  d.degree_u = 16;
  EXPECT_MESSAGE(d, "at most 15 in each direction");
}

TEST(NurbsPatchValidation, DegreeBeyondTheNet) {
  NurbsData d = small_valid();
  d.degree_u = 4;
  d.knots_u = {0, 0, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_MESSAGE(d, "degree_u 4 needs at least 5 control points along u; control_points has 4 rows");
}

TEST(NurbsPatchValidation, EmptyNet) {
  NurbsData d = small_valid();
  d.control_points.clear();
  EXPECT_MESSAGE(d, "control_points is empty");
}

TEST(NurbsPatchValidation, RaggedNet) {
  NurbsData d = small_valid();
  d.control_points[2].pop_back();
  EXPECT_MESSAGE(d, "control_points is not rectangular: row 2 has 1 points, row 0 has 2");
}

TEST(NurbsPatchValidation, NonFiniteControlPoint) {
  NurbsData d = small_valid();
  d.control_points[1][1].y() = std::nan("");
  EXPECT_MESSAGE(d, "control_points[1][1] is not finite");
}

TEST(NurbsPatchValidation, ControlPointTooFarOut) {
  NurbsData d = small_valid();
  d.control_points[3][0].z() = 2e9;
  EXPECT_MESSAGE(d, "control_points[3][0] is too far out: coordinates must lie within +-1e9 mm");
}

TEST(NurbsPatchValidation, KnotCountDoesNotMatch) {
  NurbsData d = small_valid();
  d.knots_u.push_back(1);
  EXPECT_MESSAGE(d, "knots_u has 8 knots; 4 control points along u of degree 2 need 4 + 2 + 1 = 7");
}

TEST(NurbsPatchValidation, NonFiniteKnot) {
  NurbsData d = small_valid();
  d.knots_v[2] = INFINITY;
  EXPECT_MESSAGE(d, "knots_v[2] is not finite");
}

TEST(NurbsPatchValidation, DecreasingKnots) {
  NurbsData d = small_valid();
  d.knots_u[3] = -0.5;
  EXPECT_MESSAGE(d, "knots_u[3] is smaller than knots_u[2]");
}

TEST(NurbsPatchValidation, EmptyDomain) {
  NurbsData d = small_valid();
  d.knots_v = {0, 1, 1, 2};  // degree 1, 2 points: domain knots_v[1] .. knots_v[2] = [1, 1]
  EXPECT_MESSAGE(d, "the parameter domain knots_v[1] .. knots_v[2] along v is empty");
}

TEST(NurbsPatchValidation, InteriorKnotOfMultiplicityDegreePlusOne) {
  NurbsData d = small_valid();
  d.knots_u = {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1};
  for (int i = 0; i < 2; ++i) d.control_points.push_back({Vec3(40 + 10 * i, 0, 0), Vec3(40 + 10 * i, 10, 0)});
  EXPECT_MESSAGE(d, "knots_u: the knot 0.5 appears 3 times inside the domain; a degree-2 direction allows at most 2");
}

TEST(NurbsPatchValidation, KnotBeyondDegreePlusOneAtTheEnd) {
  NurbsData d = small_valid();
  d.knots_u = {0, 0, 0, 0, 1, 1, 1};
  EXPECT_MESSAGE(d, "knots_u: the knot 0 appears 4 times; a degree-2 direction allows at most degree + 1 = 3");
}

TEST(NurbsPatchValidation, WeightsOfAnotherShape) {
  NurbsData d = small_valid();
  d.weights.assign(3, std::vector<double>(2, 1.0));
  EXPECT_MESSAGE(d, "weights has 3 rows; control_points has 4");
  d.weights.assign(4, std::vector<double>(2, 1.0));
  d.weights[2].push_back(1);
  EXPECT_MESSAGE(d, "weights[2] has 3 entries; control_points[2] has 2");
}

TEST(NurbsPatchValidation, ZeroWeight) {
  NurbsData d = small_valid();
  d.weights.assign(4, std::vector<double>(2, 1.0));
  d.weights[1][0] = 0;
  EXPECT_MESSAGE(d, "weights[1][0] is 0: weights must be positive");
}

TEST(NurbsPatchValidation, NegativeWeight) {
  NurbsData d = small_valid();
  d.weights.assign(4, std::vector<double>(2, 1.0));
  d.weights[3][1] = -2;
  EXPECT_MESSAGE(d, "weights[3][1] is -2: weights must be positive");
}

TEST(NurbsPatchValidation, NonFiniteWeight) {
  NurbsData d = small_valid();
  d.weights.assign(4, std::vector<double>(2, 1.0));
  d.weights[0][1] = std::nan("");
  EXPECT_MESSAGE(d, "weights[0][1] is not finite");
}

TEST(NurbsPatchValidation, WeightsOfTooDifferentSizes) {
  NurbsData d = small_valid();
  d.weights.assign(4, std::vector<double>(2, 1.0));
  d.weights[0][1] = 1e-13;
  EXPECT_MESSAGE(d, "their ratio must stay below 1e12");
}

TEST(NurbsPatchValidation, NoOriginNoPrefix) {
  NurbsData d = small_valid();
  d.degree_u = 0;
  EXPECT_EQ(message(d, "").rfind("degree_u", 0), 0u);
}

}  // namespace
}  // namespace vcrf
