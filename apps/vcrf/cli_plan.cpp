// vcrf plan: plans the footprint on a surface and writes the toolpath, with a one-screen summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <sys/resource.h>

#include "cli_common.h"
#include "io/atomic_file.h"
#include "plan_args.h"
#include "progress_display.h"
#include "post_args.h"
#include "commands.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "vcrf/planner.h"
#include "vcrf/smoothed_mesh_surface.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf plan [--surface NAME|FILE] [--cutter torus|bullnose] [--ro MM] [--ri MM]
                 [--out FILE] [--format csv|json|apt|gcode] [--machine FILE.json] [footprint and accuracy options]

Plans a two-contact toolpath with vertical and circular ray firing, as motion a machine can run
(docs/motion.md): raster passes over the part's outline (--raster-angle, --boundary), each clipped
into cutting segments where the tool is on the part, joined by links (retract, rapid, approach).
With no options: the paper's convex surface, the torus Ro = 6.7, Ri = 6.0, passes along y 18 mm
apart (x = 0, 18, ..., 144, 150), positions 2 mm apart.
--positions-only plans the paper's own scheme instead: every footprint point on its own (the
paper's footprint for a built-in surface, else the part's XY bounds, with a lift one step before and
after each pass), nothing clipped or linked.
--format apt writes APT CL data, --format gcode 5-axis G-code for the machine file given by --machine
(docs/post-processing.md); vcrf post converts a toolpath written earlier.
Positions where the cutter's body, shank or holder (--body-face, --body-length, --shank, --holder;
docs/cutters.md) would meet the part are not cut: status body-collision, and a warning.)";

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

void print_motion(const MotionReport& m) {
  std::printf("  passes         %d crossing the part, %d stations planned\n", m.passes, m.stations);
  std::printf("  segments       %d cutting segments, %d links (retract, rapid, approach); tool %.3f mm and up while linking\n",
              m.segments, m.links, m.clearance_z_mm);
  std::printf("  not cut        %d off the part, %d with a contact on its edge, %d alone between them, %d for the tool's body\n",
              m.off_part, m.edge_contacts, m.short_segments, m.body_collisions);
  if (m.interferences > 0)
    std::printf("  interference   %d not cut: the final check found the part inside the cutter\n", m.interferences);
  std::printf("  refined        %d positions added for the axis step, %d for the chordal tolerance; %d splits\n",
              m.added_for_axis, m.added_for_chord, m.splits);
  std::printf("  axis step      largest %.3f deg (%.3f deg before refinement)\n", m.largest_axis_step_deg,
              m.largest_axis_step_before_deg);
  std::printf("  blended        %d positions (%d gave up their second contact)\n", m.blended, m.second_contacts_given_up);
  if (m.steps_material_left > 0)
    std::printf("  warning        %d steps at the minimum step still leave more than the chordal tolerance\n",
                m.steps_material_left);
}

