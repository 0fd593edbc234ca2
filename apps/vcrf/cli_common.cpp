#include "cli_common.h"


#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "io/file_reading.h"
#include "vcrf/error.h"
#include "vcrf/planner_surface.h"
#include "vcrf/smoothed_mesh_surface.h"

namespace vcrf::cli {
namespace {

/// The largest Ro or Ri accepted on the command line, mm (a 20 m cutter).
constexpr double kMaxCutterRadiusMm = 1e4;

}  // namespace

Cutter CutterArgs::cutter() const {
  Cutter c{cutter_kind_from_string(kind), ro, ri};
  c.validate();
  // Radii of kilometres are a typing error; they would otherwise surface as "footprint entirely off the
  // surface" or as overflowing sample counts.
  if (ro > kMaxCutterRadiusMm || ri > kMaxCutterRadiusMm) {
    std::ostringstream msg;
    msg << "cutter radii above " << kMaxCutterRadiusMm << " mm are refused (Ro = " << ro << ", Ri = " << ri << ")";
    throw InputError(msg.str());
  }
  return c;
}

std::string shortest_decimal(double v) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof(text), v);  // shortest round trip
  return std::string(text, written.ptr);
}

po::typed_value<double>* decimal_value(double* target) {
  return po::value(target)->default_value(*target, shortest_decimal(*target));
}

void warn_if_tool_larger(const Part& part, const Box3& bounds, const Cutter& cutter, bool quiet) {
  const double diameter = 2 * (cutter.ro + cutter.ri);
  const Vec3 size = bounds.max - bounds.min;
  if (quiet || !(size.x() < diameter && size.y() < diameter)) return;
  const auto mm = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return std::string(text);
  };
  std::cerr << "vcrf: warning: " << part.name() << ": the tool (diameter " << shortest_decimal(diameter)
            << " mm) is larger than the part (" << mm(size.x()) << " x " << mm(size.y())
            << " mm in XY): most positions rest on the part's edge (not cut, or cut with --positions-only)\n";
}

double smooth_model_deviation(const TriangleMesh& mesh) {
  constexpr double kSpacingMm = 1.0;  // the deviation does not depend on the samples' spacing
  return SmoothedMeshSurface(mesh, kSpacingMm).max_deviation_from_mesh();
}

