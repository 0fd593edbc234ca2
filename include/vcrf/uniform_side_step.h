// The largest uniform side step whose every neighbouring ridge holds a scallop target: baseline (b) of
// `vcrf baselines` (docs/scallop.md, "Baselines"), measured with the scallop search's own ridge.
#pragma once

#include <vector>

#include "vcrf/motion.h"

namespace vcrf {

/// One uniform step tried by the search.
struct UniformStepTrial {
  double step_mm = 0;
  bool held = false;
  double ridge_mm = 0;  ///< the largest ridge measured (up to the first pair that failed)
};

/// What the search found.
struct UniformStepReport {
  bool held = false;             ///< some step of at least scallop.min_side_step_mm holds the target
  double step_mm = 0;            ///< the largest step found that holds (0 if none)
  double failing_step_mm = 0;    ///< the smallest step tried above it that fails (+inf: the largest allowed holds)
  int passes = 0;                ///< of the toolpath at step_mm
  double cutting_length_mm = 0;  ///< of the toolpath at step_mm
  double ridge_max_mm = 0;       ///< its largest ridge between neighbouring passes
  double ridge_mean_mm = 0;      ///< the mean over its measured cross sections
  /// The last pass's own strip (no pass after it), where it exceeds the target: no step changes it, so
  /// it is reported and not counted against the step (as the scallop search does).
  double last_strip_mm = 0;
  int passes_tried = 0;          ///< passes planned over the whole search
  std::vector<UniformStepTrial> trials;  ///< in the order tried
  std::vector<double> offsets_mm;        ///< the pass lines of the toolpath at step_mm
};

/// Finds the largest uniform side step s whose passes (the first line where the scallop search puts its
/// first, then every s across, the last on the far edge, or where a line first cuts moving in from it by
/// 0.5 mm steps, as the first) keep every neighbouring ridge, measured as
/// plan_motion_for_scallop measures it (same sections, earlier passes swept, the last pass's own strip),
/// at or below scallop.target_mm: from `first_step_mm` (0: half the tool's width) the step grows by 10 %
/// while it holds (or halves while it does not) until the answer is bracketed, then the bracket is
/// bisected until narrower than scallop.step_tolerance_mm; the lower end is kept. A step is judged pass
/// by pass and dropped at its first pair over the target. Holding is taken as monotone in the step: the
/// lines move with s, so a larger step might hold again, which the search does not look for.
/// Returns the toolpath at the step found (linked as plan_motion does); with no step holding, the one
/// at the smallest step tried, report->held false.
/// @throw InputError for bad options or no cutting segment at all.
[[nodiscard]] Toolpath plan_best_uniform_side_step(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                                   const MotionOptions& options, const ScallopOptions& scallop,
                                                   double first_step_mm = 0, const PlanExecution& run = {},
                                                   MotionReport* report = nullptr,
                                                   UniformStepReport* uniform_report = nullptr);

}  // namespace vcrf