void print_scallop(const ScallopReport& s, double target_mm, const std::vector<ScallopCandidate>& candidates,
                   const std::vector<std::string>& names) {
  std::printf("  scallop        target %g mm: %d passes (%d planned while searching), ridge max %.4f mean %.4f mm%s\n",
              target_mm, s.passes, s.passes_tried, s.ridge_max_mm, s.ridge_mean_mm,
              s.target_held ? "" : "  NOT HELD everywhere (below)");
  if (s.last_strip_mm > 0)
    std::printf("  not held       the last pass leaves %.4f mm inside its own strip (between its contacts; no pass after it)\n",
                s.last_strip_mm);
  else if (!s.target_held)
    std::printf("  not held       some pair leaves more than the target even at the smallest side step\n");
  for (std::size_t k = 0; k < s.ridges_mm.size() && k + 1 < s.offsets_mm.size(); ++k)
    if (s.ridges_mm[k] > target_mm)
      std::printf("  over target    passes %zu and %zu (lines at %.2f and %.2f mm across): ridge at least %.4f mm\n", k, k + 1,
                  s.offsets_mm[k], s.offsets_mm[k + 1], s.ridges_mm[k]);
  std::string steps;
  char buf[32];
  for (std::size_t k = 1; k < s.offsets_mm.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.2f", k > 1 ? " " : "", s.offsets_mm[k] - s.offsets_mm[k - 1]);
    steps += buf;
  }
  std::printf("  side steps     %s mm\n", steps.empty() ? "(one pass)" : steps.c_str());
  for (std::size_t k = 0; candidates.size() > 1 && k < candidates.size(); ++k)
    if (!candidates[k].planned)
      std::printf("  %-14s %s: refused the part\n", k == 0 ? "orientations" : "", names.at(k).c_str());
    else
      std::printf("  %-14s %s: %d passes, %.1f mm of cut%s%s\n", k == 0 ? "orientations" : "", names.at(k).c_str(),
                  candidates[k].passes, candidates[k].cutting_length_mm, candidates[k].target_held ? "" : " (not held)",
                  static_cast<int>(k) == s.planner ? "  <- kept" : "");
}

void print_summary(const Toolpath& path, const std::string& surface, const Cutter& cutter, double seconds,
                   int threads, const std::string& out, const MotionReport* motion) {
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
  if (motion) {
    std::printf("  positions      %d cut + %d link rows\n", cuts, lifts);
    print_motion(*motion);
    std::printf("  cutting length %.1f mm\n", cutting_length_mm(path));
  } else {
    std::printf("  positions      %d cut + %d lift\n", cuts, lifts);
  }
  std::printf("  two contacts   %d\n", counts[ContactStatus::TwoContacts]);
  std::printf("  limited at P   %d   (one contact: tilted until turning further would cut in at P)\n",
              counts[ContactStatus::LimitedAtP]);
  std::printf("  single contact %d   (one contact, untilted: nothing within the maximum tilt)\n",
              counts[ContactStatus::SingleContact]);
  std::printf("  flat contact   %d   (bull-nose resting on its flat bottom)\n", counts[ContactStatus::FlatContact]);
  if (!motion) std::printf("  off the part   %d\n", counts[ContactStatus::NoSurface]);
  if (!motion) std::printf("  body collision %d   (not cut: the tool's body, shank or holder meets the part)\n",
                           counts[ContactStatus::BodyCollision]);
  if (!motion) std::printf("  interference   %d   (not cut: the final check found the part inside the cutter)\n",
                           counts[ContactStatus::Interference]);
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

/// What the toolpath was planned for: the cutter, the part and every option as given (defaults included).
ToolpathProvenance plan_provenance(const Cutter& cutter, const std::string& surface, const po::variables_map& vm,
                                   bool positions_only) {
  ToolpathProvenance p;
  p.cutter = cutter;
  p.surface = surface;
  p.options["scheme"] = positions_only ? "positions-only" : "motion";
  for (const auto& [name, value] : vm) {
    if (name == "quiet" || name == "out" || name == "format" || name == "help") continue;
    std::ostringstream text;
    const boost::any& v = value.value();
    if (const auto* d = boost::any_cast<double>(&v)) text << *d;
    else if (const auto* i = boost::any_cast<int>(&v)) text << *i;
    else if (const auto* str = boost::any_cast<std::string>(&v)) text << *str;
    else if (const auto* b = boost::any_cast<bool>(&v)) text << (*b ? "true" : "false");
    else text << "set";
    p.options[name] = text.str();
  }
  return p;
}

/// What --scallop reached, in the toolpath's provenance (JSON keeps it): "scallop.*" keys.
void add_scallop_provenance(const ScallopReport& s, const std::vector<std::string>& planner_names,
                            ToolpathProvenance& p) {
  const auto text = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  p.options["scallop.passes"] = std::to_string(s.passes);
  p.options["scallop.cutting_length_mm"] = text(s.cutting_length_mm);
  p.options["scallop.ridge_max_mm"] = text(s.ridge_max_mm);
  p.options["scallop.ridge_mean_mm"] = text(s.ridge_mean_mm);
  p.options["scallop.target_held"] = s.target_held ? "true" : "false";
  p.options["scallop.last_strip_mm"] = text(s.last_strip_mm);
  std::string offsets;
  for (double a : s.offsets_mm) offsets += (offsets.empty() ? "" : " ") + text(a);
  p.options["scallop.pass_offsets_mm"] = offsets;
  if (planner_names.size() > 1) p.options["scallop.orientation"] = planner_names.at(s.planner);
}

/// Stations not cut for `status`: how many, and the first one's tip. A motion plan has counted them
/// (its report); positions are counted here.
struct Refused {
  int count = 0;
  std::optional<Vec3> first;
};

Refused refused_positions(const Toolpath& path, ContactStatus status) {
  Refused r;
  for (const ToolPosition& p : path.positions)
    if (p.status == status && r.count++ == 0) r.first = p.tip;
  return r;
}

void warn_of_refused(const Refused& r, const char* why) {
  if (r.count == 0 || !r.first) return;
  std::fprintf(stderr, "vcrf: warning: %d position%s not cut: %s, the first with its tip at (%.6g, %.6g, %.6g)\n",
               r.count, r.count == 1 ? "" : "s", why, r.first->x(), r.first->y(), r.first->z());
}

/// Stations refused because the planner's final check found the part inside the cutter, or because the
/// tool's body, shank or holder would meet the part: how many, and where the first is.
void warn_of_refused_stations(const Toolpath& path, const MotionReport* motion) {
  const Refused interference = motion ? Refused{motion->interferences, motion->first_interference}
                                      : refused_positions(path, ContactStatus::Interference);
  const Refused body = motion ? Refused{motion->body_collisions, motion->first_body_collision}
                              : refused_positions(path, ContactStatus::BodyCollision);
  warn_of_refused(interference, "the planner's final check found the part inside the cutter (status interference)");
  warn_of_refused(body, "the tool's body, shank or holder would meet the part (status body-collision)");
}

}  // namespace

