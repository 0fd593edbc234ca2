// One run of `vcrf sweep`: plan the run's footprint with its cutter and accuracy, then check the
// toolpath with the independent verifier, timing both.
#pragma once

#include <string>

#include "cli_common.h"
#include "vcrf/plan_execution.h"
#include "vcrf/sweep_csv.h"
#include "vcrf/sweep_grid.h"
#include "vcrf/simulate.h"
#include "vcrf/verifier.h"

namespace vcrf::cli {

/// What every run of a sweep shares (the options that are not grid axes).
struct SweepSettings {
  double sample_spacing_mm = 1.0;  ///< the planner's coarse samples
  double max_tilt_deg = 60;
  std::string orientation = "paper";  ///< the planner's orientation policy (--orientation of vcrf plan)
  int threads = 0;  ///< 0: one per CPU this process may run on
  VerifyOptions verify;
  bool simulate = false;  ///< also simulate each run's swept surface (the simulated_scallop_mm column)
  SimulateOptions simulation;
};

/// Plans and verifies `run` on `part` (whose planner surface is `surface`). The footprint is the
/// paper's for a built-in part, else the part's XY bounds, with the run's steps and the extents
/// --x-start .. --y-end of `vm`. `progress` is called from this thread while the planner works.
/// @throw InputError for a footprint the planner refuses (empty, or off the part).
[[nodiscard]] SweepOutcome run_sweep_case(const SweepRun& run, const Part& part, const PartSurface& surface,
                                          const po::variables_map& vm, const SweepSettings& settings,
                                          const PlanProgress& progress);

}  // namespace vcrf::cli
