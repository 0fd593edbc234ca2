#include "plan_args.h"

#include <cmath>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf::cli {
namespace {

/// More worker threads than this is a typing error, not a machine.
constexpr int kMaxThreads = 1024;

TiltSense sense_from_string(const std::string& s) {
  if (s == "smaller") return TiltSense::Smaller;
  if (s == "positive") return TiltSense::Positive;
  if (s == "negative") return TiltSense::Negative;
  throw InputError("unknown --sense '" + s + "' (known: smaller, positive, negative)");
}

PassAxis pass_axis_from_string(const std::string& s) {
  if (s == "y") return PassAxis::Y;
  if (s == "x") return PassAxis::X;
  throw InputError("unknown --pass-direction '" + s + "' (known: y, x)");
}

}  // namespace

void add_plan_options(po::options_description& desc, PlanArgs& a) {
  PlanOptions& opt = a.options;
  FootprintSpec& fp = a.footprint;
  desc.add_options()
      ("side-step", po::value(&fp.side_step)->default_value(fp.side_step), "distance between passes, mm")
      ("forward-step", po::value(&fp.forward_step)->default_value(fp.forward_step), "distance between positions along a pass, mm")
      ("x-start", po::value<double>(), "footprint extent: first x, mm (default 0, or the part's bounds)")
      ("x-end", po::value<double>(), "footprint extent: last x, mm (default 150, or the part's bounds)")
      ("y-start", po::value<double>(), "footprint extent: first y, mm")
      ("y-end", po::value<double>(), "footprint extent: last y, mm")
      ("pass-direction", po::value(&a.pass_direction)->default_value(a.pass_direction),
       "y: passes run along y, stepping over in x (the paper's); x: the other way round")
      ("zigzag", po::bool_switch(&fp.zigzag), "reverse every other pass")
      ("no-lifts", "omit the lift positions at the ends of each pass")
      ("lift-clearance", po::value(&opt.lift_clearance_mm)->default_value(opt.lift_clearance_mm),
       "height of a lift position above the dropped tip, mm")
      ("sample-spacing", po::value(&a.sample_spacing_mm)->default_value(a.sample_spacing_mm),
       "spacing of the coarse surface samples the rays start from, mm (refinement then converges past it)")
      ("drop-tolerance", po::value(&opt.drop_tolerance_mm)->default_value(opt.drop_tolerance_mm), "accuracy of the drop, mm")
      ("tilt-tolerance", po::value(&opt.tilt_tolerance_deg)->default_value(opt.tilt_tolerance_deg), "accuracy of the tilt, degrees")
      ("max-tilt", po::value(&opt.max_tilt_deg)->default_value(opt.max_tilt_deg), "largest tilt searched, degrees")
      ("sense", po::value(&a.sense)->default_value(a.sense),
       "rotation sense about the pseudo-insert axis: smaller (the smaller |tilt|), positive (lowers the "
       "side of the tool opposite P), negative")
      ("starts", po::value(&opt.starts_per_search)->default_value(opt.starts_per_search),
       "lowest discrete local minima of the samples refined per search")
      ("mesh-model", po::value(&a.mesh_model)->default_value(a.mesh_model),
       "mesh parts: exact (contacts and tilt exact on the facets) or smooth (the tilt from the smooth surface "
       "the mesh approximates, then each pose moved along its axis to touch the mesh exactly; docs/meshes.md)")
      ("strategy", po::value(&a.strategy)->default_value(a.strategy),
       "refined (default: coarse samples, then refinement on the exact surface) or full-grid (the paper's "
       "scheme: every point of a fixed grid under the shadow, nothing refined; the bench's baseline)")
      ("full-grid-spacing", po::value(&opt.full_grid_spacing_mm)->default_value(opt.full_grid_spacing_mm),
       "full-grid only: grid spacing on the surface, mm (0: fine enough for --drop-tolerance)")
      ("threads", po::value(&a.threads)->default_value(a.threads),
       "worker threads (0: one per hardware thread); the toolpath is identical for any count");
}

std::vector<FootprintPoint> resolve_footprint(const po::variables_map& vm, PlanArgs& a, bool built_in,
                                              const Box3& part_bounds) {
  FootprintSpec& fp = a.footprint;
  a.options.sense = sense_from_string(a.sense);
  if (a.strategy == "refined") a.options.strategy = PlanStrategy::Refined;
  else if (a.strategy == "full-grid") a.options.strategy = PlanStrategy::FullGrid;
  else throw InputError("unknown --strategy '" + a.strategy + "' (known: refined, full-grid)");
  fp.axis = pass_axis_from_string(a.pass_direction);
  if (!built_in) {
    const FootprintSpec over = footprint_over(part_bounds);
    const bool along_y = fp.axis == PassAxis::Y;
    fp.across_start = along_y ? over.across_start : over.along_start;
    fp.across_end = along_y ? over.across_end : over.along_end;
    fp.along_start = along_y ? over.along_start : over.across_start;
    fp.along_end = along_y ? over.along_end : over.across_end;
  }
  // "x" and "y" name world axes; the spec speaks of across and along the passes.
  const bool along_y = fp.axis == PassAxis::Y;
  if (vm.count("x-start")) (along_y ? fp.across_start : fp.along_start) = vm["x-start"].as<double>();
  if (vm.count("x-end")) (along_y ? fp.across_end : fp.along_end) = vm["x-end"].as<double>();
  if (vm.count("y-start")) (along_y ? fp.along_start : fp.across_start) = vm["y-start"].as<double>();
  if (vm.count("y-end")) (along_y ? fp.along_end : fp.across_end) = vm["y-end"].as<double>();
  fp.lifts = vm.count("no-lifts") == 0;
  if (a.threads < 0 || a.threads > kMaxThreads)
    throw InputError("--threads must be 0 (one per hardware thread) or a count up to " + std::to_string(kMaxThreads));
  return make_footprint(fp);
}

void settle_sample_spacing(const po::variables_map& vm, PlanArgs& a, const Cutter& cutter) {
  const double bound = (cutter.ro + cutter.ri) / 4;
  if (!(a.sample_spacing_mm > 0) || !std::isfinite(a.sample_spacing_mm))
    throw InputError("--sample-spacing must be a positive number of mm");
  if (a.sample_spacing_mm <= bound) return;
  if (vm.count("sample-spacing") && vm["sample-spacing"].defaulted()) {
    a.sample_spacing_mm = bound;
    return;
  }
  std::ostringstream msg;
  msg << "--sample-spacing " << a.sample_spacing_mm << " mm is too coarse for this cutter: the sample spacing must be at most "
      << "(Ro + Ri) / 4 = " << bound << " mm, or the samples miss the basins the tool sits in and the toolpath gouges";
  throw InputError(msg.str());
}

}  // namespace vcrf::cli
