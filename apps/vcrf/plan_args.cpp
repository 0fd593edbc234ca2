#include "plan_args.h"

#include <cmath>
#include <numbers>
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

OrientationPolicy orientation_from_string(const std::string& s) {
  for (OrientationPolicy p : {OrientationPolicy::Paper, OrientationPolicy::AcrossFeed, OrientationPolicy::CurvatureMatched})
    if (s == to_string(p)) return p;
  throw InputError("unknown --orientation '" + s + "' (known: paper, across-feed, curvature-matched, widest-strip)");
}

PassAxis pass_axis_from_string(const std::string& s) {
  if (s == "y") return PassAxis::Y;
  if (s == "x") return PassAxis::X;
  throw InputError("unknown --pass-direction '" + s + "' (known: y, x)");
}

/// "x,y" pairs separated by ';' or newlines; '#' starts a comment.
std::vector<Vec2> parse_polygon(const std::string& text, const std::string& origin) {
  std::vector<Vec2> out;
  std::string item;
  std::istringstream in(text);
  int line = 0;
  while (std::getline(in, item, text.find(';') != std::string::npos ? ';' : '\n')) {
    ++line;
    if (const auto hash = item.find('#'); hash != std::string::npos) item.erase(hash);
    if (item.find_first_not_of(" \t\r") == std::string::npos) continue;
    double x = 0, y = 0;
    char comma = 0;
    std::istringstream pair(item);
    if (!(pair >> x >> comma >> y) || comma != ',' || !(pair >> std::ws).eof())
      throw InputError(origin + ": vertex " + std::to_string(line) + " '" + item + "' is not 'x,y'");
    out.emplace_back(x, y);
  }
  return out;
}

}  // namespace

void add_motion_options(po::options_description& desc, PlanArgs& a) {
  MotionOptions& m = a.motion;
  desc.add_options()
      ("positions-only", "the paper's scheme: every footprint point planned on its own, off-part points kept, "
       "lifts at the pass ends; no clipping to the part, no links (for comparisons with the paper)")
      ("raster-angle", po::value(&m.raster_angle_deg), "direction of the passes, degrees from +x (default 90: along y, "
       "or 0 with --pass-direction x)")
      ("boundary", po::value(&a.boundary), "polygon 'x,y;x,y;...' the cut stays inside (on top of the part's outline)")
      ("boundary-file", po::value(&a.boundary_file), "the same polygon from a file: one 'x,y' a line, # comments")
      ("overhang", po::value(&m.overhang_mm)->default_value(m.overhang_mm, "0"),
       "how far the tool axis may run past the part's outline along a pass, mm (negative: stays inside)")
      ("clearance", po::value(&m.clearance_mm)->default_value(m.clearance_mm, "5"),
       "links: the whole tool this far above the part's top between segments, mm")
      ("approach-distance", po::value(&m.approach_mm)->default_value(m.approach_mm, "2"),
       "links: the feed move into a segment starts this far above its first cut, mm")
      ("max-axis-step", po::value(&m.max_axis_step_deg)->default_value(m.max_axis_step_deg, "2.5"),
       "the axis turns at most this much between consecutive cuts, degrees (positions added, else the tilt blended)")
      ("chord-tolerance", po::value(&m.chord_tolerance_mm)->default_value(m.chord_tolerance_mm, "0.001"),
       "positions added until the motion between neighbours stays this close to the part, mm")
      ("min-forward-step", po::value(&m.min_forward_step_mm)->default_value(m.min_forward_step_mm, "0.05"),
       "no step along a pass is halved below this, mm")
      ("scallop", po::value(&a.scallop.target_mm), "choose the side step pass by pass so that the ridge between "
       "neighbouring passes stays at or below this, mm (docs/scallop.md); --side-step is then not used")
      ("scallop-sections", po::value(&a.scallop.section_spacing_mm)->default_value(a.scallop.section_spacing_mm, "2"),
       "--scallop: the ridge is measured on cross sections this far apart along each pass, mm")
      ("scallop-refine", po::value(&a.scallop.refine_spacing_mm)->default_value(a.scallop.refine_spacing_mm, "0.25"),
       "--scallop: each peak of the ridge over the sections is refined until sections this close, mm (0: none)")
      ("scallop-edge-margin", po::value(&a.scallop.edge_margin_mm)->default_value(a.scallop.edge_margin_mm, "Ro + Ri"),
       "--scallop: the ridge is judged this far inside the part's XY bounds and beyond, mm (as vcrf verify --simulate "
       "judges the scallop; 0: up to the part's edges)")
      ("scallop-step-tolerance", po::value(&a.scallop.step_tolerance_mm)->default_value(a.scallop.step_tolerance_mm, "0.1"),
       "--scallop: each side step is found to within this, mm");
}

