#include "surface/facet_turn_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "surface/hull_support.h"
#include "surface/line_minimum.h"

namespace vcrf {
namespace {

/// A facet this close (mm) to the tool before it turns, at its support point, is already touched or cut:
/// its lowest turn is 0 or the rays' round-off of it, which the closed form does not resolve.
constexpr double kTouchedBeforeTurn = 1e-9;
/// Planes whose normal is within this of the axis at a touch meet the tool along its whole bottom circle.
constexpr double kMinAcross = 1e-6;
/// Barycentric slack of the inside test.
constexpr double kInsideSlack = 1e-12;
/// The rim of the excluded ball is taken this much (relative) outside it, and scanned at this many angles
/// before Brent's method refines the best.
constexpr double kRimOutside = 1e-6;
constexpr int kRimScan = 48;
/// An arc of the rim inside the facet (between two crossings of its edges) is scanned at this many angles
/// at least (and as densely as the whole circle's scan where it is longer).
constexpr int kArcScan = 12;
/// Newton steps at most per root (each piece is monotone and bracketed: bisection takes over).
constexpr int kMaxRootSteps = 100;

/// p(x) = c[0] + c[1] x + ... + c[degree] x^degree.
struct Polynomial {
  std::array<double, 5> c{};
  int degree = 0;
};

double value(const Polynomial& p, double x, double& slope) {
  double v = p.c[p.degree], d = 0;
  for (int k = p.degree - 1; k >= 0; --k) d = d * x + v, v = v * x + p.c[k];
  slope = d;
  return v;
}

/// The root in [lo, hi] of p, monotone there with p(lo) and p(hi) of opposite signs: Newton's steps,
/// bisection wherever a step would leave the bracket.
double bracketed_root(const Polynomial& p, double lo, double hi, double f_lo) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < kMaxRootSteps; ++it) {
    double slope;
    const double f = value(p, x, slope);
    if (f == 0) return x;
    ((f < 0) == (f_lo < 0) ? lo : hi) = x;
    double next = slope != 0 ? x - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * (1 + std::abs(x))) return next;
    x = next;
  }
  return x;
}

/// The points of [lo, hi] where p changes sign (or is exactly zero), ascending: p is monotone between
/// the points where its derivative changes sign, so each such piece holds at most one. Returns how many.
int sign_changes(const Polynomial& p, double lo, double hi, std::array<double, 4>& out) {
  if (p.degree <= 0) return 0;
  if (p.degree == 1) {
    if (p.c[1] == 0) return 0;
    const double r = -p.c[0] / p.c[1];
    if (!(r >= lo && r <= hi)) return 0;
    out[0] = r;
    return 1;
  }
  Polynomial derivative;
  derivative.degree = p.degree - 1;
  for (int k = 1; k <= p.degree; ++k) derivative.c[k - 1] = k * p.c[k];
  std::array<double, 4> turns;
  const int m = sign_changes(derivative, lo, hi, turns);
  std::array<double, 6> cuts;
  cuts[0] = lo;
  for (int k = 0; k < m; ++k) cuts[k + 1] = turns[k];
  cuts[m + 1] = hi;
  int n = 0;
  double slope;
  double f0 = value(p, lo, slope);
  for (int k = 0; k <= m && n < 4; ++k) {
    const double x0 = cuts[k], x1 = cuts[k + 1];
    const double f1 = value(p, x1, slope);
    if (f0 == 0) {
      if (n == 0 || out[n - 1] != x0) out[n++] = x0;
    } else if (f1 != 0 && (f0 < 0) != (f1 < 0) && x1 > x0) {
      out[n++] = bracketed_root(p, x0, x1, f0);
    }
    f0 = f1;
  }
  if (f0 == 0 && n < 4 && (n == 0 || out[n - 1] != hi)) out[n++] = hi;
  return n;
}

/// The point of the triangle a, b, c closest to p (Ericson, "Real-Time Collision Detection", 5.1.5:
/// the Voronoi region of p among the triangle's vertices, edges and inside).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// The pivot frame's coordinates (x along e, y along t, s along a) of a world point.
Vec3 to_local(const TurnTouchShape& f, const Vec3& p) {
  const Vec3 d = p - f.origin;
  return {d.dot(f.e), d.dot(f.t), d.dot(f.a)};
}

/// Inside test of the point s of the plane of a, b, c (degenerate facets never get here).
bool inside(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& s) {
  return facet_coordinates(a, b, c, s).inside(kInsideSlack);
}

/// The hull's support point towards -n after the turn whose cosine and sine (in the frame's rotation,
/// sense folded in) are cb, sb (local coordinates); false where n is on the axis.
bool support_point(const TurnTouchShape& f, const Vec3& n, double cb, double sb, Vec3& out) {
  return hull_support_point(Vec3(-f.ro * cb, -f.ro * sb, 0), Vec3(-sb, cb, 0), f.ro, f.ri, n, kMinAcross, out);
}

