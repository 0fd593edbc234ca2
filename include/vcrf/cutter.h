// The cutter as an immutable shape in its own frame. Position and orientation are arguments of each
// query, never state. Frame: origin at the centre of the major circle (the insert centres), z along
// the tool axis towards the spindle; rho is the distance from the axis.
#pragma once

#include <string>
#include <string_view>

namespace vcrf {

enum class CutterKind {
  /// Round-insert cutter: the solid swept by a disk of radius Ri whose centre runs round the major
  /// circle of radius Ro, inner half included: { (rho - Ro)^2 + z^2 <= Ri^2 }.
  Torus,
  /// Solid bull-nose end mill: the torus corner plus a flat bottom disk of radius Ro, i.e. the points
  /// within Ri of the disk { rho <= Ro, z = 0 } (a convex solid).
  Bullnose,
};

struct Cutter {
  CutterKind kind = CutterKind::Torus;
  double ro = 6.7;  ///< major radius Ro, mm (centre of the insert to the tool axis)
  double ri = 6.0;  ///< minor radius Ri, mm (the insert)

  /// @throw InputError with the reason when the tool cannot be planned with: non-finite or
  /// non-positive radii, a ball (Ro = 0) or a flat end mill (Ri = 0).
  void validate() const;
};

[[nodiscard]] std::string_view to_string(CutterKind kind);
/// @throw InputError for an unknown name ("torus" and "bullnose" are known).
[[nodiscard]] CutterKind cutter_kind_from_string(std::string_view name);

}  // namespace vcrf