MotionOptions resolve_motion(const po::variables_map& vm, PlanArgs& a) {
  (void)resolve_footprint(vm, a, true, Box3{});  // settles the planner's options and checks the steps
  MotionOptions m = a.motion;
  if (!vm["scallop-edge-margin"].defaulted() && !(a.scallop.edge_margin_mm >= 0))
    throw InputError("--scallop-edge-margin must be a non-negative number of mm");
  m.side_step_mm = a.footprint.side_step;
  m.forward_step_mm = a.footprint.forward_step;
  m.zigzag = a.footprint.zigzag;
  if (!vm.count("raster-angle")) m.raster_angle_deg = a.footprint.axis == PassAxis::Y ? 90 : 0;
  const double raster = m.raster_angle_deg * std::numbers::pi / 180;  // the orientation policies lean along it
  a.options.orientation.feed_direction = Vec2(std::cos(raster), std::sin(raster));
  const bool rectangle = vm.count("x-start") || vm.count("x-end") || vm.count("y-start") || vm.count("y-end");
  if (!a.boundary.empty() + !a.boundary_file.empty() + rectangle > 1)
    throw InputError("give one boundary: --boundary, --boundary-file or the --x-start .. --y-end rectangle");
  if (!a.boundary.empty()) m.boundary = parse_polygon(a.boundary, "--boundary");
  if (!a.boundary_file.empty()) {
    m.boundary = parse_polygon(read_text_file(a.boundary_file, "boundary file"), a.boundary_file);
  }
  if (rectangle) {
    constexpr double kOpen = 1e15;  // mm: a side not given is open
    const auto value = [&](const char* key, double open) { return vm.count(key) ? vm[key].as<double>() : open; };
    const double x0 = value("x-start", -kOpen), x1 = value("x-end", kOpen);
    const double y0 = value("y-start", -kOpen), y1 = value("y-end", kOpen);
    m.boundary = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  }
  m.validate();
  if (vm.count("scallop")) {
    if (vm.count("side-step") && !vm["side-step"].defaulted())
      throw InputError("give --scallop or --side-step, not both: --scallop chooses the side step");
    a.scallop.validate();
  }
  return m;
}

