#include "verify/penetration.h"

#include <algorithm>
#include <cmath>

namespace vcrf::verify {

double distance_to_cutter_core(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x) {
  const Vec3 d = x - centre;
  const double h = d.dot(axis);
  const double rho = (d - h * axis).norm();  // the radial part directly: no cancellation in |d|^2 - h^2
  double radial_gap = rho - cutter.ro;       // torus: signed gap to the circle in the plane h = 0
  if (cutter.kind == CutterKind::Bullnose) radial_gap = std::max(radial_gap, 0.0);  // inside the disk
  return std::sqrt(radial_gap * radial_gap + h * h);
}

double penetration_depth(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x) {
  return cutter.ri - distance_to_cutter_core(cutter, centre, axis, x);
}

double distance_to_tool_surface(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& x) {
  return std::abs(distance_to_cutter_core(cutter, centre, axis, x) - cutter.ri);
}

}  // namespace vcrf::verify
