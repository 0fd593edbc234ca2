// What `vcrf baselines` compares, as data: the parts, and the rows (a method and the planner's options).
// A new orientation policy of the planner is one more row: a name, a label and the PlanOptions that
// select it; the command runs and prints every row the same way.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"
#include "vcrf/planner.h"

namespace vcrf::cli {

/// How a row places its passes.
enum class BaselineMethod {
  AdaptiveSideStep,     ///< plan_motion_for_scallop: each pass as far as the ridge allows
  BestUniformSideStep,  ///< plan_best_uniform_side_step: the largest uniform step that holds
  BallClosedForm,       ///< ball_side_steps: a ball of radius Ro + Ri, closed form, no planning
};

struct BaselineRow {
  std::string name;    ///< as --rows selects it
  std::string label;   ///< as the table and the docs print it
  BaselineMethod method = BaselineMethod::AdaptiveSideStep;
  PlanOptions plan;    ///< the planner's options (orientation, max tilt); unused by the ball
  /// BestUniformSideStep: the search starts from the smallest inner step (not the first or the last) of
  /// this row's run on the same part and target, when it ran before; else from half the tool's width.
  std::string start_from;
  /// AdaptiveSideStep: more planners' options; the part is planned with each (and with `plan`), the
  /// better plan kept (plan_motion_for_scallop with several planners; 0 in "planner_kept" is `plan`'s).
  std::vector<PlanOptions> alternatives;
};

/// Every row, in the order they run (a row that starts from another runs after it).
[[nodiscard]] std::vector<BaselineRow> baseline_rows();

struct BaselinePart {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<PartSurface>()> surface;
  std::vector<Vec2> boundary;  ///< empty: the part's outline
};

/// The paper's three surfaces, a mesh of the concave one, and convex-strip (the --quick part).
[[nodiscard]] std::vector<BaselinePart> baseline_parts();

}  // namespace vcrf::cli