void add_plan_options(po::options_description& desc, PlanArgs& a) {
  PlanOptions& opt = a.options;
  FootprintSpec& fp = a.footprint;
  desc.add_options()
      ("side-step", decimal_value(&fp.side_step), "distance between passes, mm")
      ("forward-step", decimal_value(&fp.forward_step), "distance between positions along a pass, mm")
      ("x-start", po::value<double>(), "a side of the boundary rectangle (the others open if not given), mm; "
       "with --positions-only the footprint's first x (default 0, or the part's bounds)")
      ("x-end", po::value<double>(), "the same for the last x")
      ("y-start", po::value<double>(), "the same for the first y")
      ("y-end", po::value<double>(), "the same for the last y")
      ("pass-direction", po::value(&a.pass_direction)->default_value(a.pass_direction),
       "y: passes run along y, stepping over in x (the paper's); x: the other way round")
      ("zigzag", po::bool_switch(&fp.zigzag), "reverse every other pass")
      ("no-lifts", "omit the lift positions at the ends of each pass")
      ("lift-clearance", decimal_value(&opt.lift_clearance_mm),
       "height of a lift position above the dropped tip, mm")
      ("sample-spacing", decimal_value(&a.sample_spacing_mm),
       "spacing of the coarse surface samples the rays start from, mm (refinement then converges past it)")
      ("drop-tolerance", decimal_value(&opt.drop_tolerance_mm), "accuracy of the drop, mm")
      ("tilt-tolerance", decimal_value(&opt.tilt_tolerance_deg), "accuracy of the tilt, degrees")
      ("max-tilt", decimal_value(&opt.max_tilt_deg), "largest tilt searched, degrees")
      ("sense", po::value(&a.sense)->default_value(a.sense),
       "rotation sense about the pseudo-insert axis: smaller (the smaller |tilt|), positive (lowers the "
       "side of the tool opposite P), negative")
      ("orientation", po::value(&a.orientation)->default_value(a.orientation),
       "plane the tool tilts in: paper (vertical drop, the vertical plane through P), across-feed (leant across "
       "the passes: the second contact lands across the feed) or curvature-matched (leant along the passes, "
       "rolled until the tool's cross-feed curvature matches the surface's) or, with vcrf plan --scallop, widest-strip "
       "(the part planned with curvature-matched and with paper, the plan that holds the target with fewer passes "
       "kept: the default of --scallop); docs/scallop.md")
      ("starts", po::value(&opt.starts_per_search)->default_value(opt.starts_per_search),
       "lowest discrete local minima of the samples refined per search")
      ("mesh-model", po::value(&a.mesh_model)->default_value(a.mesh_model),
       "mesh parts: exact (contacts and tilt exact on the facets) or smooth (the tilt from the smooth surface "
       "the mesh approximates, then each pose moved along its axis to touch the mesh exactly; docs/meshes.md)")
      ("strategy", po::value(&a.strategy)->default_value(a.strategy),
       "refined (default: coarse samples, then refinement on the exact surface) or full-grid (the paper's "
       "scheme: every point of a fixed grid under the shadow, nothing refined; the bench's baseline)")
      ("full-grid-spacing", decimal_value(&opt.full_grid_spacing_mm),
       "full-grid only: grid spacing on the surface, mm (0: fine enough for --drop-tolerance)")
      ("drop-only", po::bool_switch(&opt.drop_only), "the first contact only: the tool dropped vertically and left "
       "vertical, no tilt searched (a 3-axis drop cutter, for comparisons with one such as OpenCAMLib; docs/performance.md)")
      ("cold-starts", po::bool_switch(&a.cold_starts), "plan every position from its own samples, without starting "
       "from the previous position's contacts along a pass (slower; the same toolpath to within the tolerances)")
      ("threads", po::value(&a.threads)->default_value(a.threads),
       "worker threads (0: one per CPU this process may run on, e.g. under taskset); the toolpath is identical for any count");
}

std::vector<FootprintPoint> resolve_footprint(const po::variables_map& vm, PlanArgs& a, bool built_in,
                                              const Box3& part_bounds) {
  FootprintSpec& fp = a.footprint;
  a.options.sense = sense_from_string(a.sense);
  a.options.warm_starts = !a.cold_starts;
  a.widest_strip = a.orientation == kWidestStrip || (a.scallop.target_mm > 0 && vm["orientation"].defaulted());
  a.options.orientation.policy =
      a.widest_strip ? OrientationPolicy::CurvatureMatched : orientation_from_string(a.orientation);
  if (a.orientation == kWidestStrip && !(a.scallop.target_mm > 0))
    throw InputError("--orientation widest-strip chooses between whole scallop-driven plans: it needs vcrf plan --scallop H");
  if (a.strategy == "refined") a.options.strategy = PlanStrategy::Refined;
  else if (a.strategy == "full-grid") a.options.strategy = PlanStrategy::FullGrid;
  else throw InputError("unknown --strategy '" + a.strategy + "' (known: refined, full-grid)");
  fp.axis = pass_axis_from_string(a.pass_direction);
  a.options.orientation.feed_direction = fp.axis == PassAxis::Y ? Vec2(0, 1) : Vec2(1, 0);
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
    throw InputError("--threads must be 0 (one per CPU this process may run on) or a count up to " + std::to_string(kMaxThreads));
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
