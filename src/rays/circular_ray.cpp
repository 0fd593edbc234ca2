#include "rays/circular_ray.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "rays/ray_atan2.h"

namespace vcrf {
namespace {

/// A point deeper than this inside the solid is already in contact (turn 0). Shallower ones, such as the
/// first contact's neighbours, which round-off of the exact drop leaves a few 1e-13 mm inside, are
/// fired like any other point: their angles tend to the finite limit set by the curvature at P.
constexpr double kInsideTolerance = 1e-9;

/// An angle in [-pi, pi] (what atan2 returns) as the turn in [0, 2 pi) that reaches it.
double wrap_two_pi(double a) { return a < 0 ? a + 2 * std::numbers::pi : a; }

/// Depth of the point inside the cutter solid, from the distance to its core (the major circle for a
/// torus, the major disk for a bull-nose). Positive inside.
double depth_inside(const Cutter& c, const PivotPoint& p) {
  const double rho = std::sqrt((p.x + c.ro) * (p.x + c.ro) + p.s * p.s);  // distance from the tool axis
  const double radial = c.kind == CutterKind::Bullnose ? std::max(rho - c.ro, 0.0) : rho - c.ro;
  return c.ri - std::sqrt(radial * radial + p.y * p.y);
}

/// A pseudo-angle of the vector (x, y): increases with its angle over [0, 2 pi), from 0 to 4, without
/// trigonometry (the "diamond angle"). Equal angles give equal values.
double diamond_angle(double x, double y) {
  if (y >= 0) return x >= 0 ? (x + y > 0 ? y / (x + y) : 0) : 1 - x / (y - x);
  return x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y);
}

}  // namespace

int circle_tool_intersections(const Cutter& c, const PivotPoint& p, std::array<Vec2, 6>& out) {
  const double r2 = p.x * p.x + p.y * p.y;
  const double s2 = p.s * p.s;
  const double b = r2 + s2 - c.ri * c.ri;
  int n = 0;
  if (b > 0) {
    const double xt = c.ro * (s2 / b - 1) - b / (4 * c.ro);
    const double rest = r2 - xt * xt;
    const double rho = c.ro * s2 / b + b / (4 * c.ro);  // distance of the hit from the tool axis
    const bool on_boundary = c.kind == CutterKind::Torus || rho >= c.ro;
    if (rest >= 0 && on_boundary) {
      const double yt = std::sqrt(rest);
      out[n++] = Vec2(xt, -yt);
      if (yt > 0) out[n++] = Vec2(xt, yt);
    }
  }
  if (c.kind == CutterKind::Bullnose && r2 >= c.ri * c.ri) {
    // Flat faces y = -Ri (bottom) and y = +Ri (top) of the disk rho <= Ro: x = +- sqrt(R^2 - Ri^2).
    const double xf = std::sqrt(r2 - c.ri * c.ri);
    const int roots = xf > 0 ? 2 : 1;
    for (int k = 0; k < roots; ++k) {
      const double x = k == 0 ? xf : -xf;
      if ((x + c.ro) * (x + c.ro) + s2 > c.ro * c.ro) continue;  // outside the disk rho <= Ro
      out[n++] = Vec2(x, -c.ri);
      out[n++] = Vec2(x, c.ri);
    }
  }
  return n;
}

CircularRayHit fire_circular_ray(const Cutter& c, const PivotPoint& p) {
  if (depth_inside(c, p) > kInsideTolerance) return {0.0, 0.0};
  std::array<Vec2, 6> hits;
  const int n = circle_tool_intersections(c, p, hits);
  constexpr double inf = std::numeric_limits<double>::infinity();
  CircularRayHit out{inf, inf};
  for (int k = 0; k < n; ++k) {
    // The tool turning by +beta carries the point, in the tool's frame, from its angle phi to
    // phi - beta: beta is the angle from the hit to the point, atan2(hit x point, hit . point).
    const Vec2& h = hits[k];
    const double from_hit = ray_atan2(h.x() * p.y - h.y() * p.x, h.x() * p.x + h.y() * p.y);
    out.positive = std::min(out.positive, wrap_two_pi(from_hit));
    out.negative = std::min(out.negative, wrap_two_pi(-from_hit));
  }
  return out;
}

double fire_circular_ray(const Cutter& c, const PivotPoint& p, int sense) {
  if (depth_inside(c, p) > kInsideTolerance) return 0.0;
  std::array<Vec2, 6> hits;
  const int n = circle_tool_intersections(c, p, hits);
  if (n == 0) return std::numeric_limits<double>::infinity();
  // As in the two-sense ray, the turn from a hit is the angle of (hit . point, sense * hit x point);
  // the hit with the smallest such angle is picked by pseudo-angle, and only its angle is computed.
  double best_pseudo = std::numeric_limits<double>::infinity(), best_dot = 0, best_cross = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2& h = hits[k];
    const double cross = sense * (h.x() * p.y - h.y() * p.x), dot = h.x() * p.x + h.y() * p.y;
    const double pseudo = diamond_angle(dot, cross);
    if (pseudo < best_pseudo) best_pseudo = pseudo, best_dot = dot, best_cross = cross;
  }
  return wrap_two_pi(ray_atan2(best_cross, best_dot));
}

}  // namespace vcrf
