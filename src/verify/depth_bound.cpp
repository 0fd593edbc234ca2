#include "verify/depth_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf::verify {

CorePoint core_point(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x) {
  const Vec3 d = x - centre;
  const double h = d.dot(axis);
  const Vec3 radial = d - h * axis;
  CorePoint out;
  out.rho = radial.norm();
  double gap = out.rho - cutter.ro;
  if (cutter.kind == CutterKind::Bullnose) gap = std::max(gap, 0.0);
  out.distance = std::sqrt(gap * gap + h * h);
  out.depth = cutter.ri - out.distance;
  if (out.distance > 0) {
    // x minus its nearest core point: the radial gap along the radial direction, h along the axis.
    const Vec3 e = out.rho > 0 ? Vec3(radial / out.rho) : Vec3::Zero();
    out.gradient = (gap * e + h * axis) / out.distance;
  }
  return out;
}

namespace {

/// A bound of |Hess D| over the ball of radius `radius` about a point with core geometry `at_c`
/// (depth_bound.h); +infinity where the ball reaches the core or, for a torus, the axis.
double hessian_bound(const Cutter& cutter, const CorePoint& at_c, double radius) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double d_min = at_c.distance - radius;
  if (!(d_min > 0)) return kInf;
  double hess = 1 / d_min;
  if (cutter.kind == CutterKind::Torus) {
    const double rho_min = at_c.rho - radius;
    if (!(rho_min > 0)) return kInf;
    hess = std::max(hess, 1 / rho_min);
  }
  return hess;
}

}  // namespace

double second_order_bound(const Cutter& cutter, const CorePoint& at_c, const SurfaceJet& jet, const Vec2& reach_uv,
                          const FaceBounds& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!b.second) return kInf;
  const double L = b.speed.x() * reach_uv.x() + b.speed.y() * reach_uv.y();
  const double hess = hessian_bound(cutter, at_c, L);
  if (!std::isfinite(hess)) return kInf;
  const double gu = std::abs(at_c.gradient.dot(jet.su)), gv = std::abs(at_c.gradient.dot(jet.sv));
  const double au = reach_uv.x(), av = reach_uv.y();
  const Vec3& s2 = *b.second;
  const double curvature = hess * L * L + s2.x() * au * au + 2 * s2.y() * au * av + s2.z() * av * av;
  return at_c.depth + gu * au + gv * av + 0.5 * curvature;
}

double second_order_bound_over_triangle(const Cutter& cutter, const CorePoint& at_c, const Vec3& c,
                                        const Vec3 (&corners)[3]) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double radius = 0, linear = -kInf;
  for (const Vec3& v : corners) {
    radius = std::max(radius, (v - c).norm());
    linear = std::max(linear, -at_c.gradient.dot(v - c));  // depth = Ri - D: its gradient is -grad D
  }
  const double hess = hessian_bound(cutter, at_c, radius);
  if (!std::isfinite(hess)) return kInf;
  return at_c.depth + linear + 0.5 * hess * radius * radius;
}

}  // namespace vcrf::verify
