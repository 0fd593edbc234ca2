// vcrf bench: named workloads timed in this process, the full-grid baseline beside the default strategy,
// accuracy against a much finer reference, threads, peak memory; a table on screen and JSON to keep.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include "bench_workloads.h"
#include "cli_common.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "progress_display.h"
#include "vcrf/error.h"
#include "vcrf/planner.h"
#include "vcrf/toolpath_io.h"

namespace vcrf::cli {
namespace {

constexpr const char* kUsage = R"(Usage: vcrf bench [--workloads NAME,...] [--repeats N] [--threads N] [--json FILE] [--scaling] [--quick]

Runs named workloads and prints, for each: positions, the median time per position (one thread, and
on --threads threads with the speed-up), samples examined and closed-form evaluations per position, and
the accuracy reached against a much finer reference (max drop and tilt error). On the paper's runs it
also runs the paper-faithful full-grid strategy in the same process and prints the ratio of its time
per position to the default's. Times are medians of --repeats runs (the machine is shared and noisy).
On the workloads timed on one thread it also runs, interleaved in the same process, cold starts
(PlanOptions::warm_starts off: every position from its own samples) and drop-only (the first contact
only, the tool vertical: what a 3-axis drop cutter computes), with their ratios to the default.
Workloads: paper-{convex,concave,saddle}-{torus,bullnose}, mesh-45k, mesh-1m, dense-100k (--quick:
mesh-20k, dense-2k). --scaling runs the series of docs/performance.md instead (mesh size, footprint size,
accuracy asked).)";

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? NAN : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double peak_rss_mb() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? usage.ru_maxrss / 1024.0 : NAN;
}

int cut_count(const std::vector<FootprintPoint>& fp) {
  return static_cast<int>(std::count_if(fp.begin(), fp.end(), [](const FootprintPoint& f) { return f.kind == PositionKind::Cut; }));
}

/// Every stride-th cut position: the subset the reference and the baseline are run on.
std::vector<FootprintPoint> every_nth_cut(const std::vector<FootprintPoint>& fp, int stride) {
  std::vector<FootprintPoint> out;
  int k = 0;
  for (const FootprintPoint& f : fp)
    if (f.kind == PositionKind::Cut && k++ % stride == 0) out.push_back(f);
  return out;
}

struct Accuracy {
  double drop = 0, tilt = 0;  // max abs differences from the reference, mm and degrees
  int status_differs = 0;
};

Accuracy compare(const Toolpath& path, const Toolpath& reference) {
  Accuracy a;
  for (size_t k = 0; k < path.positions.size(); ++k) {
    const ToolPosition &p = path.positions[k], &r = reference.positions[k];
    if (!p.p1 || !r.p1) continue;
    a.drop = std::max(a.drop, std::abs(p.drop_z - r.drop_z));
    a.tilt = std::max(a.tilt, std::abs(p.tilt_deg - r.tilt_deg));
    a.status_differs += p.status != r.status;
  }
  return a;
}

/// Median seconds per position of `repeats` runs of `plan`.
template <class Plan>
double time_per_position(int repeats, size_t positions, Plan plan) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    plan();
    t.push_back(seconds_since(t0) / static_cast<double>(positions));
  }
  return median(t);
}

double samples_per_position(const std::vector<PositionReport>& reports) {
  double n = 0;
  for (const PositionReport& r : reports) n += r.drop_samples + r.circular_samples;
  return n / static_cast<double>(reports.size());
}

double evaluations_per_position(const std::vector<PositionReport>& reports) {
  double n = 0;
  for (const PositionReport& r : reports) n += r.evaluations;
  return n / static_cast<double>(reports.size());
}

Toolpath positions_of(const std::vector<PositionReport>& reports) {
  Toolpath path;
  for (const PositionReport& r : reports) path.positions.push_back(r.position);
  return path;
}

struct BenchSettings {
  int repeats = 3;
  int threads = 0;
  double spacing_mm = 1.0;
  PlanOptions options;
  bool quiet = false;
};

