// The cutter's non-cutting solid: the body inside the ring of inserts, the body above them, the shank
// and the holder, as a stack of coaxial solid cylinders in the tool frame (docs/cutters.md, "The tool
// body"). Nothing of it cuts: any part point inside one of its cylinders is a collision.
//
// Heights are measured from the tip (the level of the lowest cutting points) along the tool axis
// towards the spindle; radii from the axis. A point X of the part at a pose (tip T, unit axis a) has
//   h = (X - T) . a,   rho = |(X - T) - h a|,
// and lies inside the cylinder (radius r, heights [z0, z1]) iff z0 < h < z1 and rho < r.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vcrf/cutter.h"

namespace vcrf {

/// One solid cylinder of the tool, coaxial with it.
struct ToolCylinder {
  std::string name;  ///< "body face", "body", "shank" or "holder": what a collision report names
  double radius_mm = 0;
  double from_mm = 0;  ///< lowest height above the tip
  double to_mm = 0;    ///< highest height above the tip (may be +infinity)
};

/// A cylinder given by the user: its diameter and its length along the axis, mm.
struct CylinderSection {
  double diameter_mm = 0;
  double length_mm = 0;
};

/// The tool's body, shank and holder. The defaults close the ring's open centre at the insert centres'
/// height and stand a body of radius Ro on it without end, which is safe whatever the real tool: any
/// real body, shank or holder at least as wide as the insert-centre circle contains it.
struct ToolBody {
  /// Height above the tip of the body's face inside the ring of inserts, 0 to Ri; unset: Ri (the
  /// insert centres' height, where the ring's open centre is narrowest, Ro - Ri).
  std::optional<double> body_face_mm;
  /// Length of the body of radius Ro above the insert centres; +infinity: without end (the default,
  /// and then neither shank nor holder may follow).
  double body_length_mm = std::numeric_limits<double>::infinity();
  std::optional<CylinderSection> shank;   ///< stands on the body's top
  std::optional<CylinderSection> holder;  ///< stands on the shank's top (or the body's, without a shank)

  /// @throw InputError naming the bad value: a body face outside [0, Ri] or not finite; a body length
  /// not positive; a shank or holder after a body without end; diameters or lengths not positive,
  /// not finite, or above 10 m.
  void validate(const Cutter& cutter) const;

  /// The stack, bottom up: the body face (radius Ro - Ri from the body face to Ri; left out when that
  /// is empty or the torus has no open centre, Ro <= Ri), the body (radius Ro, from Ri), then the shank
  /// and the holder if given. Validates first.
  [[nodiscard]] std::vector<ToolCylinder> cylinders(const Cutter& cutter) const;
};

/// The largest diameter or length accepted for a shank or holder, mm.
inline constexpr double kMaxToolSectionMm = 1e4;

/// "D,L" (diameter, length in mm) -> a section. @throw InputError naming `option` otherwise.
[[nodiscard]] CylinderSection parse_cylinder_section(std::string_view text, std::string_view option);
/// A length in mm, or "inf". @throw InputError naming `option` otherwise.
[[nodiscard]] double parse_length_or_inf(std::string_view text, std::string_view option);

}  // namespace vcrf
