#include "sweep_run.h"

#include <chrono>

#include <set>

#include "plan_args.h"
#include "vcrf/motion.h"
#include "vcrf/planner.h"

namespace vcrf::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void count_positions(const Toolpath& path, SweepOutcome& out) {
  for (const ToolPosition& p : path.positions) {
    if (p.kind != PositionKind::Cut) {
      ++out.lifts;
      continue;
    }
    ++out.positions;
    switch (p.status) {
      case ContactStatus::TwoContacts: ++out.two_contacts; break;
      case ContactStatus::LimitedAtP: ++out.limited_at_p; break;
      case ContactStatus::SingleContact: ++out.single_contact; break;
      case ContactStatus::FlatContact: ++out.flat_contact; break;
      case ContactStatus::NoSurface: ++out.no_surface; break;
      case ContactStatus::Blended: ++out.limited_at_p; break;  // one contact, tilted
      case ContactStatus::BodyCollision: ++out.no_surface; break;  // not cut
      case ContactStatus::Interference: ++out.no_surface; break;   // not cut
      case ContactStatus::Lift:
      case ContactStatus::Link: break;
    }
  }
}

}  // namespace

SweepOutcome run_sweep_case(const SweepRun& run, const Part& part, const PartSurface& surface,
                            const po::variables_map& vm, const SweepSettings& settings, const PlanProgress& progress) {
  PlanArgs plan_args;
  plan_args.options.drop_tolerance_mm = run.drop_tolerance_mm;
  plan_args.options.tilt_tolerance_deg = run.tilt_tolerance_deg;
  plan_args.options.max_tilt_deg = settings.max_tilt_deg;
  plan_args.orientation = settings.orientation;
  plan_args.footprint.side_step = run.side_step;
  plan_args.footprint.forward_step = run.forward_step;
  plan_args.threads = settings.threads;
  const auto footprint = resolve_footprint(vm, plan_args, part.built_in(), part_bounds(part));

  SweepOutcome out;
  out.threads = resolve_thread_count(settings.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const Planner planner(surface, run.cutter, plan_args.options);
  out.index_seconds = seconds_since(t0);
  const auto t_plan = std::chrono::steady_clock::now();
  const Toolpath path = planner.plan(footprint, {settings.threads, progress});
  out.plan_seconds = seconds_since(t_plan);
  count_positions(path, out);

  const auto t1 = std::chrono::steady_clock::now();
  const VerifyReport report = verify_toolpath(path, part, run.cutter, settings.verify);
  out.verify_seconds = seconds_since(t1);
  out.checked = report.checked > 0;
  out.worst_gouge_mm = report.worst_gouge_mm;
  out.passed = report.passed;
  std::set<int> passes;
  for (const ToolPosition& p : path.positions)
    if (p.kind == PositionKind::Cut) passes.insert(p.pass);
  out.passes = static_cast<int>(passes.size());
  out.cutting_length_mm = cutting_length_mm(path);
  if (settings.simulate) {
    const SimulationReport simulated = simulate_machining(path, part, run.cutter, settings.simulation);
    out.simulated = simulated.interior_scallop.found();
    out.simulated_scallop_mm = simulated.interior_scallop.mm;
  }
  return out;
}

}  // namespace vcrf::cli