nlohmann::json run_workload(const Workload& w, const BenchSettings& s) {
  nlohmann::json j;
  j["name"] = w.name;
  j["description"] = w.description;
  const auto t_build = Clock::now();
  const std::unique_ptr<PartSurface> surface = w.surface(s.spacing_mm);
  j["surface_build_s"] = seconds_since(t_build);
  const Planner planner(*surface, w.cutter, s.options);
  const int cuts = cut_count(w.footprint);
  const size_t n = w.footprint.size();
  j["positions"] = n;
  j["cut_positions"] = cuts;
  // Big workloads (many positions or a big mesh) are timed once on all threads; the paper runs on one
  // thread (the headline) and on all.
  const bool big = n > 5000 || w.threads_measured == 0;
  const int all = resolve_thread_count(s.threads);
  const int repeats = big ? 1 : s.repeats;

  std::vector<PositionReport> reports;
  Toolpath one;
  double t1 = NAN;
  if (!big) {
    t1 = time_per_position(repeats, n, [&] { one = planner.plan(w.footprint, {1, {}}); });
    j["seconds_per_position_1_thread"] = t1;
  }
  Toolpath many;
  ProgressDisplay progress("vcrf bench " + w.name, "positions", !s.quiet);
  const double tn = time_per_position(repeats, n, [&] {
    reports = planner.plan_reports(w.footprint, {all, [&](size_t d, size_t t) { progress.update(d, t); }});
  });
  progress.finish();
  for (const PositionReport& r : reports) many.positions.push_back(r.position);
  j["threads"] = all;
  j["seconds_per_position"] = tn;
  if (!big) {
    j["speedup_1_to_threads"] = t1 / tn;
    j["identical_for_1_and_threads"] = toolpath_to_csv(one) == toolpath_to_csv(many);
  }
  j["samples_per_position"] = samples_per_position(reports);
  j["evaluations_per_position"] = evaluations_per_position(reports);
  if (!big) {
    // The same footprint, one thread, interleaved run by run: the default (warm starts), cold starts
    // (every position from its own samples) and drop-only (the first contact only, as a 3-axis drop
    // cutter). Ratios are taken within each round, then their median.
    PlanOptions cold_opt = s.options, drop_opt = s.options;
    cold_opt.warm_starts = false;
    drop_opt.drop_only = true;
    const Planner cold(*surface, w.cutter, cold_opt), drops(*surface, w.cutter, drop_opt);
    std::vector<PositionReport> warm_reports, cold_reports, drop_reports;
    std::vector<double> t_warm, t_cold, t_drop, cold_ratio, drop_ratio;
    for (int r = 0; r < s.repeats; ++r) {
      t_warm.push_back(time_per_position(1, n, [&] { warm_reports = planner.plan_reports(w.footprint, {1, {}}); }));
      t_cold.push_back(time_per_position(1, n, [&] { cold_reports = cold.plan_reports(w.footprint, {1, {}}); }));
      t_drop.push_back(time_per_position(1, n, [&] { drop_reports = drops.plan_reports(w.footprint, {1, {}}); }));
      cold_ratio.push_back(t_cold.back() / t_warm.back());
      drop_ratio.push_back(t_warm.back() / t_drop.back());
    }
    const Accuracy warm_vs_cold = compare(positions_of(warm_reports), positions_of(cold_reports));
    j["cold_starts"] = {{"seconds_per_position", median(t_cold)},
                        {"warm_seconds_per_position_same_rounds", median(t_warm)},
                        {"ratio_cold_to_warm", median(cold_ratio)},
                        {"samples_per_position", samples_per_position(cold_reports)},
                        {"evaluations_per_position", evaluations_per_position(cold_reports)},
                        {"max_drop_difference_mm", warm_vs_cold.drop},
                        {"max_tilt_difference_deg", warm_vs_cold.tilt},
                        {"status_differs", warm_vs_cold.status_differs}};
    j["drop_only"] = {{"seconds_per_position", median(t_drop)},
                      {"ratio_full_to_drop_only", median(drop_ratio)},
                      {"samples_per_position", samples_per_position(drop_reports)},
                      {"evaluations_per_position", evaluations_per_position(drop_reports)}};
  }
  int two = 0;
  for (const ToolPosition& p : many.positions) two += p.status == ContactStatus::TwoContacts;
  j["two_contacts"] = two;

  // Accuracy: a subset of the positions against a reference with 4x denser samples and tolerances 1000x
  // tighter (the refined strategy converges, so this is the exact answer to far below the tolerances).
  const std::vector<FootprintPoint> subset = every_nth_cut(w.footprint, std::max(1, cuts / 64));
  const std::unique_ptr<PartSurface> fine = w.surface(s.spacing_mm / 4);
  PlanOptions ref_opt = s.options;
  ref_opt.drop_tolerance_mm *= 1e-3;
  ref_opt.tilt_tolerance_deg *= 1e-3;
  ref_opt.starts_per_search *= 2;
  const Toolpath reference = Planner(*fine, w.cutter, ref_opt).plan(subset, {all, {}});
  const Toolpath default_subset = planner.plan(subset, {all, {}});
  const Accuracy acc = compare(default_subset, reference);
  j["accuracy_positions"] = subset.size();
  j["max_drop_error_mm"] = acc.drop;
  j["max_tilt_error_deg"] = acc.tilt;
  j["status_differs"] = acc.status_differs;

  if (w.baseline) {
    // The paper's scheme, one thread, on the same subset, timed beside the default on that subset.
    PlanOptions grid_opt = s.options;
    grid_opt.strategy = PlanStrategy::FullGrid;
    const Planner baseline(*surface, w.cutter, grid_opt);
    Toolpath grid_path;
    std::vector<double> ratio, t_grid, t_default;
    for (int r = 0; r < s.repeats; ++r) {
      t_grid.push_back(time_per_position(1, subset.size(), [&] { grid_path = baseline.plan(subset, {1, {}}); }));
      t_default.push_back(time_per_position(1, subset.size(), [&] { (void)planner.plan(subset, {1, {}}); }));
      ratio.push_back(t_grid.back() / t_default.back());
    }
    const Accuracy grid_acc = compare(grid_path, reference);
    j["baseline"] = {{"strategy", "full-grid"},
                     {"grid_spacing_mm", 2 * std::sqrt(w.cutter.ri * s.options.drop_tolerance_mm)},
                     {"seconds_per_position", median(t_grid)},
                     {"default_seconds_per_position_same_subset", median(t_default)},
                     {"ratio", median(ratio)},
                     {"max_drop_error_mm", grid_acc.drop},
                     {"max_tilt_error_deg", grid_acc.tilt},
                     {"status_differs", grid_acc.status_differs}};
  }
  j["peak_rss_mb"] = peak_rss_mb();
  return j;
}

