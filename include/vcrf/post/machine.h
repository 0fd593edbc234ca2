// A 5-axis machine as the G-code post-processor sees it: its kinematic family, where its rotary axes
// lie, its limits, feeds and number format. Read from a JSON machine file (docs/post-processing.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "vcrf/geometry.h"

namespace vcrf {

/// The kinematic families the post knows (docs/post-processing.md derives each).
enum class KinematicFamily {
  /// Trunnion: an A table tilting about X carries a C table turning about Z; the spindle stays along Z.
  TableTableAC,
  /// Trunnion: a B table tilting about Y carries a C table turning about Z; the spindle stays along Z.
  TableTableBC,
  /// A B swivel head (about Y) carries the spindle; the part sits on a C rotary table (about Z).
  HeadTableBC,
};

[[nodiscard]] std::string_view to_string(KinematicFamily family);
/// @throw InputError for an unknown name ("table-table-ac", "table-table-bc", "head-table-bc").
[[nodiscard]] KinematicFamily kinematic_family_from_string(std::string_view name);
/// The G-code letter of the tilting axis: 'A' for table-table A/C, 'B' otherwise.
[[nodiscard]] char tilt_axis_letter(KinematicFamily family);

struct AxisRange {
  double min = 0;
  double max = 0;
  [[nodiscard]] bool contains(double v) const { return v >= min && v <= max; }
};

/// Travel of the five axes: mm for X, Y, Z, degrees for the tilt axis (A or B) and C.
struct AxisLimits {
  AxisRange x, y, z, tilt, c;
};

struct Machine {
  std::string name;
  KinematicFamily family = KinematicFamily::TableTableAC;
  /// Machine coordinates of the part (toolpath) origin with both rotaries at 0.
  Vec3 part_origin_mm{0, 0, 0};
  /// A point of the C axis, machine coordinates, rotaries at 0 (the axis is parallel to Z there).
  Vec3 c_axis_point_mm{0, 0, 0};
  /// Table-table only: a point of the tilting (A or B) axis, machine coordinates.
  Vec3 tilt_axis_point_mm{0, 0, 0};
  /// Head-table only: from the B pivot to the spindle gauge point, along the spindle.
  double head_pivot_length_mm = 0;
  /// From the spindle gauge point to the tool tip. X Y Z are written for the gauge point (no G43).
  double tool_length_mm = 0;
  AxisLimits limits;
  double cut_feed_mm_per_min = 0;
  /// The feed move into the first cut of a segment (from its approach row or from above): unset, the cut feed.
  std::optional<double> plunge_feed_mm_per_min;
  /// Retracts and approaches: G1 at this feed if set, G0 (the machine's rapid) otherwise.
  std::optional<double> rapid_feed_mm_per_min;
  std::optional<double> spindle_rpm;  ///< S word and M3 / M5 when set
  /// Machine Z of the gauge point for retracts between passes (clear of the part at any rotation).
  double safe_z_mm = 0;
  int linear_decimals = 4;   ///< digits after the point for X Y Z
  int angular_decimals = 4;  ///< digits after the point for A, B, C
};

/// Parses a machine file's text; `origin` names it in messages. Unknown keys, missing keys, numbers
/// that are not finite, empty ranges and impossible values are refused.
/// @throw InputError naming `origin` and the key.
[[nodiscard]] Machine machine_from_json(const std::string& text, const std::string& origin);

/// @throw InputError if the file cannot be read or is not a valid machine file.
[[nodiscard]] Machine read_machine(const std::filesystem::path& file);

}  // namespace vcrf
