// vcrf baselines: for scallop targets, the passes and cutting length each way of placing the passes needs
// on each part, in one process (docs/scallop.md, "Baselines"); a table on screen and JSON to keep.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "baseline_rows.h"
#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "vcrf/ball_side_step.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "vcrf/plan_execution.h"
#include "vcrf/uniform_side_step.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf baselines [--parts NAME,...] [--targets MM,...] [--rows NAME,...] [--sections MM]
                      [--forward-step MM] [--step-tolerance MM] [--y-band Y0,Y1] [--threads N] [--json FILE] [--quick]

For each part and scallop target H, the passes and the cutting length needed to hold H (the ridge between
neighbouring passes, as `vcrf plan --scallop` measures it) by each row, all in this process, with the
wall time of each:
  vertical        (a) the tool kept vertical (max tilt 0.001 deg), scallop-driven side step
  today-uniform   (b) today's orientation at the largest uniform side step that holds H (bracketed from
                      the scallop-driven run's smallest inner step, then bisected to --step-tolerance)
  today-adaptive  (c) today's orientation, scallop-driven side step (plan_motion_for_scallop)
  matched-adaptive (c') the curvature-matched orientation, scallop-driven side step
  widest-adaptive (c*) the part planned with curvature-matched and with paper, the better plan kept
                      (vcrf plan --scallop's default, --orientation widest-strip)
  ball            (d) a ball-end mill of radius Ro + Ri, closed form with the cross-feed curvature
Torus Ro 6.7, Ri 6. Parts: convex, concave, saddle (the paper's surfaces), concave-mesh (45,000 triangles),
convex-strip. --quick: convex-strip, H 0.05, sections 8 mm (a smoke run of every row, under a minute).
Docs: docs/scallop.md, "Baselines".)";

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::vector<double> parse_targets(const std::string& text) {
  std::vector<double> out;
  for (const std::string& t : split_names(text)) {
    std::size_t used = 0;
    double v = NAN;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || !(v > 0) || !std::isfinite(v))
      throw InputError("--targets: '" + t + "' is not a positive number of mm");
    out.push_back(v);
  }
  if (out.empty()) throw InputError("--targets: give at least one target");
  return out;
}

template <class T>
std::vector<T> chosen(const std::vector<T>& all, const std::string& names, const char* option) {
  if (names.empty()) return all;
  std::vector<T> out;
  for (const std::string& name : split_names(names)) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const T& x) { return x.name == name; });
    if (it == all.end()) throw InputError(std::string(option) + ": unknown name '" + name + "' (see vcrf baselines --help)");
    out.push_back(*it);
  }
  return out;
}

/// The steps between neighbouring pass lines, the last one (to the far edge) left out when there are others.
std::vector<double> inner_steps(const std::vector<double>& offsets) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < offsets.size(); ++k) steps.push_back(offsets[k] - offsets[k - 1]);
  if (steps.size() > 1) steps.pop_back();
  return steps;
}

struct Settings {
  std::vector<double> targets{0.05, 0.01};
  std::vector<double> y_band;  ///< empty, or y0, y1: the passes kept between them
  ScallopOptions scallop;
  MotionOptions motion;
  int threads = 0;
};

