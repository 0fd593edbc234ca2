// The motion a machine runs: raster passes over the part's outline, clipped into cutting segments
// where the tool is on the part, joined by links (docs/motion.md). Passes -> cutting segments on the
// part -> (smoothed, refined positions) -> links; posts then turn the rows into machine blocks.
#pragma once

#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"
#include "vcrf/plan_execution.h"
#include "vcrf/planner.h"
#include "vcrf/toolpath.h"

namespace vcrf {

struct MotionOptions {
  /// Direction the passes run in, degrees from +x in the XY plane (90: along +y, the paper's).
  double raster_angle_deg = 90;
  double side_step_mm = 18;     ///< between passes
  double forward_step_mm = 2;   ///< between positions along a pass (refinement may add positions)
  bool zigzag = false;          ///< reverse every other pass
  /// A polygon in XY (at least 3 vertices, even-odd rule) the cut is kept inside, on top of the part's
  /// own outline; empty: the outline alone.
  std::vector<Vec2> boundary;
  /// How far the tool axis may run beyond the outline, measured along the pass (mm). 0: the axis stops
  /// at the edge (the tool hangs over it by up to its radius); negative: stops that far inside.
  double overhang_mm = 0;
  /// Links: the whole tool this far above the part's top while it moves between segments.
  double clearance_mm = 5;
  /// Links: the feed move into a segment starts this far above its first cut.
  double approach_mm = 2;

  /// @throw InputError naming the first bad option.
  void validate() const;
};

/// What the motion layer did, for the summary and the JSON.
struct MotionReport {
  int passes = 0;               ///< raster lines that cross the part
  int stations = 0;             ///< footprint points planned on them
  int segments = 0;             ///< cutting segments written
  int cut_positions = 0;        ///< cut rows written
  int links = 0;                ///< links between segments (each retract, rapid, approach)
  int off_part = 0;             ///< stations whose tool touched nothing
  int edge_contacts = 0;        ///< stations whose contact lay on the part's edge (the tool would roll over it)
  int short_segments = 0;       ///< runs of fewer than two positions on the part, not cut
  double clearance_z_mm = 0;    ///< the lowest tool point while linking
};

/// Lays the passes over the part (its outline, within options.boundary), plans every station with
/// `planner` (on run.threads, identical output for any count), keeps the positions where the tool is
/// on the part (docs/motion.md, "On the part"), splits each pass into cutting segments there, and
/// joins the segments with links (retract, rapid, approach).
/// @throw InputError for bad options, or when no pass crosses the part or no segment remains.
[[nodiscard]] Toolpath plan_motion(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                   const MotionOptions& options, const PlanExecution& run = {},
                                   MotionReport* report = nullptr);

/// The lowest point of the tool solid at a pose (both cutter kinds): the insert-centre circle's lowest
/// point, Ro sin(tilt) below its centre, less Ri.
[[nodiscard]] double lowest_tool_z(const Cutter& cutter, const Vec3& tip, const Vec3& axis);

}  // namespace vcrf