int run_plan(const std::vector<std::string>& args) {
  std::string surface_spec = "convex", out = "toolpath.csv", format;
  CutterArgs cutter_args;
  BodyArgs body_args;
  PartArgs part_args;
  PlanArgs plan_args;
  PostArgs post_args;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("surface", po::value(&surface_spec)->default_value(surface_spec),
       "built-in surface (convex, concave, saddle: the paper's Table 1), a surface JSON file (Bézier, NURBS "
       "or a part of patches: docs/file-formats.md), a STEP or IGES file (docs/cad-parts.md) or a mesh file (STL, OBJ, PLY, OFF, 3MF, ...: any format assimp reads)");
  add_part_options(desc, part_args);
  add_cutter_options(desc, cutter_args);
  add_body_options(desc, body_args);
  desc.add_options()
      ("out,o", po::value(&out)->default_value(out), "toolpath file to write (replaced atomically; - for standard output, the summary then not printed)")
      ("format", po::value(&format), "csv, json, apt or gcode (default: from the --out extension, else csv)");
  add_plan_options(desc, plan_args);
  add_motion_options(desc, plan_args);
  add_post_options(desc, post_args);
  desc.add_options()("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;

  const Cutter cutter = cutter_args.cutter();
  plan_args.options.body = body_args.body(cutter);
  if (format.empty()) format = format_from_extension(out);
  const bool post = is_post_format(format);
  if (!post && format != "csv" && format != "json")
    throw InputError("unknown toolpath format '" + format + "' (known: csv, json, apt, gcode)");
  const ToolpathFormat out_format = post ? ToolpathFormat::Csv : toolpath_format_from_string(format);
  prepare_post(vm, format, post_args);  // reads the machine file now: a bad one fails before planning
  require_writable(out);                // as does an --out that cannot be written
  settle_sample_spacing(vm, plan_args, cutter);
  const Part part = load_part(surface_spec, part_args, vm.count("quiet") > 0);
  const std::unique_ptr<PartSurface> surface = part_surface(part, plan_args.sample_spacing_mm, plan_args.mesh_model);
  const bool positions_only = vm.count("positions-only") > 0;
  const auto footprint = positions_only ? resolve_footprint(vm, plan_args, part.built_in(), part_bounds(part))
                                        : std::vector<FootprintPoint>{};
  const MotionOptions motion_options = positions_only ? MotionOptions{} : resolve_motion(vm, plan_args);
  warn_if_tool_larger(part, part_bounds(part), cutter, vm.count("quiet") > 0);

  const auto t0 = std::chrono::steady_clock::now();
  const Planner planner(*surface, cutter, plan_args.options);
  ProgressDisplay progress("vcrf plan", "positions", !vm.count("quiet"));
  const PlanExecution run{plan_args.threads, [&](std::size_t done, std::size_t total) { progress.update(done, total); }};
  MotionReport motion;
  const bool scallop = vm.count("scallop") > 0;
  if (scallop && positions_only) throw InputError("--scallop plans motion: it does not go with --positions-only");
  ScallopReport scallop_report;
  // --orientation widest-strip: the whole part planned again with the paper orientation, the better
  // plan kept (plan_motion_for_scallop with several planners).
  PlanOptions paper_options = plan_args.options;
  paper_options.orientation.policy = OrientationPolicy::Paper;
  std::unique_ptr<Planner> paper_planner =
      scallop && plan_args.widest_strip ? std::make_unique<Planner>(*surface, cutter, paper_options) : nullptr;
  std::vector<const Planner*> planners{&planner};
  std::vector<std::string> names{to_string(plan_args.options.orientation.policy)};
  if (paper_planner) planners.push_back(paper_planner.get()), names.emplace_back(to_string(OrientationPolicy::Paper));
  std::vector<ScallopCandidate> candidates;
  Toolpath path = positions_only ? planner.plan(footprint, run)
                  : scallop      ? plan_motion_for_scallop(planners, *surface, cutter, motion_options, plan_args.scallop,
                                                           run, &motion, &scallop_report, &candidates)
                                 : plan_motion(planner, *surface, cutter, motion_options, run, &motion);
  progress.finish();
  if (!vm.count("quiet")) warn_of_refused_stations(path, positions_only ? nullptr : &motion);
  path.provenance = plan_provenance(cutter, surface_spec, vm, positions_only);
  if (scallop) {
    add_scallop_provenance(scallop_report, names, path.provenance);
    if (plan_args.widest_strip) path.provenance.options["orientation"] = kWidestStrip;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PostOutcome post_outcome;
  if (post) post_outcome = write_post_output(path, cutter, format, post_args, out);
  else write_toolpath(path, out, out_format);
  // With --out - the toolpath is standard output: the summary goes to standard error.
  const bool summary = !vm.count("quiet") && out != "-";
  print_post_outcome(post_outcome, "vcrf plan", !summary, std::cout, std::cerr);
  if (summary) print_summary(path, part.name(), cutter, seconds, resolve_thread_count(plan_args.threads), out,
                                           positions_only ? nullptr : &motion);
  if (summary && scallop) print_scallop(scallop_report, plan_args.scallop.target_mm, candidates, names);
  if (summary)
    if (const auto* smooth = dynamic_cast<const SmoothedMeshSurface*>(surface.get()))
      std::printf("  mesh vs model  %.3g mm  (the mesh's largest deviation from its smooth model: contacts can stay off\n"
                  "                 the tool by this much; vcrf verify --contact-tolerance auto accepts it)\n",
                  smooth->max_deviation_from_mesh());
  return kExitOk;
}

}  // namespace vcrf::cli
