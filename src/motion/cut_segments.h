// Which planned positions are cut, and the cutting segments they form (docs/motion.md, "On the part").
#pragma once

#include <optional>
#include <vector>

#include "motion/part_region.h"
#include "motion/raster_layout.h"
#include "vcrf/toolpath.h"

namespace vcrf {

/// Why a planned station is not cut.
enum class StationVerdict {
  OnPart,       ///< cut
  OffPart,      ///< the tool touches nothing
  EdgeContact,  ///< a contact lies on the region's edge: the tool would roll over it
  BodyCollision,  ///< the tool's body, shank or holder would meet the part (ContactStatus::BodyCollision)
  Interference,   ///< the planner's final check found the part inside the cutter (ContactStatus::Interference)
};

/// A contact this close to the region's edge (mm) counts as on it: the planner puts contacts on a
/// patch's boundary exactly, and a tool touching there leans on the edge, not on the surface.
inline constexpr double kEdgeProbeMm = 1e-4;

/// The rule "on the part": the position touches the part, its contacts P (and Q) are not on the
/// part's edge, and the tool's body is clear of the part.
[[nodiscard]] StationVerdict judge_station(const ToolPosition& position, const PartRegion& region);

struct SegmentCounts {
  int off_part = 0, edge_contacts = 0, short_segments = 0, body_collisions = 0;
  std::optional<Vec3> first_body_collision;  ///< tip of the first station refused for its body
  int interferences = 0;                     ///< stations refused by the planner's final check
  std::optional<Vec3> first_interference;    ///< tip of the first of them
};

/// Runs of consecutive stations of one pass and one stretch that are on the part, each of at least two
/// positions (a single position cuts nothing but a dimple); `positions[k]` was planned at
/// `layout.stations[k]`.
[[nodiscard]] std::vector<std::vector<ToolPosition>> cutting_segments(const RasterLayout& layout,
                                                                      const std::vector<ToolPosition>& positions,
                                                                      const PartRegion& region, SegmentCounts& counts);

}  // namespace vcrf