/// One row on one part at one target. `earlier` holds the rows already run there (by name).
nlohmann::json run_row(const BaselineRow& row, const BaselinePart& part, const PartSurface& surface, double target,
                       const Settings& s, const std::map<std::string, nlohmann::json>& earlier) {
  const Cutter torus{CutterKind::Torus, 6.7, 6.0};
  MotionOptions motion = s.motion;
  motion.boundary = part.boundary;
  if (!s.y_band.empty()) {
    if (!motion.boundary.empty()) throw InputError("--y-band: part " + part.name + " has its own boundary");
    constexpr double kFar = 1e6;  // the band's sides: the part's outline bounds it across
    motion.boundary = {Vec2(-kFar, s.y_band[0]), Vec2(kFar, s.y_band[0]), Vec2(kFar, s.y_band[1]), Vec2(-kFar, s.y_band[1])};
  }
  ScallopOptions scallop = s.scallop;
  scallop.target_mm = target;
  const PlanExecution run{s.threads, {}};
  nlohmann::json j;
  j["part"] = part.name;
  j["target_mm"] = target;
  j["row"] = row.name;
  j["label"] = row.label;
  const auto t0 = Clock::now();
  std::vector<double> offsets;
  if (row.method == BaselineMethod::BallClosedForm) {
    const BallStepReport r = ball_side_steps(surface, motion, torus.ro + torus.ri, target);
    j["passes"] = r.passes;
    j["cutting_length_mm"] = r.cutting_length_mm;
    j["held"] = true;
    j["worst_curvature_per_mm"] = r.curvatures.empty() ? 0 : *std::max_element(r.curvatures.begin(), r.curvatures.end());
    offsets = r.offsets_mm;
  } else {
    const Planner planner(surface, torus, row.plan);
    if (row.method == BaselineMethod::AdaptiveSideStep) {
      std::vector<std::unique_ptr<Planner>> others;
      std::vector<const Planner*> planners{&planner};
      for (const PlanOptions& o : row.alternatives)
        planners.push_back(others.emplace_back(std::make_unique<Planner>(surface, torus, o)).get());
      ScallopReport r;
      (void)plan_motion_for_scallop(planners, surface, torus, motion, scallop, run, nullptr, &r);
      if (!row.alternatives.empty()) j["planner_kept"] = r.planner;
      j["passes"] = r.passes;
      j["cutting_length_mm"] = r.cutting_length_mm;
      j["held"] = r.target_held;
      j["ridge_max_mm"] = r.ridge_max_mm;
      j["ridge_mean_mm"] = r.ridge_mean_mm;
      j["last_strip_mm"] = r.last_strip_mm;
      j["passes_planned"] = r.passes_tried;
      offsets = r.offsets_mm;
    } else {
      double start = 0;
      if (const auto it = earlier.find(row.start_from); it != earlier.end() && it->second.contains("inner_step_min_mm"))
        start = it->second["inner_step_min_mm"].get<double>();
      UniformStepReport r;
      (void)plan_best_uniform_side_step(planner, surface, torus, motion, scallop, start, run, nullptr, &r);
      j["passes"] = r.passes;
      j["cutting_length_mm"] = r.cutting_length_mm;
      j["held"] = r.held;
      j["uniform_step_mm"] = r.step_mm;
      j["uniform_failing_step_mm"] = std::isfinite(r.failing_step_mm) ? nlohmann::json(r.failing_step_mm) : nlohmann::json();
      j["search_start_mm"] = start;
      j["ridge_max_mm"] = r.ridge_max_mm;
      j["ridge_mean_mm"] = r.ridge_mean_mm;
      j["last_strip_mm"] = r.last_strip_mm;
      j["passes_planned"] = r.passes_tried;
      nlohmann::json trials = nlohmann::json::array();
      for (const UniformStepTrial& t : r.trials) trials.push_back({{"step_mm", t.step_mm}, {"held", t.held}, {"ridge_mm", t.ridge_mm}});
      j["uniform_trials"] = trials;
      offsets = r.offsets_mm;
    }
  }
  j["seconds"] = seconds_since(t0);
  j["pass_offsets_mm"] = offsets;
  const std::vector<double> steps = inner_steps(offsets);
  if (!steps.empty()) {
    j["inner_step_min_mm"] = *std::min_element(steps.begin(), steps.end());
    j["inner_step_max_mm"] = *std::max_element(steps.begin(), steps.end());
  }
  return j;
}

std::string number(const nlohmann::json& j, const char* key, const char* format, double scale = 1) {
  if (!j.contains(key) || !j[key].is_number()) return "-";
  char out[32];
  std::snprintf(out, sizeof out, format, j[key].get<double>() * scale);
  return out;
}

void print_header() {
  std::printf("%-13s %5s  %-50s %6s %9s %13s %9s %8s %5s %7s %8s\n", "part", "H mm", "row", "passes", "length m",
              "steps mm", "ridge max", "mean", "held", "planned", "seconds");
}

void print_row(const nlohmann::json& j) {
  std::string steps = "-";
  if (j.contains("uniform_step_mm")) steps = number(j, "uniform_step_mm", "%.2f");
  else if (j.contains("inner_step_min_mm"))
    steps = number(j, "inner_step_min_mm", "%.2f") + ".." + number(j, "inner_step_max_mm", "%.2f");
  std::printf("%-13s %5s  %-50s %6d %9s %13s %9s %8s %5s %7s %8s\n", j["part"].get<std::string>().c_str(),
              number(j, "target_mm", "%.3g").c_str(), j["label"].get<std::string>().c_str(), j["passes"].get<int>(),
              number(j, "cutting_length_mm", "%.2f", 1e-3).c_str(), steps.c_str(), number(j, "ridge_max_mm", "%.4f").c_str(),
              number(j, "ridge_mean_mm", "%.4f").c_str(), j["held"].get<bool>() ? "yes" : "no",
              number(j, "passes_planned", "%.0f").c_str(), number(j, "seconds", "%.1f").c_str());
  std::fflush(stdout);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return out;
}

}  // namespace