/// The turns, as u = tan(b / 2) in [0, u_max] ascending, at which the hull touches the plane n . x = plane
/// from the side n (local coordinates): the sign changes of the quartic Q with H >= 0.
int plane_touches(const TurnTouchShape& f, const Vec3& n, double plane, double u_max, std::array<double, 4>& out) {
  // h(b) = n . C(b) - plane - Ri = a1 cos b + b1 sin b + c1, n . t(b) = a2 cos b + b2 sin b; times
  // (1 + u^2) these are the quadratics H(u) and W(u) of u = tan(b / 2).
  const double sense = f.sense;
  const double a1 = -f.ro * n.x(), b1 = -f.ro * n.y() * sense, c1 = -plane - f.ri;
  const double a2 = n.y(), b2 = -n.x() * sense;
  const std::array<double, 3> h{a1 + c1, 2 * b1, c1 - a1}, w{a2, 2 * b2, -a2};
  const double ro2 = f.ro * f.ro;
  // Q(u) = H^2 + Ro^2 W^2 - Ro^2 (1 + u^2)^2: zero where the hull touches the plane, or where h < 0 (the
  // squared equation's other branch, left out).
  Polynomial q;
  q.degree = 4;
  q.c[0] = h[0] * h[0] + ro2 * (w[0] * w[0] - 1);
  q.c[1] = 2 * h[0] * h[1] + ro2 * 2 * w[0] * w[1];
  q.c[2] = h[1] * h[1] + 2 * h[0] * h[2] + ro2 * (w[1] * w[1] + 2 * w[0] * w[2] - 2);
  q.c[3] = 2 * h[1] * h[2] + ro2 * 2 * w[1] * w[2];
  q.c[4] = h[2] * h[2] + ro2 * (w[2] * w[2] - 1);
  std::array<double, 4> roots;
  const int count = sign_changes(q, 0, u_max, roots);
  int kept = 0;
  for (int k = 0; k < count; ++k)
    if (h[0] + roots[k] * (h[1] + roots[k] * h[2]) >= 0) out[kept++] = roots[k];
  return kept;
}

/// The hull's gap to the plane through a with unit normal `normal` before the turn, on the side the tool
/// is on (the larger of the two sides' gaps), and that side's normal.
double gap_before_turn(const TurnTouchShape& f, const Vec3& normal, const Vec3& a, Vec3& side) {
  const double plane = normal.dot(a);
  const Vec3 centre(-f.ro, 0, 0), axis(0, 1, 0);
  const double across = (normal - normal.dot(axis) * axis).norm();
  const double gap_plus = normal.dot(centre) - plane - f.ri - f.ro * across;
  const double gap_minus = plane - normal.dot(centre) - f.ri - f.ro * across;
  side = gap_plus >= gap_minus ? normal : Vec3(-normal);
  return std::max(gap_plus, gap_minus);
}

}  // namespace

FacetTurnContact facet_turn_contact(const Vec3& a_world, const Vec3& b_world, const Vec3& c_world,
                                    const TurnTouchShape& f) {
  using Kind = FacetTurnContact::Kind;
  const FacetTurnContact search{Kind::NoClosedForm, a_world};
  // A facet that reaches into the excluded ball (the first contact's facets) may have its lowest cost
  // on the ball's rim, which the caller adds; touches within the ball do not count.
  const Vec3 nearest = closest_on_triangle(f.excluded_centre, a_world, b_world, c_world);
  const bool reaches = !((nearest - f.excluded_centre).norm() > f.excluded_radius);
  const Vec3 a = to_local(f, a_world), b = to_local(f, b_world), c = to_local(f, c_world);
  const Vec3 excluded = to_local(f, f.excluded_centre);
  const auto in_ball = [&](const Vec3& s) { return (s - excluded).norm() <= f.excluded_radius; };
  Vec3 normal = (b - a).cross(c - a);
  const double area2 = normal.norm();
  if (!(area2 > 0) || !std::isfinite(area2)) return search;
  normal /= area2;
  // Before the turn the tool is clear of the mesh (the drop is exact on it): a facet whose plane the tool
  // touches there (on the side the tool is on) at a point inside it is a second contact at turn 0, which
  // the rays' round-off decides: searched. So is, conservatively, a facet whose plane cuts the tool with
  // the tool's deepest point beyond the plane over the facet; elsewhere a plane that cuts the tool leaves
  // the facet's inside clear of it (or the drop would have risen), and the roots below decide.
  {
    Vec3 n;
    if (gap_before_turn(f, normal, a, n) < kTouchedBeforeTurn) {
      Vec3 s0;
      if (!support_point(f, n, 1, 0, s0)) return search;  // touched along the bottom circle
      // (The first contact's own touch, within the ball, is not a second one.)
      const Vec3 on_plane = s0 - (n.dot(s0) - n.dot(a)) * n;
      if (inside(a, b, c, on_plane) && !in_ball(on_plane)) return search;
    }
  }
  const double u_max = std::tan(0.5 * f.max_turn);
  double best_u = std::numeric_limits<double>::infinity();
  Vec3 best_point = a;
  // Both sides of the plane: the tool may come onto the facet from either, having passed the plane
  // beyond the facet's edges.
  for (const double side : {1.0, -1.0}) {
    const Vec3 n = side * normal;
    const double plane = n.dot(a);
    std::array<double, 4> roots;
    const int count = plane_touches(f, n, plane, u_max, roots);
    for (int k = 0; k < count && roots[k] < best_u; ++k) {
      const double u = roots[k];
      const double d = 1 + u * u;
      const double cb = (1 - u * u) / d, sb = f.sense * 2 * u / d;
      Vec3 s;
      if (!support_point(f, n, cb, sb, s)) return search;
      s -= (n.dot(s) - plane) * n;  // onto the plane (round-off of the root)
      if (!inside(a, b, c, s) || in_ball(s)) continue;
      best_u = u;
      best_point = s;
      break;
    }
  }
  if (!(best_u < std::numeric_limits<double>::infinity())) return {Kind::NoInteriorMinimum, a_world, reaches};
  return {Kind::Inside, f.origin + best_point.x() * f.e + best_point.y() * f.t + best_point.z() * f.a, reaches};
}

