// The best uniform side step for a scallop target (docs/scallop.md, "Baselines", (b)): a bracketing
// search with bisection on the step, each step's raster judged pair by pair with the scallop search's
// own ridge (simulate/ridge.h) and dropped at its first pair over the target.
#include "vcrf/uniform_side_step.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

#include "motion/motion_steps.h"
#include "simulate/ridge.h"
#include "vcrf/error.h"
#include "vcrf/footprint.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// As the scallop search: the step grows by this while the target holds, before bracketing.
constexpr double kGrowth = 1.1;
/// As the scallop search: the outermost lines this far inside the extent (a line on a straight edge of
/// the boundary is inside or outside by rounding), and the first line moved in by kFirstInsetMm while
/// it cuts nothing (the tool leaning on the part's edge).
constexpr double kEdgeInsetMm = 1e-6;
constexpr double kFirstInsetMm = 0.5;

/// A step's raster as judged: its passes (up to the first failing pair, or all), ridges and verdict.
struct UniformRaster {
  bool held = true;
  std::deque<RefinedPasses> passes;  // stable addresses: the ridge holds pointers to earlier passes
  std::vector<double> offsets;
  double ridge_max = 0, ridge_sum = 0, last_strip = 0;
  int sections = 0;
};

void renumber(RefinedPasses& pass, int number) {
  for (auto& segment : pass.segments)
    for (ToolPosition& p : segment) p.pass = number;
}

class UniformJudge {
 public:
  UniformJudge(const Planner& planner, const PartSurface& part, const Cutter& cutter, const MotionOptions& options,
               const ScallopOptions& scallop, const PlanExecution& run)
      : planner_(planner), part_(part), cutter_(cutter), options_(options), scallop_(scallop), run_{run.threads, {}},
        region_(part, options.boundary), frame_(options.raster_angle_deg) {
    ridge_.section_spacing_mm = scallop.section_spacing_mm;
    ridge_.across_spacing_mm = scallop.across_spacing_mm;
    ridge_.refine_spacing_mm = scallop.refine_spacing_mm;
    ridge_.target_mm = scallop.target_mm;
    ridge_.threads = resolve_thread_count(run.threads);
    ridge_.end_margin_mm = scallop.end_margin_mm;
    ridge_.edge_margin_mm = scallop.edge_margin_mm < 0 ? cutter.ro + cutter.ri : scallop.edge_margin_mm;
    max_step_ = scallop.max_side_step_mm > 0 ? scallop.max_side_step_mm : 2 * (cutter.ro + cutter.ri);
    extent_ = across_extent(region_, frame_);
    if (extent_.hi - extent_.lo > 4 * kEdgeInsetMm) extent_.lo += kEdgeInsetMm, extent_.hi -= kEdgeInsetMm;
    first_line_ = extent_.lo;
    first_ = plan_line(first_line_);
    for (double inset = kFirstInsetMm; first_.segments.empty() && inset <= max_step_ / 2; inset += kFirstInsetMm) {
      first_line_ = std::min(extent_.hi, extent_.lo + inset);
      first_ = plan_line(first_line_);
    }
    if (first_.segments.empty())
      throw InputError("no cutting segment remains near the region's first edge: every station is off the part or on its edge");
    // The last line likewise, moved in from the far edge while it cuts nothing (the scallop search ends
    // where its trials stop cutting the same way): a raster whose last lines cut nothing would leave
    // the strip before them unjudged.
    last_line_ = extent_.hi;
    last_ = plan_line(last_line_);
    for (double inset = kFirstInsetMm; last_.segments.empty() && inset <= max_step_ / 2; inset += kFirstInsetMm) {
      last_line_ = std::max(first_line_, extent_.hi - inset);
      last_ = plan_line(last_line_);
    }
  }

  [[nodiscard]] double max_step() const { return max_step_; }
  [[nodiscard]] int planned() const { return planned_; }