double contact_tolerance(const std::string& text, const Part& part, double tolerance, std::string& note) {
  if (text == "auto") {
    if (!part.mesh()) {
      note = "contact tolerance auto: " + shortest_decimal(tolerance) + " mm (a patch: --tolerance)\n";
      return tolerance;
    }
    const double deviation = smooth_model_deviation(*part.mesh());
    char line[200];
    std::snprintf(line, sizeof line, "contact tolerance auto: %.3g mm (--tolerance + the mesh's deviation from its smooth model, %.3g mm)\n",
                  tolerance + deviation, deviation);
    note = line;
    return tolerance + deviation;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError("--contact-tolerance must be a number of mm or auto, not '" + text + "'");
  return v;
}

void add_cutter_options(po::options_description& desc, CutterArgs& args) {
  desc.add_options()
      ("cutter", po::value(&args.kind)->default_value(args.kind),
       "cutter model: torus (round-insert: the full torus, inner half included) or bullnose "
       "(solid end mill: torus corner plus a flat bottom of radius Ro)")
      ("ro", po::value(&args.ro)->default_value(args.ro, "6.7"), "major radius Ro, mm (tool axis to insert centre)")
      ("ri", po::value(&args.ri)->default_value(args.ri, "6.0"), "minor radius Ri, mm (the insert)");
}

ToolBody BodyArgs::body(const Cutter& cutter) const {
  ToolBody out;
  if (body_face != "ri") {
    char* end = nullptr;
    const double v = std::strtod(body_face.c_str(), &end);
    if (body_face.empty() || *end != '\0')
      throw InputError("--body-face must be a height in mm above the tip, or ri, not '" + body_face + "'");
    out.body_face_mm = v;
  }
  out.body_length_mm = parse_length_or_inf(body_length, "body-length");
  if (!shank.empty()) out.shank = parse_cylinder_section(shank, "shank");
  if (!holder.empty()) out.holder = parse_cylinder_section(holder, "holder");
  out.validate(cutter);
  return out;
}

void add_body_options(po::options_description& desc, BodyArgs& args) {
  desc.add_options()
      ("body-face", po::value(&args.body_face)->default_value(args.body_face),
       "height of the cutter body's face inside the ring of inserts, mm above the tip, 0 to Ri (ri: at the "
       "insert centres); the part must not reach into the ring above it")
      ("body-length", po::value(&args.body_length)->default_value(args.body_length),
       "length of the body (radius Ro) above the insert centres, mm, or inf (without end)")
      ("shank", po::value(&args.shank), "DIAMETER,LENGTH of the shank standing on the body's top, mm")
      ("holder", po::value(&args.holder), "DIAMETER,LENGTH of the holder standing on the shank's (or body's) top, mm");
}

void add_part_options(po::options_description& desc, PartArgs& args) {
  desc.add_options()
      ("scale", decimal_value(&args.load.mesh.scale),
       "mesh parts: multiply coordinates by this to get mm (25.4 for inches, 1000 for metres); STEP and "
       "IGES parts are converted to mm from the file's own unit")
      ("mesh-index", po::value(&args.load.mesh.mesh_index)->default_value(args.load.mesh.mesh_index),
       "mesh parts: which mesh of a multi-mesh file, from 0 (-1 joins them all)")
      ("faces", po::value(&args.faces)->default_value(args.faces),
       "STEP and IGES parts: the faces to read, by index from 0 in the file's order (e.g. 0,2,5), or all")
      ("read-time-limit", decimal_value(&args.read_time_limit_s),
       "mesh, STEP and IGES parts: seconds the file's reader may take before the file is refused as "
       "taking too long (0: no limit)");
}

PartLoadOptions PartArgs::options() const {
  PartLoadOptions out = load;
  if (!(read_time_limit_s >= 0))
    throw InputError("--read-time-limit must be a number of seconds, 0 or more (0: no limit), not " +
                     shortest_decimal(read_time_limit_s));
  out.mesh.time_limit_s = read_time_limit_s;
  out.cad.time_limit_s = read_time_limit_s;
  out.cad.faces.clear();
  if (faces == "all") return out;
  std::size_t at = 0;
  while (at <= faces.size()) {
    const std::size_t comma = std::min(faces.find(',', at), faces.size());
    const std::string item = faces.substr(at, comma - at);
    int index = -1;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), index);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() || index < 0)
      throw InputError("--faces must be all or face indices from 0 separated by commas (e.g. 0,2,5), not '" + faces + "'");
    out.cad.faces.push_back(index);
    at = comma + 1;
  }
  return out;
}

Part load_part(const std::string& spec, const PartArgs& args, bool quiet) {
  Part part = vcrf::load_part(spec, args.options());
  constexpr std::string_view kWarning = "warning: ";  // how load_part marks a note that is a warning
  if (!quiet)
    for (const std::string& note : part.notes()) {
      if (note.starts_with(kWarning))
        std::cerr << "vcrf: warning: " << spec << ": " << note.substr(kWarning.size()) << "\n";
      else
        std::cerr << "vcrf: " << spec << ": " << note << "\n";
    }
  return part;
}

std::unique_ptr<PartSurface> part_surface(const Part& part, double spacing_mm, const std::string& mesh_model) {
  return planner_surface(part, spacing_mm, mesh_model_from_string(mesh_model));
}

std::string read_text_file(const std::string& file, const std::string& what) {
  return read_whole_file(file, what);
}

bool parse_or_help(const std::vector<std::string>& args, const po::options_description& desc,
                   const std::string& usage, po::variables_map& vm) {
  const po::parsed_options parsed = po::command_line_parser(args).options(desc).style(kOptionStyle).run();
  // Without a positional description boost keeps a stray word as a nameless option and store() drops it
  // silently: "vcrf plan --out a.csv b.csv" would plan to a.csv and say nothing of b.csv.
  for (const std::string& word : po::collect_unrecognized(parsed.options, po::include_positional))
    throw InputError("unexpected argument '" + word + "' (every value needs its option, e.g. --out FILE)");
  po::store(parsed, vm);
  if (vm.count("help")) {
    std::cout << usage << "\n\n" << desc << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace vcrf::cli
