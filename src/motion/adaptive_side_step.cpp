// The scallop-driven side step (docs/scallop.md, "Placing the passes"): passes placed one at a time,
// each as far from the one before as the ridge between them allows. Every trial pass goes through the
// same steps as plan_motion (motion/motion_steps.h): stations on its line, planned, clipped to the
// part, refined; its ridge with the previous pass is measured on the two swept passes (simulate/ridge.h).
#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <optional>
#include <tuple>

#include "motion/motion_steps.h"
#include "simulate/ridge.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "iteration_limits.h"

namespace vcrf {
namespace {

/// How much the side step grows while the target still holds, before bracketing.
constexpr double kGrowth = 1.1;
/// False position is kept this fraction of the bracket away from its ends, so the bracket shrinks
/// geometrically whatever the ridge's shape (a safeguarded regula falsi).
constexpr double kSafeguard = 0.2;
/// Pass lines this close across are the same line.
constexpr double kSameLineMm = 1e-9;

struct Trial {
  double step = 0;  ///< from the previous pass's line
  RefinedPasses pass;
  RidgeReport ridge;
  bool own_strip = false;  ///< the pass is on the far edge's line: its own strip was judged too
  [[nodiscard]] bool usable() const { return !pass.segments.empty(); }
};

class PassPlacer {
 public:
  PassPlacer(const Planner& planner, const PartSurface& part, const Cutter& cutter, const MotionOptions& options,
             const ScallopOptions& scallop, const PlanExecution& run)
      : planner_(planner), part_(part), cutter_(cutter), options_(options), scallop_(scallop),
        run_{run.threads, {}}, region_(part, options.boundary), frame_(options.raster_angle_deg) {
    ridge_.section_spacing_mm = scallop.section_spacing_mm;
    ridge_.across_spacing_mm = scallop.across_spacing_mm;
    ridge_.refine_spacing_mm = scallop.refine_spacing_mm;
    ridge_.target_mm = scallop.target_mm;
    ridge_.threads = resolve_thread_count(run.threads);
    ridge_.end_margin_mm = scallop.end_margin_mm;
    ridge_.edge_margin_mm = scallop.edge_margin_mm < 0 ? cutter.ro + cutter.ri : scallop.edge_margin_mm;
  }

  [[nodiscard]] AcrossExtent extent() const { return across_extent(region_, frame_); }

  /// The pass on the line at `a`, numbered `number`, planned, clipped and refined.
  RefinedPasses plan_pass(double a, int number) {
    ++tried_;
    RasterLayout layout;
    layout.stations = pass_stations(region_, options_, a, number);
    if (layout.stations.empty()) return {};
    layout.passes = 1;
    return refine_passes(planner_, region_, layout, options_, run_);
  }

  /// The far edge's line: a pass there is the last.
  void set_last_line(double a) { last_line_ = a; }

  /// The passes placed before the previous one whose tools still reach its strip (set before each search).
  void set_earlier(std::vector<const PassSweep*> earlier) { earlier_ = std::move(earlier); }

  /// The trial `step` beyond `previous` (the pass at `a_previous`), its ridge measured.
  /// A pass on the far edge's line is the last one: its own strip is judged too, unless `own_strip` is false.
  /// Its ridge is judged against `target_mm` (refined between sections only while it may hold).
  Trial trial(const RefinedPasses& previous, double a_previous, double step, int number, double target_mm,
              bool own_strip = true) {
    Trial t{step, plan_pass(a_previous + step, number), {}};
    if (!t.usable()) {
      t.ridge.max_mm = std::numeric_limits<double>::infinity();
      return t;
    }
    t.own_strip = own_strip && a_previous + step >= last_line_ - kSameLineMm;  // nothing after it cuts its strip
    t.ridge = judge(previous, t, target_mm);
    return t;
  }

  /// The ridge between `previous` and the trial's pass, judged against `target_mm` (what is refined
  /// depends on the target: a trial placed for a relaxed target is judged again for the real one).
  [[nodiscard]] RidgeReport judge(const RefinedPasses& previous, const Trial& t, double target_mm) const {
    RidgeOptions ridge = ridge_;
    ridge.target_mm = target_mm;
    ridge.b_is_last = t.own_strip;
    return estimate_ridge(previous.segments, t.pass.segments, frame_.n, part_, cutter_, ridge, earlier_);
  }

