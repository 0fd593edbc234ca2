// vcrf compare: the same footprint planned on a reference part and on others (typically meshes of it
// at several resolutions); per-position differences in drop, tilt and contacts, as a table on screen
// and as CSV.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "plan_args.h"
#include "progress_display.h"
#include "vcrf/error.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf compare --surface REFERENCE --with OTHER [--with OTHER ...] [--csv FILE]
                    [--cutter torus|bullnose] [--ro MM] [--ri MM] [footprint and accuracy options]

Plans the reference's footprint (the paper's for a built-in surface, else its XY bounds) on the
reference and on every --with part (a surface JSON, STEP or IGES part, or a mesh in any format assimp reads), and
reports how far each result is from the reference's: drop, tilt, first and second contacts. For
meshes the table gives the mean edge length and the observed order of convergence between
consecutive --with parts (2 for a difference that shrinks quadratically with the spacing).

The parts must be in the same coordinates. If the --with parts are not, --with-scale, --with-rotate-z
and --with-translate move every one of them into the reference's: p' = Rz(angle) (scale p) + t, the
rotation about the z axis through the origin (a rotation about z keeps a part machinable from above).)";

/// The placement of the --with parts in the reference's coordinates: p' = Rz(rotate_z) (scale p) + translate.
struct Placement {
  double scale = 1;
  double rotate_z_deg = 0;
  std::string translate_text = "0,0,0";
  [[nodiscard]] bool identity() const { return scale == 1 && rotate_z_deg == 0 && translation() == Vec3::Zero(); }
  /// @throw InputError if --with-translate is not three numbers.
  [[nodiscard]] Vec3 translation() const {
    Vec3 t;
    char extra = 0;
    if (std::sscanf(translate_text.c_str(), "%lf,%lf,%lf%c", &t.x(), &t.y(), &t.z(), &extra) != 3 || !t.allFinite())
      throw InputError("--with-translate must be three numbers X,Y,Z in mm, got '" + translate_text + "'");
    return t;
  }
};

/// The placement as a similarity. @throw InputError for a scale that is not positive or a non-finite angle.
Similarity similarity(const Placement& placement) {
  if (!(placement.scale > 0) || !std::isfinite(placement.scale) || !std::isfinite(placement.rotate_z_deg))
    throw InputError("--with-scale must be a positive number and --with-rotate-z a finite angle");
  return Similarity{placement.scale, placement.rotate_z_deg * M_PI / 180, placement.translation()};
}

/// `part` moved by `placement` (vcrf::moved: exactly, whatever the part's kind).
Part placed(const Part& part, const Placement& placement) {
  if (placement.identity()) return part;
  return moved(part, similarity(placement));
}

/// Mean edge length of a mesh, mm (0 for a patch).
double mean_edge(const Part& part) {
  const TriangleMesh* mesh = part.mesh();
  if (!mesh) return 0;
  double sum = 0;
  long n = 0;
  for (const auto& t : mesh->triangles)
    for (int k = 0; k < 3; ++k, ++n) sum += (mesh->vertices[t[k]] - mesh->vertices[t[(k + 1) % 3]]).norm();
  return n > 0 ? sum / n : 0;
}

struct Stat {
  double max = 0, sum = 0;
  int n = 0;
  void add(double v) { max = std::max(max, v), sum += v, ++n; }
  [[nodiscard]] double mean() const { return n > 0 ? sum / n : 0; }
};

