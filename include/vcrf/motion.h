// The motion a machine runs: raster passes over the part's outline, clipped into cutting segments
// where the tool is on the part, joined by links (docs/motion.md). Passes -> cutting segments on the
// part -> (smoothed, refined positions) -> links; posts then turn the rows into machine blocks.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"
#include "vcrf/plan_execution.h"
#include "vcrf/planner.h"
#include "vcrf/tool_body.h"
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
  /// Along each segment: positions are added (footprint midpoints) until the axis turns at most this
  /// much between neighbours, and where a jump remains the tilt is blended down (docs/motion.md).
  double max_axis_step_deg = 2.5;
  /// Along each segment: positions are added until the straight motion between neighbours stays this
  /// close to the part (the chordal tolerance: verify's default tolerance).
  double chord_tolerance_mm = 1e-3;
  /// No step along a segment is halved below this.
  double min_forward_step_mm = 0.05;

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
  int added_for_axis = 0;       ///< positions added where the axis turned faster than the limit
  int added_for_chord = 0;      ///< positions added for the chordal tolerance
  int blended = 0;              ///< cut positions whose tilt was turned back for a smooth axis
  int second_contacts_given_up = 0;  ///< of those, positions planned with two contacts
  int splits = 0;               ///< segments cut in two where the motion could not be kept on the part
  int steps_material_left = 0;  ///< steps at the minimum step that still leave more than the tolerance
  double largest_axis_step_before_deg = 0;  ///< between planned stations, before refinement
  double largest_axis_step_deg = 0;         ///< between consecutive cuts of the toolpath written
  double largest_chord_gouge_mm = 0;        ///< deepest checked motion pose inside the part (planner's check)
  double clearance_z_mm = 0;    ///< the lowest point of the tool, body and holder included, while linking
  /// Stations (and positions added or re-tilted by the refinement) not cut because the tool's body,
  /// shank or holder would meet the part there (ContactStatus::BodyCollision).
  int body_collisions = 0;
  std::optional<Vec3> first_body_collision;  ///< the tip of the first of them
  /// Stations not cut because the planner's final interference check found the part inside the cutter
  /// and could not correct the pose (ContactStatus::Interference).
  int interferences = 0;
  std::optional<Vec3> first_interference;  ///< the tip of the first of them
};

/// Lays the passes over the part (its outline, within options.boundary), plans every station with
/// `planner` (on run.threads, identical output for any count), keeps the positions where the tool is
/// on the part (docs/motion.md, "On the part"), splits each pass into cutting segments there, refines
/// each segment (axis step, blending, chordal tolerance; segments in parallel, each deterministic),
/// and joins the segments with links (retract, rapid, approach).
/// @throw InputError for bad options, or when no pass crosses the part or no segment remains.
[[nodiscard]] Toolpath plan_motion(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                   const MotionOptions& options, const PlanExecution& run = {},
                                   MotionReport* report = nullptr);

/// The scallop-driven side step (docs/scallop.md): each next pass is placed as far from the one before
/// as the ridge between the two allows.
struct ScallopOptions {
  double target_mm = 0.01;             ///< the ridge between neighbouring passes stays at or below this
  double step_tolerance_mm = 0.1;      ///< the search for each side step stops within this of the largest
  double min_side_step_mm = 0.1;       ///< a target not held at this step is reported as not reachable
  double max_side_step_mm = 0;         ///< 0: the tool's width 2 (Ro + Ri)
  double section_spacing_mm = 2;       ///< the ridge is measured on cross sections this far apart along a pass
  double across_spacing_mm = 0.5;      ///< and sampled this finely across before its crests are bisected
  /// and each local maximum over the sections refined until sections this close (0: not refined)
  double refine_spacing_mm = 0.25;
  /// The ridge is judged at least this far inside the part's XY bounds, where `vcrf verify --simulate`
  /// judges the scallop (negative: Ro + Ri, as it does) ...
  double edge_margin_mm = -1;
  /// ... and this far from the pass ends (at most a quarter of the stretch both passes cover). 0: up to
  /// them (a pass ending inside that margin, its stations dropped at the part's edge, is judged where it ends).
  double end_margin_mm = 0;
  int max_passes = 2000;               ///< more than this is a target too small for the part, refused
  /// @throw InputError naming the first bad option.
  void validate() const;
};