  [[nodiscard]] int tried() const { return tried_; }

 private:
  const Planner& planner_;
  const PartSurface& part_;
  const Cutter& cutter_;
  const MotionOptions& options_;
  const ScallopOptions& scallop_;
  PlanExecution run_;  // the caller's threads; no progress per trial pass
  PartRegion region_;
  RasterFrame frame_;
  RidgeOptions ridge_;
  std::vector<const PassSweep*> earlier_;
  double last_line_ = std::numeric_limits<double>::infinity();
  int tried_ = 0;
};

/// The largest step in (0, upper] whose ridge holds the target, to within step_tolerance_mm: grow (or
/// halve) from `guess` until the target is bracketed, then safeguarded false position on ridge - target.
Trial next_pass(PassPlacer& placer, const RefinedPasses& previous, double a_previous, double guess, double upper,
                int number, const ScallopOptions& s, bool& held) {
  const double target = s.target_mm;
  if (upper <= s.min_side_step_mm) {  // no room for a search: the far edge, a hair away
    Trial t = placer.trial(previous, a_previous, upper, number, target);
    if (t.usable() && !t.ridge.holds(target)) held = false;  // (one that cuts nothing ends the passes)
    return t;
  }
  std::optional<Trial> ok, fail;
  Trial t = placer.trial(previous, a_previous, std::min(guess, upper), number, target);
  if (t.ridge.holds(target)) {
    while (t.ridge.holds(target) && t.step < upper) {
      ok = std::move(t);
      t = placer.trial(previous, a_previous, std::min(upper, ok->step * kGrowth), number, target);
    }
    if (t.ridge.holds(target)) return t;  // the largest step allowed holds it
    fail = std::move(t);
  } else {
    while (!t.ridge.holds(target)) {
      fail = std::move(t);
      const double smaller = fail->step / 2;
      if (smaller < s.min_side_step_mm) {
        // The target is out of reach here whatever the step: the ridge at the smallest step is left by
        // something else (a pass's own profile, a blended stretch). Say so, and place the pass as far as
        // keeps the side step's own share within the target on top of that.
        // (The ridge need not grow with the step near a part's edge: the pass placed so may still hold
        // the target, and then it is held.)
        Trial smallest = placer.trial(previous, a_previous, s.min_side_step_mm, number, target);
        if (!smallest.usable()) {  // nothing further cuts: the passes end (short of a pass that cut and failed)
          if (fail->usable()) held = false;
          return smallest;
        }
        if (!std::isfinite(smallest.ridge.max_mm)) {
          held = false;
          return smallest;
        }
        ScallopOptions relaxed = s;
        relaxed.target_mm = smallest.ridge.max_mm + s.target_mm;
        bool ignored = true;
        Trial placed = next_pass(placer, previous, a_previous, guess, upper, number, relaxed, ignored);
        if (placed.usable()) placed.ridge = placer.judge(previous, placed, target);
        if (!placed.ridge.holds(target)) held = false;
        return placed;
      }
      t = placer.trial(previous, a_previous, smaller, number, target);
    }
    ok = std::move(t);
  }
  for (int it = 0; it < kMaxBisectionSteps && fail->step - ok->step > s.step_tolerance_mm; ++it) {
    const double width = fail->step - ok->step;
    double step = ok->step + 0.5 * width;
    const double r_ok = ok->ridge.max_mm, r_fail = fail->ridge.max_mm;
    if (std::isfinite(r_fail) && r_fail > r_ok)
      step = ok->step + std::clamp((target - r_ok) / (r_fail - r_ok), kSafeguard, 1 - kSafeguard) * width;
    // A --scallop-step-tolerance below the spacing of doubles: the bracket cannot be split any more.
    if (!(step > ok->step && step < fail->step)) break;
    Trial m = placer.trial(previous, a_previous, step, number, target);
    (m.ridge.holds(target) ? ok : fail) = std::move(m);
  }
  return std::move(*ok);
}

}  // namespace

void ScallopOptions::validate() const {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(target_mm)) throw InputError("the scallop target must be a positive number of mm");
  if (!positive(step_tolerance_mm)) throw InputError("the side-step tolerance must be a positive number of mm");
  if (!positive(min_side_step_mm)) throw InputError("the smallest side step must be a positive number of mm");
  if (!(max_side_step_mm >= 0) || !std::isfinite(max_side_step_mm))
    throw InputError("the largest side step must be a non-negative number of mm (0: the tool's width)");
  if (!positive(section_spacing_mm)) throw InputError("the ridge's section spacing must be a positive number of mm");
  if (!positive(across_spacing_mm)) throw InputError("the ridge's spacing across must be a positive number of mm");
  if (!(refine_spacing_mm == 0 || refine_spacing_mm >= 1e-3) || !std::isfinite(refine_spacing_mm))
    throw InputError("the ridge's refinement spacing must be 0 (none) or at least 0.001 mm");
  if (!(end_margin_mm >= 0) || !std::isfinite(end_margin_mm))
    throw InputError("the ridge's end margin must be a non-negative number of mm");
  if (!std::isfinite(edge_margin_mm)) throw InputError("the ridge's edge margin must be a finite number of mm");
  if (max_passes < 1) throw InputError("the largest number of passes must be at least 1");
}

