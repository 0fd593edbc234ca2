// vcrf sweep: plans and verifies every run of a grid of parameters (or one shard of it) and writes one
// CSV row per run; `vcrf sweep merge` joins shards' CSVs. Grid, order, columns: docs/sweep.md.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "progress_display.h"
#include "sweep_run.h"
#include "vcrf/error.h"
#include "vcrf/sweep_shard.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf sweep [--grid FILE.json] [--surface LIST] [--cutter LIST] [--ro LIST] [--ri LIST]
                  [--side-step LIST] [--forward-step LIST] [--drop-tolerance LIST] [--tilt-tolerance LIST]
                  [--shard I/N] [--out FILE] [footprint, planner and verifier options]
       vcrf sweep merge SHARD.csv ... --out FILE [--allow-missing]

Plans and verifies every run of a grid of parameters and writes one CSV row per run: its parameters,
the contact counts, plan and verify times, the worst gouge and the verdict, the passes and the cutting
length, and with --simulate the simulated scallop. Each LIST is comma-separated
("--ri 6,4"); the grid is their Cartesian product, run ids 0..N-1 in the order of the axes above (the
last varies fastest). A grid file holds the same keys as a JSON object of lists; options on the command
line replace the file's. --shard I/N runs only the runs with id % N == I; vcrf sweep merge joins the
shards' files. Exits 1 if any run fails verification. Details: docs/sweep.md.)";

/// The grid: defaults, then the grid file, then each axis given on the command line.
SweepGrid grid_from(const po::variables_map& vm, const std::string& grid_file) {
  SweepGrid grid = default_sweep_grid();
  if (!grid_file.empty()) apply_sweep_grid_json(grid, read_text_file(grid_file, "grid file"), grid_file);
  for (const std::string& key : sweep_axis_keys())
    if (vm.count(key)) set_sweep_axis(grid, key, vm[key].as<std::string>());
  return grid;
}

/// Refuses shared settings before the first run rather than in it. @throw InputError naming the option.
void check_settings(const SweepSettings& s) {
  const auto positive = [](double v, const char* option) {
    if (!std::isfinite(v) || v <= 0) throw InputError(std::string(option) + " must be a positive number");
  };
  positive(s.sample_spacing_mm, "--sample-spacing");
  positive(s.max_tilt_deg, "--max-tilt");
  positive(s.verify.tolerance_mm, "--verify-tolerance");
  positive(s.verify.sample_spacing_mm, "--verify-spacing");
  if (s.threads < 0) throw InputError("--threads must be 0 (one per CPU this process may run on) or a positive count");
}

/// The settings every run shares, as text for the grid id (threads leave the results unchanged).
std::string shared_settings(const po::variables_map& vm, const SweepSettings& settings, const MeshImportOptions& mesh) {
  std::ostringstream text;
  text.precision(17);
  for (const char* extent : {"x-start", "x-end", "y-start", "y-end"}) {
    text << extent << '=';
    if (vm.count(extent)) text << vm[extent].as<double>();
    text << ';';
  }
  text << "sample-spacing=" << settings.sample_spacing_mm << ";max-tilt=" << settings.max_tilt_deg
       << ";verify-tolerance=" << settings.verify.tolerance_mm << ";verify-spacing=" << settings.verify.sample_spacing_mm
       << ";scale=" << mesh.scale << ";mesh-index=" << mesh.mesh_index;
  if (settings.simulate) text << ";simulate-grid=" << settings.simulation.grid_mm;
  if (settings.orientation != "paper") text << ";orientation=" << settings.orientation;  // paper: ids as before
  return text.str();
}

struct LoadedPart {
  Part part;
  std::unique_ptr<PartSurface> surface;
};

/// Every surface of the grid, loaded once up front so that a bad name stops the sweep before any run.
std::map<std::string, LoadedPart> load_parts(const SweepGrid& grid, const PartArgs& part_args,
                                             double spacing_mm, bool quiet) {
  std::map<std::string, LoadedPart> parts;
  for (const std::string& spec : grid.surfaces) {
    if (parts.count(spec)) continue;
    try {
      Part part = load_part(spec, part_args, quiet);
      auto surface = part_surface(part, spacing_mm);
      parts.emplace(spec, LoadedPart{std::move(part), std::move(surface)});
    } catch (const InputError& e) {
      throw InputError("sweep axis 'surface': " + std::string(e.what()));
    }
  }
  return parts;
}

}  // namespace

