#include "post_args.h"

#include <ostream>
#include <sstream>

#include <cmath>

#include "io/atomic_file.h"
#include "vcrf/error.h"
#include "vcrf/post/gcode.h"

namespace vcrf::cli {
namespace {

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

void add_post_options(po::options_description& desc, PostArgs& args) {
  po::options_description post("APT and G-code output (--format apt|gcode)");
  post.add_options()
      ("machine", po::value(&args.machine_file), "machine file for --format gcode (docs/post-processing.md)")
      ("feed", decimal_value(&args.apt.cut_feed_mm_per_min),
       "APT: cutting feed, mm/min (G-code takes its feeds from the machine file)")
      ("plunge-feed", po::value<double>(), "APT: feed into the first cut of a segment, mm/min (default: --feed; G-code: the machine file's feeds.plunge_mm_per_min)")
      ("linearisation-tolerance", decimal_value(&args.gcode.linearisation_tolerance_mm),
       "G-code: how far (mm) the machine's joint-linear interpolation of a cut block may take the tip from the planned motion; blocks are subdivided until it holds")
      ("axis-tolerance", decimal_value(&args.gcode.axis_tolerance_deg),
       "G-code: the same for the tool axis, degrees")
      ("rtcp", po::bool_switch(&args.gcode.rtcp), "G-code: tool centre point control (G43.4 H1): X Y Z are the tip in the part frame")
      ("inverse-time", po::bool_switch(&args.gcode.inverse_time), "G-code: inverse-time feed (G93) on the feed blocks, G94 for the rapids")
      ("safe-z", po::value<double>(), "APT: part-frame z to retract to between passes (default: 25 mm above the highest tip)")
      ("tool-height", po::value<double>(), "APT: h of CUTTER/d,r,e,f,a,b,h in mm (default: 2 Ri)")
      ("part-name", po::value(&args.apt.part_name)->default_value(args.apt.part_name), "APT: PARTNO text");
  desc.add(post);
}

bool is_post_format(const std::string& format) { return format == "apt" || format == "gcode"; }

std::string format_from_extension(const std::string& out) {
  for (const char* e : {".apt", ".cl", ".cls"})
    if (ends_with(out, e)) return "apt";
  for (const char* e : {".nc", ".ngc", ".gcode"})
    if (ends_with(out, e)) return "gcode";
  return ends_with(out, ".json") ? "json" : "csv";
}

void prepare_post(const po::variables_map& vm, const std::string& format, PostArgs& args) {
  if (vm.count("safe-z")) args.apt.safe_z_mm = vm["safe-z"].as<double>();
  if (vm.count("tool-height")) args.apt.tool_height_mm = vm["tool-height"].as<double>();
  if (vm.count("plunge-feed")) args.apt.plunge_feed_mm_per_min = vm["plunge-feed"].as<double>();
  if (!(args.gcode.linearisation_tolerance_mm > 0) || !std::isfinite(args.gcode.linearisation_tolerance_mm))
    throw InputError("--linearisation-tolerance must be a positive number of mm");
  if (!(args.gcode.axis_tolerance_deg > 0) || !std::isfinite(args.gcode.axis_tolerance_deg))
    throw InputError("--axis-tolerance must be a positive number of degrees");
  if (format == "gcode") {
    if (args.machine_file.empty()) throw InputError("--format gcode needs --machine FILE.json (see docs/machines/)");
    args.machine = read_machine(args.machine_file);
  } else if (!args.machine_file.empty()) {
    throw InputError("--machine is only used with --format gcode (the format is " + format + ")");
  }
}

namespace {

/// Nor the cutting edge into the part where the planner's final check could not clear a pose.
void refuse_interferences(const Toolpath& path) {
  int count = 0;
  const ToolPosition* first = nullptr;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut && p.status == ContactStatus::Interference && count++ == 0) first = &p;
  if (!first) return;
  std::ostringstream msg;
  msg << count << " cut position" << (count == 1 ? " is" : "s are") << " refused by the planner's final check "
      << "(status interference: the part inside the cutter), the first pass " << first->pass << " index "
      << first->index << " with its tip at (" << first->tip.x() << ", " << first->tip.y() << ", " << first->tip.z()
      << "): plan as motion (the default never cuts them) or plan with a finer --sample-spacing";
  throw InputError(msg.str());
}

/// A program must never drive the tool's body, shank or holder into the part: a toolpath holding cut
/// positions refused for the body (the paper's scheme keeps them, with their status) is not posted.
void refuse_body_collisions(const Toolpath& path) {
  int count = 0;
  const ToolPosition* first = nullptr;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut && p.status == ContactStatus::BodyCollision && count++ == 0) first = &p;
  if (!first) return refuse_interferences(path);
  std::ostringstream msg;
  msg << count << " cut position" << (count == 1 ? " is" : "s are") << " refused for the tool's body (status "
      << "body-collision), the first pass " << first->pass << " index " << first->index << " with its tip at ("
      << first->tip.x() << ", " << first->tip.y() << ", " << first->tip.z() << "): a program would drive the body, "
      << "shank or holder into the part; plan as motion (the default never cuts them) or change the tool";
  throw InputError(msg.str());
}

}  // namespace

PostOutcome write_post_output(const Toolpath& path, const Cutter& cutter, const std::string& format, const PostArgs& args,
                              const std::string& out) {
  refuse_body_collisions(path);
  if (format == "apt") {
    write_file_atomically(out, toolpath_to_apt(path, cutter, args.apt));
    return {};
  }
  if (format != "gcode" || !args.machine) throw InputError("not a post-processor format: '" + format + "' (apt or gcode)");
  GcodeReport r;  // the program streamed into the file as it is made: never held whole
  write_file_atomically(out, [&](std::ostream& o) { r = write_gcode(path, cutter, *args.machine, args.gcode, o); });
  std::ostringstream s;
  s << r.blocks_written << " blocks written, " << r.blocks_added << " added by subdividing cut blocks; largest deviation "
    << "from the planned motion under joint-linear interpolation: tip " << r.largest_tip_deviation_mm << " mm, axis "
    << r.largest_axis_deviation_deg << " deg (tolerances " << args.gcode.linearisation_tolerance_mm << " mm, "
    << args.gcode.axis_tolerance_deg << " deg); " << r.segment_splits << " segment splits, " << r.warnings.size()
    << " warnings";
  return {s.str(), r.warnings};
}

void print_post_outcome(const PostOutcome& outcome, const std::string& command, bool quiet, std::ostream& out,
                        std::ostream& err) {
  for (const std::string& w : outcome.warnings) err << command << ": warning: " << w << "\n";
  if (!quiet && !outcome.summary.empty()) out << command << ": " << outcome.summary << "\n";
}

}  // namespace vcrf::cli