struct Differences {
  Stat drop, tilt, tip, p1, p2;
  int status_changes = 0;
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

int run_compare(const std::vector<std::string>& args) {
  std::string reference_spec = "convex", csv_file;
  std::vector<std::string> others;
  CutterArgs cutter_args;
  PartArgs part_args;
  PlanArgs plan_args;
  Placement placement;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("surface", po::value(&reference_spec)->default_value(reference_spec), "the reference part")
      ("with", po::value(&others)->required(), "a part to compare with the reference (repeatable)")
      ("with-scale", decimal_value(&placement.scale), "multiply the --with parts' coordinates by this (after --scale)")
      ("with-rotate-z", decimal_value(&placement.rotate_z_deg),
       "then rotate the --with parts by this angle about the z axis through the origin, degrees (counter-clockwise seen from +z)")
      ("with-translate", po::value(&placement.translate_text)->default_value(placement.translate_text),
       "then move the --with parts by X,Y,Z, mm")
      ("csv", po::value(&csv_file), "write the per-position differences to this CSV file")
      ("quiet,q", "no progress display on the terminal");
  add_part_options(desc, part_args);
  add_cutter_options(desc, cutter_args);
  add_plan_options(desc, plan_args);
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const Cutter cutter = cutter_args.cutter();
  (void)similarity(placement);  // a bad placement is refused before any planning
  if (!csv_file.empty()) require_writable(csv_file);  // so is an unwritable --csv
  settle_sample_spacing(vm, plan_args, cutter);
  // A progress line per input planned, on the terminal only (the table goes to stdout).
  std::unique_ptr<ProgressDisplay> display;
  const auto show = [&](const std::string& name) -> PlanProgress {
    display = std::make_unique<ProgressDisplay>("vcrf compare: planning " + name, "positions", !vm.count("quiet"));
    return [&](std::size_t done, std::size_t total) { display->update(done, total); };
  };

  const Part reference = load_part(reference_spec, part_args, false);
  const auto reference_surface = part_surface(reference, plan_args.sample_spacing_mm, plan_args.mesh_model);
  const auto footprint = resolve_footprint(vm, plan_args, reference.built_in(), part_bounds(reference));
  warn_if_tool_larger(reference, part_bounds(reference), cutter, false);
  int name_width = 34;  // the input column fits the longest name
  for (const std::string& spec : others) name_width = std::max(name_width, static_cast<int>(spec.size()));
  const Toolpath ref_path = Planner(*reference_surface, cutter, plan_args.options).plan(footprint, {plan_args.threads, show(reference.name())});
  display.reset();

  std::string csv = "input,pass,index,fx,fy,d_drop,d_tilt_deg,d_tip,d_p1,d_p2,status_reference,status_input\n";
  std::printf("vcrf compare: reference %s, %s cutter Ro = %g mm, Ri = %g mm, %zu footprint points\n\n",
              reference.name().c_str(), std::string(to_string(cutter.kind)).c_str(), cutter.ro, cutter.ri, footprint.size());
  std::printf("%-*s %10s %10s %10s %10s %10s %10s %10s %10s %8s %6s %6s %8s\n", name_width, "input", "edge mm", "drop max",
              "drop mean", "tilt max", "tilt mean", "tip max", "p1 max", "p2 max", "status", "order", "tip-o", "time s");
  double previous_edge = 0, previous_drop = 0, previous_tip = 0;
  for (const std::string& spec : others) {
    const Part part = placed(load_part(spec, part_args, false), placement);
    const auto t0 = std::chrono::steady_clock::now();
    const auto surface = part_surface(part, plan_args.sample_spacing_mm, plan_args.mesh_model);
    const Toolpath path = Planner(*surface, cutter, plan_args.options).plan(footprint, {plan_args.threads, show(spec)});
    display.reset();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Differences d;
    for (size_t k = 0; k < footprint.size(); ++k) {
      const ToolPosition &a = ref_path.positions[k], &b = path.positions[k];
      if (a.kind != PositionKind::Cut || !a.p1 || !b.p1) continue;
      const double dd = std::abs(a.drop_z - b.drop_z), dt = std::abs(a.tilt_deg - b.tilt_deg);
      const double d1 = (*a.p1 - *b.p1).norm(), dp = (a.tip - b.tip).norm();
      const double d2 = a.p2 && b.p2 ? (*a.p2 - *b.p2).norm() : NAN;
      d.drop.add(dd), d.tilt.add(dt), d.tip.add(dp), d.p1.add(d1);
      if (!std::isnan(d2)) d.p2.add(d2);
      if (a.status != b.status) ++d.status_changes;
      csv += spec + "," + std::to_string(a.pass) + "," + std::to_string(a.index) + "," + fmt(a.footprint.x()) + "," +
             fmt(a.footprint.y()) + "," + fmt(dd) + "," + fmt(dt) + "," + fmt(dp) + "," + fmt(d1) + "," +
             (std::isnan(d2) ? std::string() : fmt(d2)) + "," + std::string(to_string(a.status)) + "," +
             std::string(to_string(b.status)) + "\n";
    }
    const double edge = mean_edge(part);
    const auto order_of = [&](double previous, double now) {
      if (!(previous_edge > 0 && edge > 0 && previous > 0 && now > 0 && previous_edge != edge)) return std::string("-");
      return fmt(std::log(previous / now) / std::log(previous_edge / edge));
    };
    std::printf("%-*s %10s %10s %10s %10s %10s %10s %10s %10s %8d %6s %6s %8.2f\n", name_width, spec.c_str(),
                edge > 0 ? fmt(edge).c_str() : "patch", fmt(d.drop.max).c_str(), fmt(d.drop.mean()).c_str(),
                fmt(d.tilt.max).c_str(), fmt(d.tilt.mean()).c_str(), fmt(d.tip.max).c_str(), fmt(d.p1.max).c_str(),
                fmt(d.p2.max).c_str(), d.status_changes, order_of(previous_drop, d.drop.max).c_str(),
                order_of(previous_tip, d.tip.max).c_str(), seconds);
    previous_edge = edge, previous_drop = d.drop.max, previous_tip = d.tip.max;
  }
  std::printf("\n(drop, tip and contacts in mm, tilt in degrees; drop: the tip's height before tilting; tip: the\n"
              " final tip; status: positions whose contact status differs; order, tip-o: log(previous max / max) /\n"
              " log(previous edge / edge) of the drop and of the tip)\n");
  if (!csv_file.empty()) write_file_atomically(csv_file, csv);
  return kExitOk;
}

}  // namespace vcrf::cli