int run_baselines(const std::vector<std::string>& args) {
  Settings s;
  std::string parts_text = "convex,concave,saddle,concave-mesh", targets_text = "0.05,0.01", rows_text, json_file, band_text;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("parts", po::value(&parts_text)->default_value(parts_text), "comma-separated parts")
      ("targets", po::value(&targets_text)->default_value(targets_text), "comma-separated scallop targets, mm")
      ("rows", po::value(&rows_text), "comma-separated rows (default: all)")
      ("sections", decimal_value(&s.scallop.section_spacing_mm), "the ridge's cross sections this far apart along a pass, mm")
      ("refine", decimal_value(&s.scallop.refine_spacing_mm), "each peak of the ridge over the sections refined until sections this close, mm (0: none)")
      ("forward-step", decimal_value(&s.motion.forward_step_mm), "between positions along a pass, mm")
      ("step-tolerance", decimal_value(&s.scallop.step_tolerance_mm), "each side-step search stops within this, mm")
      ("threads", po::value(&s.threads)->default_value(s.threads), "threads (0: all)")
      ("json", po::value(&json_file), "also write the results as JSON (replaced atomically after every row)")
      ("y-band", po::value(&band_text), "Y0,Y1: every pass kept between these y (mm), for speed: passes across the whole part, each shorter")
      ("quick", "convex-strip, H 0.05, sections 8 mm (a smoke run)");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  if (s.threads < 0) throw InputError("--threads must be 0 (all) or a positive count");
  if (vm.count("quick")) {
    if (!vm["parts"].defaulted() || !vm["targets"].defaulted() || !vm["sections"].defaulted())
      throw InputError("--quick chooses the part, the target and the sections: give them without it");
    parts_text = "convex-strip", targets_text = "0.05", s.scallop.section_spacing_mm = 8;
  }
  s.targets = parse_targets(targets_text);
  if (!band_text.empty()) {
    s.y_band = parse_targets(band_text);  // positive numbers of mm (the paper parts lie in y 0..150)
    if (s.y_band.size() != 2 || !(s.y_band[0] < s.y_band[1])) throw InputError("--y-band: give Y0,Y1 with Y0 < Y1");
  }
  s.motion.validate();
  s.scallop.validate();
  const std::vector<BaselinePart> parts = chosen(baseline_parts(), parts_text, "--parts");
  const std::vector<BaselineRow> rows = chosen(baseline_rows(), rows_text, "--rows");
  if (!json_file.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(json_file).parent_path();
    if (!std::filesystem::is_directory(folder)) throw InputError("--json: no folder " + folder.string());
  }
  const int threads = resolve_thread_count(s.threads);
  nlohmann::json out;
  out["format"] = "vcrf-baselines";
  out["version"] = 1;
  out["started_utc"] = utc_now();
  out["threads"] = threads;
  out["cutter"] = {{"kind", "torus"}, {"ro_mm", 6.7}, {"ri_mm", 6.0}, {"ball_radius_mm", 12.7}};
  out["options"] = {{"section_spacing_mm", s.scallop.section_spacing_mm}, {"refine_spacing_mm", s.scallop.refine_spacing_mm}, {"forward_step_mm", s.motion.forward_step_mm},
                    {"step_tolerance_mm", s.scallop.step_tolerance_mm}, {"quick", vm.count("quick") > 0}};
  if (!s.y_band.empty()) out["options"]["y_band_mm"] = s.y_band;
  out["results"] = nlohmann::json::array();
  std::printf("vcrf baselines: torus Ro 6.7 Ri 6, sections %s mm, forward step %s mm, side-step tolerance %s mm, %d threads; "
              "length: the tip's path over the cutting segments; steps: the inner side steps (min..max) or the uniform one\n\n",
              shortest_decimal(s.scallop.section_spacing_mm).c_str(), shortest_decimal(s.motion.forward_step_mm).c_str(),
              shortest_decimal(s.scallop.step_tolerance_mm).c_str(), threads);
  print_header();
  const auto t0 = Clock::now();
  for (const BaselinePart& part : parts) {
    const auto t_build = Clock::now();
    const std::unique_ptr<PartSurface> surface = part.surface();
    const double build_s = seconds_since(t_build);
    for (const double target : s.targets) {
      std::map<std::string, nlohmann::json> earlier;
      for (const BaselineRow& row : rows) {
        nlohmann::json j = run_row(row, part, *surface, target, s, earlier);
        j["part_build_seconds"] = build_s;
        print_row(j);
        earlier[row.name] = j;
        out["results"].push_back(std::move(j));
        out["wall_seconds"] = seconds_since(t0);
        if (!json_file.empty()) write_file_atomically(json_file, out.dump(2) + "\n");
      }
    }
  }
  std::printf("\nwall time %.1f s\n", seconds_since(t0));
  return kExitOk;
}

}  // namespace vcrf::cli
