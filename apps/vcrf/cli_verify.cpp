// vcrf verify: checks a toolpath against a surface and a cutter with the independent verifier, and
// with --simulate also simulates the machined surface (scallops and gouges between positions).
#include <cstdio>
#include <iostream>
#include <map>

#include "cli_common.h"
#include "io/atomic_file.h"
#include "commands.h"
#include "progress_display.h"
#include "vcrf/error.h"
#include "vcrf/simulate.h"
#include "vcrf/toolpath_io.h"
#include "vcrf/verifier.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf verify --toolpath FILE [--surface NAME|FILE] [--cutter torus|bullnose] [--ro MM] [--ri MM]
                   [--body-face MM] [--body-length MM] [--shank D,L] [--holder D,L]
                   [--tolerance MM] [--sample-spacing MM] [--bound-slack MM] [--positions-only]
                   [--simulate [--grid MM] [--sub-steps N] [--map FILE.csv] [--scallop MM]]

Checks a toolpath (CSV or JSON) against the surface and the cutter solid, without the planner's ray
code: dense sampling around each pose, refinement of the worst point, exact penetration depth, and
for a part of faces an exhaustive search that proves no point deeper than the one found plus
--bound-slack (default a tenth of the tolerance) is left (docs/verifier.md, "Exhaustive search").
Every cut position is checked, and p1 and p2 must lie on the surface and on the tool. The motion is
checked too: every move between consecutive rows of one pass and every move to or from a link row
(retract, rapid, approach), as planned: tip linear, axis interpolated linearly and renormalised,
measured at sub-steps that move no point of the cutter more than half the sample spacing, refined
around the deepest (docs/verifier.md). Every row and move is also checked against the cutter's body,
shank and holder (coaxial cylinders, docs/cutters.md): any part point inside one is a collision.
Exits 1 if a position or a move gouges deeper than the tolerance, a contact is off by more than it,
the body meets the part, or the toolpath has no cut row (nothing to check).
--positions-only: positions only, as before (the motion is not checked, nor the simulation judged).

--simulate also sweeps the tool along each pass (tip and axis interpolated linearly between
consecutive cut positions) and measures, on an XY grid, the lowest point of the swept solid above the
design surface: the largest scallop (material left, in the region between the first and last pass)
and the largest gouge, with where they are, over the whole part and away from its edges
(docs/simulation.md). A simulated gouge deeper than the tolerance in the machined region also fails
the verdict (exit 1), unless --positions-only. --map writes the height map as CSV. --scallop H also
judges the largest scallop away from the part's edges against the target H (docs/scallop.md): a
larger one fails the verdict.)";

/// The largest surface_z - envelope_z over the grid points of the machined region (-inf if none).
MapExtreme covered_gouge(const HeightMap& map) {
  MapExtreme worst;
  for (int j = 0; j < map.ny; ++j)
    for (int i = 0; i < map.nx; ++i) {
      const std::size_t k = map.at(i, j);
      const double gouge = -map.height(k);
      if (map.covered[k] && gouge > worst.mm) worst = MapExtreme{gouge, Vec2(map.x(i), map.y(j)), map.pass[k]};
    }
  return worst;
}

/// "scallop target: PASSED|FAILED ..." for the largest scallop at least the edge margin inside the part.
std::string scallop_verdict(const SimulationReport& r, double target_mm) {
  char line[256];
  if (!r.interior_scallop.found()) {
    std::snprintf(line, sizeof line, "scallop target %g mm: FAILED: no machined grid point lies %g mm inside the part\n",
                  target_mm, r.edge_margin_mm);
    return line;
  }
  const bool held = r.interior_scallop.mm <= target_mm;
  std::snprintf(line, sizeof line, "scallop target %g mm: %s: largest scallop %.6f mm at least %g mm inside the part (%.0f %% of the target)\n",
                target_mm, held ? "PASSED" : "FAILED", r.interior_scallop.mm, r.edge_margin_mm,
                100 * r.interior_scallop.mm / target_mm);
  return line;
}

/// Warns when the toolpath's provenance names other tool-body options than the check uses: a path
/// planned for a short holder and checked without one proves nothing about that holder.
void warn_if_other_body(const Toolpath& path, const BodyArgs& body, const std::string& file, bool quiet) {
  if (quiet) return;
  const std::map<std::string, std::string>& planned = path.provenance.options;
  for (const auto& [name, value] : {std::pair{"body-face", body.body_face}, std::pair{"body-length", body.body_length},
                                    std::pair{"shank", body.shank}, std::pair{"holder", body.holder}}) {
    const auto it = planned.find(name);
    if (it == planned.end() || it->second == value) continue;
    std::cerr << "vcrf: warning: " << file << " was planned with --" << name << " " << it->second
              << ", checked with " << (value.empty() ? "none" : value) << "\n";
  }
}

}  // namespace