  /// The raster at `step`, judged pair by pair; with `stop_at_failure`, dropped at the first pair over.
  UniformRaster judge(double step, bool stop_at_failure) {
    UniformRaster out;
    const double target = scallop_.target_mm;
    const std::vector<double> lines = first_line_ < last_line_ ? evenly_spaced(first_line_, last_line_, step)
                                                               : std::vector<double>{first_line_};
    for (std::size_t k = 0; k < lines.size(); ++k) {
      RefinedPasses pass = k == 0 ? first_ : k + 1 == lines.size() ? last_ : plan_line(lines[k]);
      if (pass.segments.empty()) continue;  // a line that cuts nothing: its neighbours are paired
      renumber(pass, static_cast<int>(out.passes.size()));
      if (!out.passes.empty()) {
        std::vector<const PassSweep*> earlier;
        for (std::size_t e = 0; e + 1 < out.passes.size(); ++e)
          if (out.offsets.back() - out.offsets[e] < 2 * max_step_) earlier.push_back(&out.passes[e].segments);
        RidgeOptions ridge = ridge_;
        ridge.b_is_last = k + 1 == lines.size();
        RidgeReport r = estimate_ridge(out.passes.back().segments, pass.segments, frame_.n, part_, cutter_, ridge, earlier);
        if (!r.holds(target) && ridge.b_is_last) {
          // The last pass's own strip no step changes: judged without it, reported.
          ridge.b_is_last = false;
          const RidgeReport inner =
              estimate_ridge(out.passes.back().segments, pass.segments, frame_.n, part_, cutter_, ridge, earlier);
          if (inner.holds(target)) out.last_strip = r.max_mm, r = inner;
        }
        out.ridge_max = std::max(out.ridge_max, r.max_mm);
        out.ridge_sum += r.mean_mm * r.sections, out.sections += r.sections;
        if (!r.holds(target)) {
          out.held = false;
          if (stop_at_failure) return out;
        }
      }
      out.offsets.push_back(lines[k]);
      out.passes.push_back(std::move(pass));
    }
    return out;
  }

 private:
  RefinedPasses plan_line(double a) {
    ++planned_;
    RasterLayout layout;
    layout.stations = pass_stations(region_, options_, a, 0);
    if (layout.stations.empty()) return {};
    layout.passes = 1;
    return refine_passes(planner_, region_, layout, options_, run_);
  }

  const Planner& planner_;
  const PartSurface& part_;
  const Cutter& cutter_;
  const MotionOptions& options_;
  const ScallopOptions& scallop_;
  PlanExecution run_;
  PartRegion region_;
  RasterFrame frame_;
  RidgeOptions ridge_;
  AcrossExtent extent_;
  double max_step_ = 0, first_line_ = 0, last_line_ = 0;
  RefinedPasses first_, last_;
  int planned_ = 0;
};

}  // namespace

Toolpath plan_best_uniform_side_step(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                     const MotionOptions& options, const ScallopOptions& scallop, double first_step_mm,
                                     const PlanExecution& run, MotionReport* report, UniformStepReport* uniform_report) {
  options.validate();
  scallop.validate();
  if (!(first_step_mm >= 0) || !std::isfinite(first_step_mm))
    throw InputError("the first uniform step must be a non-negative number of mm (0: half the tool's width)");
  UniformJudge judge(planner, part, cutter, options, scallop, run);
  UniformStepReport out;
  const double lowest = scallop.min_side_step_mm, highest = judge.max_step();
  const auto tried = [&](double step) {
    UniformRaster r = judge.judge(step, true);
    out.trials.push_back({step, r.held, r.ridge_max});
    return r.held;
  };
  double ok = 0, fail = kInf;
  double step = std::clamp(first_step_mm > 0 ? first_step_mm : highest / 2, lowest, highest);
  if (tried(step)) {
    ok = step;
    while (ok < highest) {
      step = std::min(highest, ok * kGrowth);
      if (!tried(step)) {
        fail = step;
        break;
      }
      ok = step;
    }
  } else {
    fail = step;
    while (ok == 0 && fail / 2 >= lowest) {
      step = fail / 2;
      (tried(step) ? ok : fail) = step;
    }
  }
  if (ok > 0)
    while (fail - ok > scallop.step_tolerance_mm) {
      step = 0.5 * (ok + fail);
      (tried(step) ? ok : fail) = step;
    }
  out.held = ok > 0;
  out.step_mm = ok;
  out.failing_step_mm = fail;
  // The toolpath at the step kept (with no step holding, at the smallest tried), judged in full.
  UniformRaster kept = judge.judge(out.held ? ok : fail, false);
  out.ridge_max_mm = kept.ridge_max;
  out.ridge_mean_mm = kept.sections > 0 ? kept.ridge_sum / kept.sections : 0;
  out.last_strip_mm = kept.last_strip;
  out.offsets_mm = kept.offsets;
  RefinedPasses all;
  for (RefinedPasses& p : kept.passes) all.append(std::move(p));
  Toolpath path = link_passes(all, part, cutter, planner.tool_body(), options, report);
  out.passes = static_cast<int>(kept.offsets.size());
  out.cutting_length_mm = cutting_length_mm(path);
  out.passes_tried = judge.planned();
  if (uniform_report) *uniform_report = std::move(out);
  return path;
}

}  // namespace vcrf
