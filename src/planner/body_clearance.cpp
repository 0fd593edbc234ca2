#include "planner/body_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {

double body_reach_xy(const std::vector<ToolCylinder>& stack, const Vec3& tip, const Vec3& axis, double top_z) {
  const double cos_t = axis.z();
  if (!(cos_t > 0)) return std::numeric_limits<double>::infinity();
  const double sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
  double reach = -1;
  for (const ToolCylinder& c : stack) {
    const double h_top = std::min(c.to_mm, (top_z - tip.z() + c.radius_mm * sin_t) / cos_t);
    if (h_top > c.from_mm) reach = std::max(reach, h_top * sin_t + c.radius_mm);
  }
  return reach;
}

std::optional<BodyIntrusion> deepest_body_intrusion(const std::vector<ToolCylinder>& stack, const Vec3& tip,
                                                    const Vec3& axis, const SampleSet& samples,
                                                    const ShadowIndex& index, double top_z, double tolerance_mm,
                                                    std::vector<int>& ids) {
  const double reach = body_reach_xy(stack, tip, axis, top_z);
  if (reach < 0) return std::nullopt;
  if (std::isinf(reach)) {
    ids.resize(samples.size());
    for (int k = 0; k < samples.size(); ++k) ids[k] = k;
  } else {
    index.samples_within(tip.head<2>(), reach, ids);
  }
  std::optional<BodyIntrusion> deepest;
  for (const int id : ids) {
    const Vec3 d = samples.points[id] - tip;
    const double h = d.dot(axis);
    const double rho = (d - h * axis).norm();
    for (int c = 0; c < static_cast<int>(stack.size()); ++c) {
      const ToolCylinder& cyl = stack[c];
      const double depth = std::min({cyl.radius_mm - rho, h - cyl.from_mm, cyl.to_mm - h});
      if (depth > tolerance_mm && (!deepest || depth > deepest->depth_mm))
        deepest = BodyIntrusion{c, samples.points[id], depth};
    }
  }
  return deepest;
}

}  // namespace vcrf
