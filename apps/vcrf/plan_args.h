// The planning options shared by `vcrf plan` and `vcrf compare`: footprint, accuracy, tilt choice.
#pragma once

#include <string>
#include <vector>

#include "cli_common.h"
#include "vcrf/footprint.h"
#include "vcrf/motion.h"
#include "vcrf/planner.h"

namespace vcrf::cli {

/// The --orientation that plans the part with curvature-matched and with paper and keeps the better plan
/// (vcrf plan --scallop only).
inline constexpr const char* kWidestStrip = "widest-strip";

struct PlanArgs {
  PlanOptions options;
  FootprintSpec footprint = paper_footprint();
  double sample_spacing_mm = 1.0;
  std::string sense = "smaller";
  std::string pass_direction = "y";
  std::string strategy = "refined";
  std::string orientation = "paper";
  /// --orientation widest-strip (or --scallop without --orientation): the part planned with the
  /// curvature-matched and the paper orientation, the better plan kept (docs/scallop.md, "The widest strip").
  bool widest_strip = false;
  std::string mesh_model = "exact";
  int threads = 0;  ///< 0: one per CPU this process may run on
  bool cold_starts = false;  ///< --cold-starts: no warm starts along a pass (PlanOptions::warm_starts off)
  // The motion layer (vcrf plan without --positions-only).
  MotionOptions motion;
  std::string boundary;       ///< "x,y;x,y;..." or empty
  std::string boundary_file;  ///< one "x,y" a line, or empty
  /// --scallop: the side step chosen pass by pass for this ridge (docs/scallop.md); target 0: not asked.
  ScallopOptions scallop{.target_mm = 0};
};

/// Adds the footprint, accuracy and tilt options.
void add_plan_options(po::options_description& desc, PlanArgs& args);

/// Adds the motion options of `vcrf plan` (raster angle, boundary, overhang, links, --positions-only).
void add_motion_options(po::options_description& desc, PlanArgs& args);

/// The motion options from the command line: steps, raster angle (--pass-direction when no
/// --raster-angle is given), boundary polygon (--boundary, --boundary-file, or the rectangle of
/// --x-start ... --y-end). Also settles args.options like resolve_footprint. @throw InputError
[[nodiscard]] MotionOptions resolve_motion(const po::variables_map& vm, PlanArgs& args);

/// The footprint to plan: the paper's for a built-in surface, else the part's XY bounds with the
/// paper's steps, then the extents given on the command line. Also settles args.options.sense.
/// @throw InputError for bad values (footprint problems surface in make_footprint).
[[nodiscard]] std::vector<FootprintPoint> resolve_footprint(const po::variables_map& vm, PlanArgs& args,
                                                            bool built_in, const Box3& part_bounds);

/// The sample spacing is at most (Ro + Ri) / 4: coarser samples miss the basins a tool sits in and the
/// planner writes gouging positions (measured in docs/hostile-inputs.md). Left at its default, the spacing
/// is lowered to that bound for a small cutter; given on the command line above it, it is refused.
/// @throw InputError naming the option and the bound.
void settle_sample_spacing(const po::variables_map& vm, PlanArgs& args, const Cutter& cutter);

}  // namespace vcrf::cli