int run_verify(const std::vector<std::string>& args) {
  std::string toolpath_file, surface_spec = "convex", map_file;
  CutterArgs cutter_args;
  BodyArgs body_args;
  PartArgs part_args;
  VerifyOptions opt;
  std::string contact_tolerance_text = shortest_decimal(opt.contact_tolerance_mm);
  SimulateOptions sim;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("toolpath", po::value(&toolpath_file)->required(), "toolpath file (CSV or JSON) to check")
      ("surface", po::value(&surface_spec)->default_value(surface_spec),
       "built-in surface name, surface JSON file (Bézier, NURBS or a part of patches), STEP/IGES file, or mesh "
       "file (checked on its triangles)");
  add_part_options(desc, part_args);
  add_cutter_options(desc, cutter_args);
  add_body_options(desc, body_args);
  desc.add_options()
      ("tolerance", decimal_value(&opt.tolerance_mm), "largest gouge and contact error accepted, mm")
      ("contact-tolerance", po::value(&contact_tolerance_text)->default_value(contact_tolerance_text),
       "largest contact error accepted, mm, if not --tolerance (negative); or auto: --tolerance plus the mesh's "
       "deviation from its smooth model, the gap a plan with --mesh-model smooth leaves (vcrf plan prints it)")
      ("sample-spacing", decimal_value(&opt.sample_spacing_mm),
       "spacing of the verifier's dense surface samples, mm")
      ("bound-slack", decimal_value(&opt.depth_bound_slack_mm),
       "parts of faces: the exhaustive search proves each position's depth to within this, mm (negative: a "
       "tenth of --tolerance)")
      ("positions-only", "positions only, as before: do not check the motion between positions")
      ("simulate", "also simulate the machined surface: largest scallop and gouge between positions")
      ("grid", decimal_value(&sim.grid_mm), "--simulate: XY spacing of the height map, mm")
      ("sub-steps", po::value(&sim.sub_steps)->default_value(sim.sub_steps),
       "--simulate: poses sampled per step before the lowest is refined")
      ("map", po::value(&map_file), "--simulate: write the height map to this CSV file")
      ("scallop", po::value<double>(), "--simulate: the scallop target, mm: the largest scallop away from the part's "
       "edges must not exceed it")
      ("quiet,q", "print only PASS or FAIL (the exit code says the same: 0 or 1)");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const bool quiet = vm.count("quiet") > 0;
  if (!map_file.empty()) require_writable(map_file);  // before the verification's minutes
  const Cutter cutter = cutter_args.cutter();
  opt.body = body_args.body(cutter);
  const Part part = load_part(surface_spec, part_args, quiet);
  std::string contact_note;
  opt.contact_tolerance_mm = contact_tolerance(contact_tolerance_text, part, opt.tolerance_mm, contact_note);
  const Toolpath path = read_toolpath(toolpath_file);
  check_planned_cutter(path, cutter, toolpath_file);
  warn_if_other_body(path, body_args, toolpath_file, quiet);
  opt.check_motion = vm.count("positions-only") == 0;
  ProgressDisplay verifying("verifying", opt.check_motion ? "rows and moves" : "positions", !quiet);
  opt.progress = [&](std::size_t done, std::size_t total) { verifying.update(done, total); };
  const VerifyReport report =
      verify_toolpath(path, part, cutter, opt);
  verifying.finish();
  bool passed = report.passed;
  std::string simulation_text;
  if (vm.count("scallop") && !vm.count("simulate"))
    throw InputError("--scallop judges the simulated surface: give --simulate too");
  if (vm.count("scallop") && !(vm["scallop"].as<double>() > 0))
    throw InputError("--scallop must be a positive number of mm");
  if (vm.count("simulate") || !map_file.empty()) {
    ProgressDisplay display("simulating", "rows", !quiet);
    const SimulateProgress progress = [&](std::size_t done, std::size_t total) { display.update(done, total); };
    const SimulationReport simulated = simulate_machining(path, part, cutter, sim, progress);
    display.finish();
    if (!map_file.empty()) write_height_map_csv(simulated.map, map_file);
    simulation_text = format_simulation_report(simulated, sim);
    if (!map_file.empty()) simulation_text += "  height map       written to " + map_file + "\n";
    if (vm.count("scallop")) {
      const std::string verdict = scallop_verdict(simulated, vm["scallop"].as<double>());
      if (verdict.find("FAILED") != std::string::npos) passed = false;
      simulation_text += verdict;
    }
    const MapExtreme gouge = covered_gouge(simulated.map);
    if (vm.count("simulate") && opt.check_motion && gouge.mm > opt.tolerance_mm) {
      passed = false;
      simulation_text += "simulation: FAILED: the swept tool gouges " + std::to_string(gouge.mm) +
                         " mm in the machined region, deeper than the tolerance, at x " + std::to_string(gouge.xy.x()) +
                         ", y " + std::to_string(gouge.xy.y()) + " (pass " + std::to_string(gouge.pass) + ")\n";
    }
  }
  if (quiet) std::cout << (passed ? "PASS" : "FAIL") << "\n";
  else std::cout << contact_note << format_verify_report(report, opt) << simulation_text;
  return passed ? kExitOk : kExitCheckFailed;
}

}  // namespace vcrf::cli