double cutting_length_mm(const Toolpath& path) {
  double length = 0;
  for (std::size_t k = 1; k < path.positions.size(); ++k) {
    const ToolPosition &a = path.positions[k - 1], &b = path.positions[k];
    if (a.kind == PositionKind::Cut && b.kind == PositionKind::Cut && a.pass == b.pass) length += (b.tip - a.tip).norm();
  }
  return length;
}

Toolpath plan_motion_for_scallop(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                                 const MotionOptions& options, const ScallopOptions& scallop, const PlanExecution& run,
                                 MotionReport* report, ScallopReport* scallop_report) {
  options.validate();
  scallop.validate();
  PassPlacer placer(planner, part, cutter, options, scallop, run);
  // The outermost lines a hair inside the extent: a line exactly on a straight edge of the boundary
  // polygon is inside or outside it by rounding, station by station.
  constexpr double kEdgeInsetMm = 1e-6;
  AcrossExtent extent = placer.extent();
  if (extent.hi - extent.lo > 4 * kEdgeInsetMm) extent.lo += kEdgeInsetMm, extent.hi -= kEdgeInsetMm;

  const double max_step = scallop.max_side_step_mm > 0 ? scallop.max_side_step_mm : 2 * (cutter.ro + cutter.ri);
  placer.set_last_line(extent.hi);
  ScallopReport out;
  std::deque<RefinedPasses> passes;  // stable addresses: the search holds pointers to earlier passes
  // The first pass on the near edge; where its contacts all lie on the edge (nothing cut), a little inside.
  double a = extent.lo;
  passes.push_back(placer.plan_pass(a, 0));
  // (On the concave surface the tool leans on the edge x = 0 up to about 3 mm in.) Steps of kFirstInsetMm
  // up to half the largest step.
  constexpr double kFirstInsetMm = 0.5;
  // Counted in whole insets and ended at the far edge: with a large --max-side-step (1e300) the inset, a
  // double stepped by 0.5, would stop moving, and the far edge's pass was planned again and again.
  for (long k = 1; passes.back().segments.empty() && static_cast<double>(k) * kFirstInsetMm <= max_step / 2; ++k) {
    a = std::min(extent.hi, extent.lo + static_cast<double>(k) * kFirstInsetMm);
    passes.back() = placer.plan_pass(a, 0);
    if (a == extent.hi) break;  // the far edge is planned: a further inset would plan it again
  }
  if (passes.back().segments.empty())
    throw InputError("no cutting segment remains near the region's first edge: every station is off the part or on its edge");
  out.offsets_mm.push_back(a);

  double guess = max_step / 2;
  double ridge_sum = 0;
  int ridge_sections = 0;
  while (a < extent.hi - kSameLineMm) {
    if (static_cast<int>(passes.size()) >= scallop.max_passes)
      throw InputError("the scallop target " + std::to_string(scallop.target_mm) + " mm needs more than " +
                       std::to_string(scallop.max_passes) + " passes over this part");
    const int number = static_cast<int>(passes.size());
    const double remaining = extent.hi - a;
    // Earlier passes within two tool widths of the previous one: their tools may reach its strip.
    std::vector<const PassSweep*> earlier;
    for (std::size_t k = 0; k + 1 < passes.size(); ++k)
      if (a - out.offsets_mm[k] < 2 * max_step) earlier.push_back(&passes[k].segments);
    placer.set_earlier(std::move(earlier));
    std::optional<Trial> chosen;
    if (remaining <= max_step) {  // the far edge itself, if the ridge with it holds
      Trial edge = placer.trial(passes.back(), a, remaining, number, scallop.target_mm);
      if (edge.usable() && edge.ridge.holds(scallop.target_mm)) chosen = std::move(edge);
      else if (edge.usable()) {
        // What the last pass leaves inside its own strip no step before it changes: if the ridge up to
        // its strip holds, it is the last pass, and its strip is reported.
        Trial inner = placer.trial(passes.back(), a, remaining, number, scallop.target_mm, false);
        if (inner.ridge.holds(scallop.target_mm)) {
          out.last_strip_mm = edge.ridge.max_mm;
          out.target_held = false;
          chosen = std::move(inner);
        }
      }
    }
    if (!chosen)
      chosen = next_pass(placer, passes.back(), a, guess, std::min(max_step, remaining), number, scallop, out.target_held);
    a += chosen->step;
    if (!chosen->usable()) break;  // nothing further cuts: the pass before is the last
    guess = chosen->step;
    out.offsets_mm.push_back(a);
    out.ridges_mm.push_back(chosen->ridge.max_mm);
    out.ridge_max_mm = std::max(out.ridge_max_mm, chosen->ridge.max_mm);
    ridge_sum += chosen->ridge.mean_mm * chosen->ridge.sections;
    ridge_sections += chosen->ridge.sections;
    passes.push_back(std::move(chosen->pass));
  }

  RefinedPasses all;
  for (RefinedPasses& p : passes) all.append(std::move(p));
  Toolpath path = link_passes(all, part, cutter, planner.tool_body(), options, report);
  out.passes = static_cast<int>(out.offsets_mm.size());
  out.passes_tried = placer.tried();
  out.cutting_length_mm = cutting_length_mm(path);
  out.ridge_mean_mm = ridge_sections > 0 ? ridge_sum / ridge_sections : 0;
  if (scallop_report) *scallop_report = std::move(out);
  return path;
}