int run_sweep(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") return run_sweep_merge({args.begin() + 1, args.end()});
  std::string grid_file, shard_text = "0/1", out = "sweep.csv";
  PartArgs part_args;
  SweepSettings settings;
  settings.verify.check_motion = false;  // the sweep compares the paper's positions: positions only, as before (issue 9)
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("grid", po::value(&grid_file), "JSON grid file: {\"surface\": [...], \"ri\": [6, 4], ...} (docs/sweep.md)")
      ("surface", po::value<std::string>(), "surfaces: built-in names (convex, concave, saddle), surface JSON, STEP/IGES or mesh files")
      ("cutter", po::value<std::string>(), "cutter models: torus, bullnose")
      ("ro", po::value<std::string>(), "major radii Ro, mm")
      ("ri", po::value<std::string>(), "minor radii Ri, mm")
      ("side-step", po::value<std::string>(), "distances between passes, mm")
      ("forward-step", po::value<std::string>(), "distances between positions along a pass, mm")
      ("drop-tolerance", po::value<std::string>(), "accuracies of the drop, mm")
      ("tilt-tolerance", po::value<std::string>(), "accuracies of the tilt, degrees")
      ("shard", po::value(&shard_text)->default_value(shard_text), "run only the runs with id % N == I")
      ("out,o", po::value(&out)->default_value(out), "CSV file to write (replaced atomically after every run)")
      ("x-start", po::value<double>(), "footprint extent: first x, mm (default: the paper's, or the part's bounds)")
      ("x-end", po::value<double>(), "footprint extent: last x, mm")
      ("y-start", po::value<double>(), "footprint extent: first y, mm")
      ("y-end", po::value<double>(), "footprint extent: last y, mm")
      ("sample-spacing", decimal_value(&settings.sample_spacing_mm),
       "spacing of the planner's coarse surface samples, mm")
      ("max-tilt", decimal_value(&settings.max_tilt_deg), "largest tilt searched, degrees")
      ("orientation", po::value(&settings.orientation)->default_value(settings.orientation),
       "the planner's orientation policy: paper, across-feed or curvature-matched (vcrf plan --orientation)")
      ("threads", po::value(&settings.threads)->default_value(settings.threads),
       "planner threads per run (0: one per CPU this process may run on)")
      ("verify-tolerance", decimal_value(&settings.verify.tolerance_mm),
       "the verifier's largest accepted gouge and contact error, mm")
      ("verify-spacing", decimal_value(&settings.verify.sample_spacing_mm),
       "the verifier's dense sample spacing, mm")
      ("simulate", po::bool_switch(&settings.simulate), "also simulate each run's machined surface: the "
       "simulated_scallop_mm column (largest scallop at least Ro + Ri inside the part; docs/simulation.md)")
      ("simulate-grid", decimal_value(&settings.simulation.grid_mm), "--simulate: XY spacing of the height map, mm");
  add_part_options(desc, part_args);
  desc.add_options()("quiet,q", "print nothing but errors");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  const bool quiet = vm.count("quiet") > 0;

  const SweepShard shard = parse_sweep_shard(shard_text);
  check_settings(settings);
  const SweepGrid grid = grid_from(vm, grid_file);
  const std::vector<SweepRun> all_runs = expand_sweep_grid(grid);
  const std::vector<SweepRun> runs = runs_in_shard(all_runs, shard);
  const auto parts = load_parts(grid, part_args, settings.sample_spacing_mm, quiet);
  const SweepIdentity sweep{static_cast<int>(all_runs.size()), sweep_grid_id(grid, shared_settings(vm, settings, part_args.load.mesh))};

  const auto t0 = std::chrono::steady_clock::now();
  std::string csv = sweep_csv_header() + "\n";
  // An unwritable --out fails now, not after the first run; an existing one is replaced after the first run.
  require_writable(out);
  if (runs.empty()) write_file_atomically(out, csv);
  ProgressDisplay progress("vcrf sweep", "runs", !quiet);
  int failed = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const SweepRun& run = runs[k];
    const LoadedPart& loaded = parts.at(run.surface);
    progress.update(k, runs.size());
    SweepOutcome outcome;
    try {
      outcome = run_sweep_case(run, loaded.part, *loaded.surface, vm, settings,
                               [&](std::size_t, std::size_t) { progress.update(k, runs.size()); });
    } catch (const InputError& e) {
      throw InputError("run " + std::to_string(run.id) + " (" + run.surface + "): " + e.what());
    }
    if (!outcome.passed) ++failed;
    csv += sweep_csv_row(run, sweep, outcome) + "\n";
    write_file_atomically(out, csv);
  }
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!quiet)
    std::printf("vcrf sweep: %zu of %d runs (shard %d/%d), %zu passed, %d failed verification, %.1f s; written %s\n",
                runs.size(), sweep.grid_runs, shard.index, shard.count, runs.size() - failed, failed, seconds, out.c_str());
  return failed > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace vcrf::cli
