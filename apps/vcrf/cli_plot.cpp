// vcrf plot: the paper's Figure 10 (contacts of chosen passes, histogram of |p1 - p2|) and a heat map
// of the simulated machined surface, as PNG, through the bundled matplotlib script.
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "cli_common.h"
#include "commands.h"
#include "progress_display.h"
#include "python_script.h"
#include "io/atomic_file.h"
#include "io/file_reading.h"
#include "vcrf/error.h"
#include "vcrf/plot_data.h"
#include "vcrf/simulate.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf plot --toolpath FILE --out-dir DIR [--surface NAME|FILE] [--cutter ...] [--ro MM] [--ri MM]
                 [--passes 0,4] [--grid MM] [--no-map]

Writes DIR/contacts.png (p1 and p2 of the chosen passes in the XY plane, and the histogram of the
distance |p1 - p2| over them: the paper's Figure 10) and DIR/height_map.png (the simulated height of
the machined surface above the design, vcrf verify --simulate), with the data beside them as
contacts.csv and height_map.csv. Drawn by vcrf_plot.py (beside the binary, or $VCRF_PLOT_SCRIPT) with
matplotlib (python3 on PATH or /usr/bin/python3, or $VCRF_PYTHON).)";

std::vector<int> parse_passes(const std::string& text) {
  std::vector<int> passes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const int p = std::stoi(item, &used);
      if (used != item.size() || p < 0) throw std::invalid_argument(item);
      passes.push_back(p);
    } catch (const std::exception&) {
      throw InputError("--passes: '" + item + "' is not a pass number (give e.g. 0,4)");
    }
  }
  return passes;
}

/// @throw InputError naming every asked pass that has no cut position in `path`, and the passes it has.
void refuse_missing_passes(const Toolpath& path, const std::vector<int>& passes) {
  std::set<int> present;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut) present.insert(p.pass);
  std::string missing;
  for (int p : passes)
    if (!present.count(p)) missing += (missing.empty() ? "" : ", ") + std::to_string(p);
  if (missing.empty()) return;
  const std::string has = present.empty() ? std::string("none")
                                          : std::to_string(*present.begin()) + " to " + std::to_string(*present.rbegin());
  throw InputError("--passes: the toolpath has no pass " + missing + " (its passes with cuts: " + has + ")");
}

}  // namespace

int run_plot(const std::vector<std::string>& args) {
  std::string toolpath_file, surface_spec = "convex", out_dir, passes_text = "0,4";
  CutterArgs cutter_args;
  PartArgs part_args;
  SimulateOptions sim;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("toolpath", po::value(&toolpath_file)->required(), "toolpath file (CSV or JSON)")
      ("surface", po::value(&surface_spec)->default_value(surface_spec), "built-in surface name, surface JSON file (Bézier, NURBS or a part of patches), STEP/IGES file, or mesh file")
      ("out-dir", po::value(&out_dir)->required(), "directory for the PNG and CSV files (created if missing)")
      ("passes", po::value(&passes_text)->default_value(passes_text), "passes whose contacts are drawn, comma separated");
  add_part_options(desc, part_args);
  add_cutter_options(desc, cutter_args);
  desc.add_options()
      ("grid", decimal_value(&sim.grid_mm), "height map grid, mm")
      ("no-map", "contacts only: no simulation, no heat map")
      ("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const bool quiet = vm.count("quiet") > 0;
  const std::vector<int> passes = parse_passes(passes_text);
  const std::string script = find_plot_script();
  const std::string python = find_python_with_matplotlib();
  const Cutter cutter = cutter_args.cutter();
  const Part part = load_part(surface_spec, part_args, quiet);
  const Toolpath path = read_toolpath(toolpath_file);
  check_planned_cutter(path, cutter, toolpath_file);
  refuse_missing_passes(path, passes);
  if (!vm.count("no-map")) sim.validate();  // before anything is written
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("cannot create output directory '" + out_dir + "': " + describe_file_error(ec));
  const std::filesystem::path dir(out_dir);
  require_writable(dir / "contacts.csv");  // before the simulation's minutes

  const std::string contacts = contacts_to_csv(path, passes);
  if (contacts.find('\n') == contacts.size() - 1)
    throw InputError("no cut position with a contact in passes " + passes_text);
  // Every file is written under a temporary name (the figures by the script) and all are renamed into
  // the directory together once the script has drawn them: a failure or an interrupt leaves it as it was.
  StagedFiles files;
  const std::filesystem::path contacts_csv = files.add(dir / "contacts.csv", contacts);
  std::string map_csv = "-", map_png = "-";
  if (!vm.count("no-map")) {
    ProgressDisplay display("simulating", "rows", !quiet);
    const SimulateProgress progress = [&](std::size_t done, std::size_t total) { display.update(done, total); };
    const SimulationReport r = simulate_machining(path, part, cutter, sim, progress);
    display.finish();
    map_csv = files.add(dir / "height_map.csv", height_map_to_csv(r.map)).string();
    map_png = files.reserve(dir / "height_map.png").string();
  }
  const std::filesystem::path contacts_png = files.reserve(dir / "contacts.png");
  const std::string title = part.name() + ", " + std::filesystem::path(toolpath_file).filename().string();
  const int status = run_program(python, {script, contacts_csv.string(), map_csv, contacts_png.string(), map_png, title}, false);
  if (status != 0) throw InputError(python + " " + script + " failed with status " + std::to_string(status) + ": nothing written to " + out_dir);
  files.commit();
  if (!quiet)
    std::cout << "vcrf plot: wrote " << (dir / "contacts.png").string()
              << (vm.count("no-map") ? "" : " and " + (dir / "height_map.png").string()) << "\n";
  return kExitOk;
}

}  // namespace vcrf::cli
