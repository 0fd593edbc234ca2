// The steps of plan_motion (docs/motion.md) that the scallop-driven planner re-uses pass by pass:
// stations planned -> cutting segments on the part -> refined segments; then segments -> links.
#pragma once

#include <vector>

#include "motion/cut_segments.h"
#include "motion/part_region.h"
#include "motion/raster_layout.h"
#include "motion/segment_refinement.h"
#include "vcrf/motion.h"
#include "vcrf/planner.h"

namespace vcrf {

/// Refined cutting segments of some passes, and what it took.
struct RefinedPasses {
  std::vector<std::vector<ToolPosition>> segments;  ///< in layout order, each of at least two cuts
  SegmentCounts counts;
  SegmentRefinementReport refinement;
  int passes = 0, stations = 0;
  /// Appends `other` (its passes after these).
  void append(RefinedPasses&& other);
};

/// Plans every station of `layout` with `planner` (on run.threads), keeps the ones on the part, splits
/// them into cutting segments and refines each (axis step, blending, chordal tolerance). Segments of
/// fewer than two cuts are counted, not kept. Identical output for any thread count.
[[nodiscard]] RefinedPasses refine_passes(const Planner& planner, const PartRegion& region, const RasterLayout& layout,
                                          const MotionOptions& options, const PlanExecution& run);

/// Joins the segments with links (retract, rapid, approach) and fills `report`.
/// @throw InputError when no segment remains.
[[nodiscard]] Toolpath link_passes(const RefinedPasses& passes, const PartSurface& part, const Cutter& cutter,
                                   const std::vector<ToolCylinder>& body, const MotionOptions& options,
                                   MotionReport* report);

}  // namespace vcrf