/// What the scallop-driven planner reached.
struct ScallopReport {
  int passes = 0;                  ///< passes written
  int passes_tried = 0;            ///< passes planned while searching the side steps (written ones included)
  double cutting_length_mm = 0;    ///< the tip's path length over every cutting segment
  double ridge_max_mm = 0;         ///< the largest ridge between neighbouring passes (as measured by the search)
  double ridge_mean_mm = 0;        ///< the mean over every measured cross section
  /// false if some pair needed a step below min_side_step_mm and still exceeds it, or the last pass's own
  /// strip (between its contacts: no pass after it) leaves more than the target
  bool target_held = true;
  double last_strip_mm = 0;        ///< the ridge inside the last pass's own strip, when it exceeds the target
  std::vector<double> offsets_mm;  ///< each pass line's offset across the passes (along n)
  /// The largest ridge between pass k and k + 1. Over the target it is a lower bound: once a section
  /// exceeds the target nothing more is refined (the answer is known).
  std::vector<double> ridges_mm;
  int planner = 0;                 ///< with several planners: which one's plan this is (index)
};

/// As plan_motion(), but the passes are placed one by one: the first on the region's near edge, each
/// next one as far across as keeps the ridge with the one before at or below scallop.target_mm along the
/// whole pass (a bracketing search with false position on the side step, every trial pass planned,
/// clipped, refined exactly as plan_motion() does and its ridge measured from the two swept passes), the
/// last on the far edge. options.side_step_mm is not used.
/// @throw InputError for bad options, a target not held within max_passes, or no segment at all.
[[nodiscard]] Toolpath plan_motion_for_scallop(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                               const MotionOptions& options, const ScallopOptions& scallop,
                                               const PlanExecution& run = {}, MotionReport* report = nullptr,
                                               ScallopReport* scallop_report = nullptr);

/// What one planner's scallop-driven plan reached, among several (below).
struct ScallopCandidate {
  int passes = 0;
  double cutting_length_mm = 0;
  bool target_held = true;
  bool planned = true;  ///< false: this planner refused the part (InputError), another's plan was kept
};

/// As above, planned with each of several planners (e.g. one per orientation policy, docs/scallop.md
/// "The widest strip"), the plan kept is one that holds the target, then the one with the fewest passes,
/// then the shorter cutting length, then the planner given first; scallop_report->planner says which,
/// and `candidates` (if given) what each reached, in the planners' order. A planner that refuses the
/// part (InputError) is passed over.
/// @throw InputError for no planner, or the first planner's refusal when every one refuses.
[[nodiscard]] Toolpath plan_motion_for_scallop(const std::vector<const Planner*>& planners, const PartSurface& part,
                                               const Cutter& cutter, const MotionOptions& options,
                                               const ScallopOptions& scallop, const PlanExecution& run = {},
                                               MotionReport* report = nullptr, ScallopReport* scallop_report = nullptr,
                                               std::vector<ScallopCandidate>* candidates = nullptr);

/// Length of the tip's path over every cutting segment (consecutive cut rows of one pass), mm.
[[nodiscard]] double cutting_length_mm(const Toolpath& path);

/// The lowest point of the tool solid at a pose (both cutter kinds): the insert-centre circle's lowest
/// point, Ro sin(tilt) below its centre, less Ri.
[[nodiscard]] double lowest_tool_z(const Cutter& cutter, const Vec3& tip, const Vec3& axis);

/// The lowest point of the tool solid and of its body, shank and holder at a pose: for each cylinder
/// (radius r from height z0) the lowest point of its bottom rim, tip_z + z0 cos(tilt) - r sin(tilt).
[[nodiscard]] double lowest_assembly_z(const Cutter& cutter, const std::vector<ToolCylinder>& body,
                                       const Vec3& tip, const Vec3& axis);

}  // namespace vcrf
