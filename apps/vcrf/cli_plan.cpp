// vcrf plan: plans the footprint on a surface and writes the toolpath, with a one-screen summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sys/resource.h>

#include "cli_common.h"
#include "plan_args.h"
#include "progress_display.h"
#include "post_args.h"
#include "commands.h"
#include "vcrf/error.h"
#include "vcrf/planner.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf plan [--surface NAME|FILE] [--cutter torus|bullnose] [--ro MM] [--ri MM]
                 [--out FILE] [--format csv|json|apt|gcode] [--machine FILE.json] [footprint and accuracy options]

Plans a two-contact toolpath with vertical and circular ray firing. With no options: the paper's
convex surface, the torus Ro = 6.7, Ri = 6.0, and the paper's footprint (passes x = 0, 18, ..., 144, 150;
y = 0, 2, ..., 150 with a lift one step before and after each pass: 760 cut positions).
The footprint of a surface read from a file defaults to its XY bounds with the paper's steps.
--format apt writes APT CL data, --format gcode 5-axis G-code for the machine file given by --machine
(docs/post-processing.md); vcrf post converts a toolpath written earlier.)";

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

void print_summary(const Toolpath& path, const std::string& surface, const Cutter& cutter, double seconds,
                   int threads, const std::string& out) {
  std::map<ContactStatus, int> counts;
  int cuts = 0, lifts = 0;
  Range drop, tilt;
  for (const ToolPosition& p : path.positions) {
    if (p.kind != PositionKind::Cut) {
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
  std::printf("  time           %.1f ms (%.3f ms per position, %d thread%s)\n", seconds * 1e3,
              seconds * 1e3 / std::max(cuts, 1), threads, threads == 1 ? "" : "s");
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) std::printf("  peak memory    %.1f MB\n", usage.ru_maxrss / 1024.0);
  std::printf("  written        %s\n", out.c_str());
}

}  // namespace

int run_plan(const std::vector<std::string>& args) {
  std::string surface_spec = "convex", out = "toolpath.csv", format;
  CutterArgs cutter_args;
  MeshImportOptions mesh_opt;
  PlanArgs plan_args;
  PostArgs post_args;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("surface", po::value(&surface_spec)->default_value(surface_spec),
       "built-in surface (convex, concave, saddle: the paper's Table 1), a Bézier JSON file "
       "(docs/file-formats.md) or a mesh file (STL, OBJ, PLY, OFF, 3MF, ...: any format assimp reads)");
  add_mesh_options(desc, mesh_opt);
  add_cutter_options(desc, cutter_args);
  desc.add_options()
      ("out,o", po::value(&out)->default_value(out), "toolpath file to write (replaced atomically)")
      ("format", po::value(&format), "csv, json, apt or gcode (default: from the --out extension, else csv)");
  add_plan_options(desc, plan_args);
  add_post_options(desc, post_args);
  desc.add_options()("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;

  const Cutter cutter = cutter_args.cutter();
  if (format.empty()) format = format_from_extension(out);
  const bool post = is_post_format(format);
  if (!post && format != "csv" && format != "json")
    throw InputError("unknown toolpath format '" + format + "' (known: csv, json, apt, gcode)");
  const ToolpathFormat out_format = post ? ToolpathFormat::Csv : toolpath_format_from_string(format);
  prepare_post(vm, format, post_args);  // reads the machine file now: a bad one fails before planning
  settle_sample_spacing(vm, plan_args, cutter);
  const Part part = load_part(surface_spec, mesh_opt, vm.count("quiet") > 0);
  const std::unique_ptr<PartSurface> surface = part_surface(part, plan_args.sample_spacing_mm, plan_args.mesh_model);
  const auto footprint = resolve_footprint(vm, plan_args, part.built_in, surface->bounds());

  const auto t0 = std::chrono::steady_clock::now();
  const Planner planner(*surface, cutter, plan_args.options);
  ProgressDisplay progress("vcrf plan", "positions", !vm.count("quiet"));
  const Toolpath path = planner.plan(footprint, {plan_args.threads, [&](std::size_t done, std::size_t total) {
                                                   progress.update(done, total);
                                                 }});
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (post) write_post_output(path, cutter, format, post_args, out);
  else write_toolpath(path, out, out_format);
  if (!vm.count("quiet")) print_summary(path, part.name, cutter, seconds, resolve_thread_count(plan_args.threads), out);
  return kExitOk;
}

}  // namespace vcrf::cli
