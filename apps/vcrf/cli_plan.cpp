// vcrf plan: plans the footprint on a surface and writes the toolpath, with a one-screen summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "cli_common.h"
#include "commands.h"
#include "vcrf/error.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/surface_io.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf plan [--surface NAME|FILE] [--cutter torus|bullnose] [--ro MM] [--ri MM]
                 [--out FILE] [--format csv|json] [footprint and accuracy options]

Plans a two-contact toolpath with vertical and circular ray firing. With no options: the paper's
convex surface, the torus Ro = 6.7, Ri = 6.0, and the paper's footprint (passes x = 0, 18, ..., 144, 150;
y = 0, 2, ..., 150 with a lift one step before and after each pass: 760 cut positions).
The footprint of a surface read from a file defaults to its XY bounds with the paper's steps.)";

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

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

void print_summary(const Toolpath& path, const std::string& surface, const Cutter& cutter, double seconds,
                   const std::string& out) {
  std::map<ContactStatus, int> counts;
  int cuts = 0, lifts = 0;
  Range drop, tilt;
  for (const ToolPosition& p : path.positions) {
    if (p.kind == PositionKind::Lift) {
      ++lifts;
      continue;
    }
    ++cuts;
    ++counts[p.status];
    if (p.p1) drop.add(p.drop_z), tilt.add(p.tilt_deg);
  }
  std::printf("vcrf plan: surface %s, %s cutter Ro = %g mm, Ri = %g mm\n", surface.c_str(),
              std::string(to_string(cutter.kind)).c_str(), cutter.ro, cutter.ri);
  std::printf("  positions      %d cut + %d lift\n", cuts, lifts);
  std::printf("  two contacts   %d\n", counts[ContactStatus::TwoContacts]);
  std::printf("  limited at P   %d   (one contact: tilted until turning further would cut in at P)\n",
              counts[ContactStatus::LimitedAtP]);
  std::printf("  single contact %d   (one contact, untilted: nothing within the maximum tilt)\n",
              counts[ContactStatus::SingleContact]);
  std::printf("  flat contact   %d   (bull-nose resting on its flat bottom)\n", counts[ContactStatus::FlatContact]);
  std::printf("  off the part   %d\n", counts[ContactStatus::NoSurface]);
  if (drop.lo <= drop.hi) {
    std::printf("  drop_z         %.6f .. %.6f mm\n", drop.lo, drop.hi);
    std::printf("  tilt           %.4f .. %.4f deg\n", tilt.lo, tilt.hi);
  }
  std::printf("  time           %.1f ms (%.3f ms per position)\n", seconds * 1e3, seconds * 1e3 / std::max(cuts, 1));
  std::printf("  written        %s\n", out.c_str());
}

}  // namespace

int run_plan(const std::vector<std::string>& args) {
  std::string surface_spec = "convex", out = "toolpath.csv", format, sense = "smaller", pass_dir = "y";
  CutterArgs cutter_args;
  PlanOptions opt;
  double spacing = 1.0;
  FootprintSpec fp = paper_footprint();
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("surface", po::value(&surface_spec)->default_value(surface_spec),
       "built-in surface (convex, concave, saddle: the paper's Table 1) or a Bézier JSON file (docs/file-formats.md)");
  add_cutter_options(desc, cutter_args);
  desc.add_options()
      ("out,o", po::value(&out)->default_value(out), "toolpath file to write (replaced atomically)")
      ("format", po::value(&format), "csv or json (default: from the --out extension, else csv)")
      ("side-step", po::value(&fp.side_step)->default_value(fp.side_step), "distance between passes, mm")
      ("forward-step", po::value(&fp.forward_step)->default_value(fp.forward_step), "distance between positions along a pass, mm")
      ("x-start", po::value<double>(), "footprint extent: first x, mm (default 0, or the surface's bounds)")
      ("x-end", po::value<double>(), "footprint extent: last x, mm (default 150, or the surface's bounds)")
      ("y-start", po::value<double>(), "footprint extent: first y, mm")
      ("y-end", po::value<double>(), "footprint extent: last y, mm")
      ("pass-direction", po::value(&pass_dir)->default_value(pass_dir),
       "y: passes run along y, stepping over in x (the paper's); x: the other way round")
      ("zigzag", po::bool_switch(&fp.zigzag), "reverse every other pass")
      ("no-lifts", "omit the lift positions at the ends of each pass")
      ("lift-clearance", po::value(&opt.lift_clearance_mm)->default_value(opt.lift_clearance_mm),
       "height of a lift position above the dropped tip, mm")
      ("sample-spacing", po::value(&spacing)->default_value(spacing),
       "spacing of the coarse surface samples the rays start from, mm (refinement then converges past it)")
      ("drop-tolerance", po::value(&opt.drop_tolerance_mm)->default_value(opt.drop_tolerance_mm), "accuracy of the drop, mm")
      ("tilt-tolerance", po::value(&opt.tilt_tolerance_deg)->default_value(opt.tilt_tolerance_deg), "accuracy of the tilt, degrees")
      ("max-tilt", po::value(&opt.max_tilt_deg)->default_value(opt.max_tilt_deg), "largest tilt searched, degrees")
      ("sense", po::value(&sense)->default_value(sense),
       "rotation sense about the pseudo-insert axis: smaller (the smaller |tilt|), positive (lowers the "
       "side of the tool opposite P), negative")
      ("starts", po::value(&opt.starts_per_search)->default_value(opt.starts_per_search),
       "distinct coarse minima refined per search")
      ("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;

  const Cutter cutter = cutter_args.cutter();
  opt.sense = sense_from_string(sense);
  NamedSurface named = load_surface(surface_spec);
  const PatchSurface surface(std::move(named.patch), spacing);
  if (!named.built_in) {
    const FootprintSpec over = footprint_over(surface.bounds());
    fp.across_start = over.across_start, fp.across_end = over.across_end;
    fp.along_start = over.along_start, fp.along_end = over.along_end;
  }
  fp.axis = pass_axis_from_string(pass_dir);
  if (fp.axis == PassAxis::X && !named.built_in) {
    std::swap(fp.across_start, fp.along_start);
    std::swap(fp.across_end, fp.along_end);
  }
  // "x" and "y" name world axes; the spec speaks of across/along the passes.
  const bool along_y = fp.axis == PassAxis::Y;
  if (vm.count("x-start")) (along_y ? fp.across_start : fp.along_start) = vm["x-start"].as<double>();
  if (vm.count("x-end")) (along_y ? fp.across_end : fp.along_end) = vm["x-end"].as<double>();
  if (vm.count("y-start")) (along_y ? fp.along_start : fp.across_start) = vm["y-start"].as<double>();
  if (vm.count("y-end")) (along_y ? fp.along_end : fp.across_end) = vm["y-end"].as<double>();
  fp.lifts = vm.count("no-lifts") == 0;
  if (format.empty()) format = out.size() > 5 && out.substr(out.size() - 5) == ".json" ? "json" : "csv";
  const ToolpathFormat out_format = toolpath_format_from_string(format);

  const auto footprint = make_footprint(fp);
  const auto t0 = std::chrono::steady_clock::now();
  const Planner planner(surface, cutter, opt);
  const Toolpath path = planner.plan(footprint);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_toolpath(path, out, out_format);
  if (!vm.count("quiet")) print_summary(path, named.name, cutter, seconds, out);
  return kExitOk;
}

}  // namespace vcrf::cli