RimLowest lowest_on_excluded_rim(const Vec3& a, const Vec3& b, const Vec3& c, const TurnTouchShape& f,
                                 const PointCost& cost, double tol_radians) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Vec3 normal = (b - a).cross(c - a).normalized();
  const double off_plane = normal.dot(f.excluded_centre - a);
  const double rest = f.excluded_radius * f.excluded_radius - off_plane * off_plane;
  if (!(rest > 0)) return {a, kInf};
  // Just outside the ball (the cost is +infinity strictly inside it).
  const double radius = std::sqrt(rest) * (1 + kRimOutside);
  const Vec3 centre = f.excluded_centre - off_plane * normal;
  const Vec3 u = normal.unitOrthogonal(), w = normal.cross(u);
  const auto point = [&](double angle) { return Vec3(centre + radius * (std::cos(angle) * u + std::sin(angle) * w)); };
  const auto on_rim = [&](double angle) {
    const Vec3 q = point(angle);
    return inside(a, b, c, q) ? cost(q) : kInf;
  };
  // Where the circle crosses the facet's edges: between consecutive crossings it is inside the facet or
  // outside it all along. However narrow the facet's angle at P, each arc inside is then scanned.
  // At least kArcScan angles an arc, and at least kRimScan over the whole circle.
  const auto arc_samples = [](double length) {
    return std::max(kArcScan, static_cast<int>(std::ceil(kRimScan * length / (2 * M_PI) - 1e-9)));
  };
  std::array<double, 7> cuts;
  int n = 0;
  const Vec3* corners[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 p = *corners[k] - centre, d = *corners[(k + 1) % 3] - *corners[k];
    const double qa = d.squaredNorm(), qb = 2 * d.dot(p), qc = p.squaredNorm() - radius * radius;
    const double disc = qb * qb - 4 * qa * qc;
    if (!(qa > 0) || !(disc >= 0)) continue;
    for (const double sign : {-1.0, 1.0}) {
      const double t = (-qb + sign * std::sqrt(disc)) / (2 * qa);
      if (!(t >= 0 && t <= 1)) continue;
      const Vec3 x = p + t * d;
      const double angle = std::atan2(x.dot(w), x.dot(u));
      cuts[n++] = angle < 0 ? angle + 2 * M_PI : angle;
    }
  }
  std::sort(cuts.begin(), cuts.begin() + n);
  if (n == 0) cuts[n++] = 0;  // all inside or all outside: one arc, the whole circle
  cuts[n] = cuts[0] + 2 * M_PI;
  double best_angle = 0, best = kInf, best_lo = 0, best_hi = 0;
  for (int k = 0; k < n; ++k) {
    const double lo = cuts[k], hi = cuts[k + 1], length = hi - lo;
    if (!(length > 0) || !inside(a, b, c, point(lo + 0.5 * length))) continue;  // the arc outside the facet
    for (int j = 0, count = arc_samples(length); j < count; ++j) {
      const double angle = lo + (j + 0.5) / count * length, v = on_rim(angle);
      if (v < best) best = v, best_angle = angle, best_lo = lo, best_hi = hi;
    }
  }
  if (!(best < kInf)) return {a, kInf};
  const double step = (best_hi - best_lo) / arc_samples(best_hi - best_lo);
  const auto [angle, value] = brent_minimum(on_rim, std::max(best_lo, best_angle - step), std::min(best_hi, best_angle + step),
                                            best_angle, best, tol_radians);
  return {point(angle), value};
}

}  // namespace vcrf
