// One face of a part: a smooth map S(u, v) over a parameter rectangle. Bézier and NURBS patches are
// faces; a STEP face is a NURBS face with trimming loops (vcrf/part.h).
#pragma once

#include <optional>
#include <string_view>

#include "vcrf/geometry.h"

namespace vcrf {

/// Value and first and second derivatives of a parametrisation S(u, v) at one parameter.
struct SurfaceJet {
  Vec3 p, su, sv, suu, suv, svv;
};

/// The contract every parametric surface kind meets. Evaluation is exact (to rounding) and
/// thread-safe (const, no shared scratch); implementations must not allocate per evaluation.
class Face {
 public:
  virtual ~Face() = default;

  /// The parameter rectangle [lo, hi] (u along x, v along y).
  [[nodiscard]] virtual Vec2 param_lo() const = 0;
  [[nodiscard]] virtual Vec2 param_hi() const = 0;

  [[nodiscard]] virtual Vec3 point(const Vec2& uv) const = 0;
  [[nodiscard]] virtual SurfaceJet jet(const Vec2& uv) const = 0;

  /// Upper bounds of |S_u| and |S_v| over the whole rectangle, mm per unit of parameter (proved, not
  /// sampled: sample grids derive their guaranteed spacing from them).
  [[nodiscard]] virtual Vec2 speed_bound() const = 0;

  /// Upper bounds of the length of any iso-curve along u (v fixed) and along v, mm: the density of
  /// the planner's sample grid. By default from speed_bound() over the rectangle; kinds with a control
  /// net bound it by its polygons.
  [[nodiscard]] virtual Vec2 iso_length_bound() const {
    return speed_bound().cwiseProduct(param_hi() - param_lo());
  }

  /// Upper bounds of |S_uu|, |S_uv| and |S_vv| over the whole rectangle (proved, not sampled), mm per
  /// unit of parameter squared; none where the kind has no such bound. The verifier's exhaustive search
  /// bounds the depth over a cell to second order with them (docs/verifier.md, "Exhaustive search"),
  /// else to first order with speed_bound() alone.
  [[nodiscard]] virtual std::optional<Vec3> second_derivative_bound() const { return std::nullopt; }

  /// True if S_u or S_v may jump on a parameter line strictly inside the rectangle [lo, hi] (a crease:
  /// a NURBS knot of multiplicity the degree whose two sides' derivatives differ). The second-order
  /// bound needs continuous first derivatives: second_derivative_bound() holds on every rectangle
  /// without a crease, and says nothing across one.
  [[nodiscard]] virtual bool creased_within(const Vec2& lo, const Vec2& hi) const {
    (void)lo, (void)hi;
    return false;
  }

  /// A box that contains the whole face (the control net's box, by the convex hull property).
  [[nodiscard]] virtual Box3 hull_box() const = 0;

  /// "bezier", "nurbs", ...: for reports and messages only, never for dispatch.
  [[nodiscard]] virtual std::string_view kind() const = 0;
};

/// Unit normal S_u x S_v of a jet turned so that its z component is not negative (the side the tool
/// comes from); none where the parametrisation is singular.
[[nodiscard]] inline bool upward_normal(const SurfaceJet& j, Vec3& normal) {
  Vec3 n = j.su.cross(j.sv);
  const double len = n.norm();
  if (!(len > 0)) return false;
  n /= len;
  normal = n.z() < 0 ? Vec3(-n) : n;
  return true;
}

}  // namespace vcrf