void print_header() {
  std::printf("%-22s %7s %9s %9s %5s %6s %8s %8s %9s %9s | %9s %9s %9s %7s | %9s %8s %8s | %8s %8s | %7s\n",
              "workload", "pos", "ms/pos 1t", "ms/pos Nt", "thr", "x1->N", "samples", "evals", "drop err", "tilt err",
              "grid ms", "grid drop", "grid tilt", "ratio", "cold ms", "cold/wrm", "cold evl", "drop us", "full/drp",
              "peak MB");
}

/// One column of a row: `key` of `o` times `scale` in `format`, right-aligned in `width`; "-" where the
/// workload did not measure it (big workloads skip the one-thread run, some have no baseline).
std::string cell(const nlohmann::json& o, const char* key, double scale, int width, const char* format) {
  char number[32] = "-";
  if (o.contains(key) && o[key].is_number()) {
    const double v = o[key].get<double>() * scale;
    if (std::isfinite(v)) std::snprintf(number, sizeof number, format, v);
  }
  char out[48];
  std::snprintf(out, sizeof out, " %*s", width, number);
  return out;
}

void print_row(const nlohmann::json& j) {
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json& b = j.contains("baseline") ? j["baseline"] : none;
  std::string row;
  char head[64];
  std::snprintf(head, sizeof head, "%-22s %7d", j["name"].get<std::string>().c_str(), j["cut_positions"].get<int>());
  row += head;
  row += cell(j, "seconds_per_position_1_thread", 1e3, 9, "%.4f") + cell(j, "seconds_per_position", 1e3, 9, "%.4f");
  row += cell(j, "threads", 1, 5, "%.0f") + cell(j, "speedup_1_to_threads", 1, 6, "%.2f");
  row += cell(j, "samples_per_position", 1, 8, "%.0f") + cell(j, "evaluations_per_position", 1, 8, "%.0f");
  row += cell(j, "max_drop_error_mm", 1, 9, "%.2e") + cell(j, "max_tilt_error_deg", 1, 9, "%.2e") + " |";
  row += cell(b, "seconds_per_position", 1e3, 9, "%.3f") + cell(b, "max_drop_error_mm", 1, 9, "%.2e");
  row += cell(b, "max_tilt_error_deg", 1, 9, "%.2e") + cell(b, "ratio", 1, 7, "%.1f") + " |";
  const nlohmann::json& c = j.contains("cold_starts") ? j["cold_starts"] : none;
  const nlohmann::json& d = j.contains("drop_only") ? j["drop_only"] : none;
  row += cell(c, "seconds_per_position", 1e3, 9, "%.4f") + cell(c, "ratio_cold_to_warm", 1, 8, "%.2f");
  row += cell(c, "evaluations_per_position", 1, 8, "%.0f") + " |";
  row += cell(d, "seconds_per_position", 1e6, 8, "%.1f") + cell(d, "ratio_full_to_drop_only", 1, 8, "%.1f") + " |";
  row += cell(j, "peak_rss_mb", 1, 7, "%.0f");
  std::printf("%s\n", row.c_str());
  std::fflush(stdout);
}

