// VCRF positioning: for each footprint point, vertical rays give the drop and the first contact P,
// circular rays about the pseudo-insert axis through P give the tilt and the second contact Q.
// Method and conventions: docs/method.md.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/footprint.h"
#include "vcrf/orientation_policy.h"
#include "vcrf/part_surface.h"
#include "vcrf/plan_execution.h"
#include "vcrf/tool_body.h"
#include "vcrf/toolpath.h"

namespace vcrf {

struct AxialTouchScratch;  // src/planner/axial_clearance.h

/// Memory Planner::axial_gap reuses from one call to the next (one value per sample of the surface):
/// one per thread, for callers that measure many gaps (the chord check of segment refinement).
class AxialGapScratch {
 public:
  AxialGapScratch();
  ~AxialGapScratch();
  AxialGapScratch(AxialGapScratch&&) noexcept;
  AxialGapScratch& operator=(AxialGapScratch&&) noexcept;

 private:
  friend class Planner;
  std::unique_ptr<AxialTouchScratch> touch_;
};

/// Which sense of rotation about the pseudo-insert axis to use when both find a contact.
enum class TiltSense {
  Smaller,   ///< the one reaching two contacts, then the smaller |beta| (default)
  Positive,  ///< only beta > 0: lowers the side of the tool opposite P
  Negative,  ///< only beta < 0
};

/// How the samples the rays are fired from are chosen.
enum class PlanStrategy {
  /// Coarse samples select a few candidates, refined on the exact surface until they converge
  /// (docs/method.md, "Search strategy"). The default.
  Refined,
  /// The paper's own scheme, kept as the baseline the bench measures against: every point of a fixed
  /// parameter grid over the tool's shadow fires its ray, the best one wins, nothing is refined.
  FullGrid,
};

struct PlanOptions {
  double drop_tolerance_mm = 1e-4;   ///< accuracy asked of the tip height
  double tilt_tolerance_deg = 1e-3;  ///< accuracy asked of the tilt
  double max_tilt_deg = 60;          ///< circular rays that need a larger turn are not contacts
  TiltSense sense = TiltSense::Smaller;
  double lift_clearance_mm = 10;     ///< lift positions hold the tip this far above the dropped height
  int starts_per_search = 6;         ///< lowest discrete local minima of the samples refined in each search
  PlanStrategy strategy = PlanStrategy::Refined;
  /// FullGrid only: spacing of its grid on the surface, mm; 0 picks the spacing whose drop error stays
  /// within drop_tolerance_mm (docs/method.md, "The full-grid baseline").
  double full_grid_spacing_mm = 0;
  /// The tool's body, shank and holder: a cut pose that would put a sample of the part deeper than
  /// drop_tolerance_mm inside one of them gets status BodyCollision (docs/cutters.md, "The tool body").
  ToolBody body;
  /// The first contact only: the tool dropped vertically onto the part and left vertical, no tilt
  /// searched at all (status SingleContact, or FlatContact on a bull-nose's flat bottom). What a 3-axis
  /// drop cutter computes, for comparisons with one on the same part (docs/performance.md, "Drop only").
  bool drop_only = false;
  /// Positions of one pass are planned in order, each search starting first from the previous
  /// position's contacts (P, and Q in each sense); the other starts are searched only where their
  /// samples leave room for a better contact than those (docs/method.md, "Warm starts along a pass").
  /// Off: every position from its samples alone (the cold start; the same answers to within the
  /// tolerances).
  bool warm_starts = true;
  /// The final interference check of every chosen cut pose (docs/method.md, "Final interference
  /// check"): the part found inside the tool deeper than drop_tolerance_mm is corrected (re-dropped,
  /// or turned back to a lower tilt), else the position gets status Interference. Off only to measure
  /// what it costs and what it catches.
  bool check_poses = true;
  /// The plane the tool tilts in (docs/scallop.md, "Orientation policies"); Paper: the vertical drop and
  /// the vertical plane through P. The other policies roll in the positive sense whatever `sense` says.
  OrientationOptions orientation;
};

/// One cut position and how it was reached.
struct PositionReport {
  ToolPosition position;
  int drop_samples = 0;          ///< samples that fired vertical rays
  int circular_samples = 0;      ///< samples that fired circular rays (once for both senses)
  /// Every other ray fired: the searches' evaluations, the polar grid about P, the polishing on a
  /// mesh's elements, the final touch on an exact surface.
  int evaluations = 0;
  double limit_positive_deg = 0; ///< tilt limit set by P itself, each sense (inf if none)
  double limit_negative_deg = 0;
  double curvature_limit_positive_deg = 0;  ///< the part of it from the curvature at P (inf if not smooth there)
  double curvature_limit_negative_deg = 0;
  int check_refined = 0;         ///< local maxima the final interference check refined
  /// What the final check corrected: 0 nothing; else how many corrections it took (a re-drop, a lower
  /// tilt, a lift along the axis onto the exact surface).
  int corrections = 0;
};

/// Builds the shadow index once, then answers many positions from it.
class Planner {
 public:
  /// @throw InputError if the cutter or options (the tool body included) are invalid.
  Planner(const PartSurface& surface, const Cutter& cutter, const PlanOptions& options = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// The tool's body, shank and holder it checks every cut pose against, bottom up.
  [[nodiscard]] const std::vector<ToolCylinder>& tool_body() const;

  /// Plans one position at footprint point `xy`.
  [[nodiscard]] PositionReport plan_position(const Vec2& xy, PositionKind kind = PositionKind::Cut) const;

  /// Plans every footprint point: the points of one pass (a run of consecutive points with the same
  /// pass number) in their order, one pass after another or several at once, on any number of threads
  /// with the same result. @throw InputError if the footprint is empty or entirely off the surface.
  [[nodiscard]] Toolpath plan(const std::vector<FootprintPoint>& footprint, const PlanExecution& run = {}) const;

  /// As plan(), with how each position was reached (the bench counts samples and evaluations).
  [[nodiscard]] std::vector<PositionReport> plan_reports(const std::vector<FootprintPoint>& footprint,
                                                         const PlanExecution& run = {}) const;

  /// The cut position `pos` (planned by this planner) turned back about its own pseudo-insert axis, the
  /// line through O1 along a of the frame its drop built (footprint, drop_z + Ri, p1), to the tilt
  /// `tilt_deg`: 0 (vertical, as dropped) up to pos.tilt_deg, of the same sign. Gouge-free by the method
  /// (docs/motion.md, "Smooth orientation and the chordal tolerance"): no surface point meets the tool
  /// turning from the drop before the planned tilt. A reduced tilt gives status Blended and no p2; an
  /// unchanged one gives `pos` back. Where the planner stands in for an exact surface (a mesh's smooth
  /// model), the turned pose is touched to that exactly as plan() does. Thread-safe.
  /// @throw InputError if `pos` is not a tilted-or-vertical cut with a first contact, or `tilt_deg` is
  /// not between 0 and pos.tilt_deg.
  [[nodiscard]] ToolPosition retilted(const ToolPosition& pos, double tilt_deg) const;

  /// How far ANY pose (tip, unit axis) can move along its own axis, towards the part, before it touches
  /// the exact surface (the clearance surface if the planner's surface names one, else its own): > 0
  /// clear by that much, < 0 inside the part by that much (mm). The closed form of the vertical drop
  /// in the tool's frame (src/planner/axial_clearance.h), refined on the surface. None when no part of
  /// the surface lies within reach of the tool moving along its axis. Thread-safe (scratch per call, or
  /// the caller's: the overload with an AxialGapScratch allocates nothing once the scratch has grown).
  /// The refinement ends once its last moves together gained less than `settle_mm`: where tool and
  /// surface nearly conform the touch is flat along a curve and a search down to the default crawls
  /// along it for 10^5-10^6 rays; a caller judging against a tolerance asks for a fraction of it (the
  /// touch found is then lower, so the gap reads high, by at most about ten times `settle_mm`, measured
  /// on the paper's surfaces). The default is the drop's settle (kAxialTouchSettle, axial_clearance.h).
  /// @throw InputError if the tip or axis is not finite or the axis not of unit length.
  [[nodiscard]] std::optional<double> axial_gap(const ToolPosition& pose, double settle_mm = 1e-13) const;
  [[nodiscard]] std::optional<double> axial_gap(const ToolPosition& pose, double settle_mm, AxialGapScratch& scratch) const;

 private:
  struct Impl;
  struct Workspace;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vcrf
