// Basic geometric value types shared by every part of vcrf.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vcrf {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Axis-aligned box in space, used for surface extents.
struct Box3 {
  Vec3 min{Vec3::Constant(std::numeric_limits<double>::infinity())};
  Vec3 max{Vec3::Constant(-std::numeric_limits<double>::infinity())};
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  [[nodiscard]] bool empty() const { return !(min.x() <= max.x()); }
};

}  // namespace vcrf