/// The accuracy series: the paper's convex run at drop tolerances 1e-2 .. 1e-6 mm (tilt alike).
void accuracy_series(const BenchSettings& s, nlohmann::json& out) {
  const Workload w = bench_workloads(true).front();
  const auto surface = w.surface(s.spacing_mm);
  const auto fine = w.surface(s.spacing_mm / 4);
  const std::vector<FootprintPoint> subset = every_nth_cut(w.footprint, 12);
  PlanOptions ref_opt = s.options;
  ref_opt.drop_tolerance_mm = 1e-9, ref_opt.tilt_tolerance_deg = 1e-8, ref_opt.starts_per_search = 12;
  const Toolpath reference = Planner(*fine, w.cutter, ref_opt).plan(subset, {0, {}});
  std::printf("\naccuracy asked (%s, one thread)\n%12s %12s %10s %10s %10s %10s\n", w.name.c_str(), "drop tol mm",
              "tilt tol deg", "ms/pos", "evals", "drop err", "tilt err");
  for (double tol : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    PlanOptions opt = s.options;
    opt.drop_tolerance_mm = tol, opt.tilt_tolerance_deg = 10 * tol;
    const Planner planner(*surface, w.cutter, opt);
    std::vector<PositionReport> reports;
    const double t = time_per_position(s.repeats, w.footprint.size(), [&] { reports = planner.plan_reports(w.footprint, {1, {}}); });
    double evals = 0;
    for (const auto& r : reports) evals += r.evaluations;
    const Accuracy a = compare(planner.plan(subset, {0, {}}), reference);
    std::printf("%12.0e %12.0e %10.4f %10.0f %10.2e %10.2e\n", tol, 10 * tol, t * 1e3, evals / reports.size(), a.drop, a.tilt);
    out.push_back({{"drop_tolerance_mm", tol}, {"tilt_tolerance_deg", 10 * tol}, {"seconds_per_position", t},
                   {"evaluations_per_position", evals / reports.size()}, {"max_drop_error_mm", a.drop},
                   {"max_tilt_error_deg", a.tilt}});
  }
}

}  // namespace

int run_bench(const std::vector<std::string>& args) {
  BenchSettings s;
  std::string names, json_file;
  po::options_description desc("Options");
  desc.add_options()("help,h", "show this help")
      ("workloads", po::value(&names), "comma-separated workload names (default: all)")
      ("repeats", po::value(&s.repeats)->default_value(s.repeats), "runs per timing; the median is reported")
      ("threads", po::value(&s.threads)->default_value(s.threads), "threads of the parallel runs (0: all)")
      ("json", po::value(&json_file), "also write the results as JSON (replaced atomically)")
      ("scaling", "run the scaling series (mesh size, footprint size, accuracy asked) instead")
      ("quick", "smaller mesh and dense footprint (a smoke run)")
      ("quiet,q", "no progress display");
  po::variables_map vm;
  if (!parse_or_help(args, desc, kUsage, vm)) return kExitOk;
  if (s.repeats < 1) throw InputError("--repeats must be at least 1");
  if (s.threads < 0) throw InputError("--threads must be 0 (all) or a positive count");
  s.quiet = vm.count("quiet") > 0;
  if (!json_file.empty()) require_writable(json_file);  // refused now, not after minutes of runs
  const bool quick = vm.count("quick") > 0;
  std::vector<Workload> workloads = vm.count("scaling") ? scaling_workloads(quick) : bench_workloads(quick);
  if (!names.empty()) {
    std::vector<Workload> chosen;
    size_t start = 0;
    while (start <= names.size()) {
      const size_t comma = std::min(names.find(',', start), names.size());
      const std::string name = names.substr(start, comma - start);
      const auto it = std::find_if(workloads.begin(), workloads.end(), [&](const Workload& w) { return w.name == name; });
      if (it == workloads.end()) throw InputError("unknown workload '" + name + "' (see vcrf bench --help)");
      chosen.push_back(*it);
      start = comma + 1;
    }
    workloads = chosen;
  }
  nlohmann::json out;
  out["format"] = "vcrf-bench";
  out["version"] = 1;
  out["hardware_threads"] = resolve_thread_count(0);
  out["repeats"] = s.repeats;
  out["workloads"] = nlohmann::json::array();
  std::printf("vcrf bench: medians of %d runs; times per cut-or-lift position; errors against a reference with 4x "
              "denser samples and 1000x tighter tolerances; '-': not measured (big workloads are timed on all threads only, "
              "the grid columns only where the full-grid baseline runs)\n\n", s.repeats);
  print_header();
  for (const Workload& w : workloads) {
    out["workloads"].push_back(run_workload(w, s));
    print_row(out["workloads"].back());
  }
  if (vm.count("scaling")) {
    out["accuracy_series"] = nlohmann::json::array();
    accuracy_series(s, out["accuracy_series"]);
  }
  if (!json_file.empty()) write_file_atomically(json_file, out.dump(2) + "\n");
  return kExitOk;
}

}  // namespace vcrf::cli
