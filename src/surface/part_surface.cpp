#include "vcrf/part_surface.h"

namespace vcrf {
namespace {

constexpr double kOnEdge = 1e-12;  // parameter distance that counts as on the domain's edge

}  // namespace

bool PartSurface::on_edge(int face, const Vec2& param) const {
  const ParamDomain d = domain(face);
  return ((param - d.lo).array() < kOnEdge).any() || ((d.hi - param).array() < kOnEdge).any();
}

double LocalShape::second_form(const Vec3& w1, const Vec3& w2, const Vec3& up) const {
  // Tangent vector w = S_u du + S_v dv: solve the 2x2 normal equations of the first fundamental form.
  const double e = su.dot(su), f = su.dot(sv), g = sv.dot(sv);
  const double det = e * g - f * f;
  auto coords = [&](const Vec3& w) {
    const double a = su.dot(w), b = sv.dot(w);
    return Vec2((g * a - f * b) / det, (e * b - f * a) / det);
  };
  const Vec2 c1 = coords(w1), c2 = coords(w2);
  const Vec3 n = normal.dot(up) < 0 ? Vec3(-normal) : normal;
  return n.dot(suu) * c1.x() * c2.x() + n.dot(suv) * (c1.x() * c2.y() + c1.y() * c2.x()) + n.dot(svv) * c1.y() * c2.y();
}

}  // namespace vcrf
