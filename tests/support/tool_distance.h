// The closed-form distance of a point to the cutter's surface at a pose, the tests' own (the verifier has
// its own in src/verify/penetration.cpp): in the tool frame, origin O = tip + Ri axis at the insert
// centres, h = (X - O) . axis, rho = |(X - O) - h axis|; the solid is the points within Ri of the
// major circle (torus: {rho = Ro, h = 0}) or of the major disk (bull-nose: {rho <= Ro, h = 0}), so the
// signed distance to its surface is the distance to that core set less Ri (negative inside). For a
// torus with Ri > Ro the nearest point of the circle is still the one in X's half-plane: the formula
// holds for the spindle torus too.
#pragma once

#include <algorithm>
#include <cmath>

#include "vcrf/cutter.h"
#include "vcrf/toolpath.h"

namespace vcrf::test {

inline double signed_distance_to_tool(const Cutter& c, const ToolPosition& pose, const Vec3& x) {
  const Vec3 d = x - (pose.tip + c.ri * pose.axis);
  const double h = d.dot(pose.axis);
  const double rho = (d - h * pose.axis).norm();
  const double radial = c.kind == CutterKind::Bullnose ? std::max(rho - c.ro, 0.0) : rho - c.ro;
  return std::hypot(radial, h) - c.ri;
}

}  // namespace vcrf::test