Toolpath plan_motion_for_scallop(const std::vector<const Planner*>& planners, const PartSurface& part,
                                 const Cutter& cutter, const MotionOptions& options, const ScallopOptions& scallop,
                                 const PlanExecution& run, MotionReport* report, ScallopReport* scallop_report,
                                 std::vector<ScallopCandidate>* candidates) {
  if (planners.empty() || std::find(planners.begin(), planners.end(), nullptr) != planners.end())
    throw InputError("the scallop-driven planner needs at least one planner");
  std::optional<Toolpath> best;
  MotionReport best_motion;
  ScallopReport best_scallop;
  std::exception_ptr first_error;
  if (candidates) candidates->clear();
  for (std::size_t k = 0; k < planners.size(); ++k) {
    MotionReport motion;
    ScallopReport s;
    std::optional<Toolpath> path;
    try {
      path = plan_motion_for_scallop(*planners[k], part, cutter, options, scallop, run, &motion, &s);
    } catch (const InputError&) {
      // This planner cannot plan the part (e.g. no segment at its first edge in its orientation):
      // another may; the first refusal is the answer when none can.
      if (!first_error) first_error = std::current_exception();
      if (candidates) candidates->push_back({0, 0, false, false});
      continue;
    }
    if (candidates) candidates->push_back({s.passes, s.cutting_length_mm, s.target_held, true});
    // One that holds the target; then fewer passes; then the shorter cut; then the planner given first.
    const auto rank = [](const ScallopReport& r) { return std::tuple(r.target_held, -r.passes, -r.cutting_length_mm); };
    if (!best || rank(s) > rank(best_scallop)) {
      best = std::move(path), best_motion = std::move(motion), best_scallop = std::move(s);
      best_scallop.planner = static_cast<int>(k);
    }
  }
  if (!best) std::rethrow_exception(first_error);
  if (report) *report = std::move(best_motion);
  if (scallop_report) *scallop_report = std::move(best_scallop);
  return std::move(*best);
}

}  // namespace vcrf
