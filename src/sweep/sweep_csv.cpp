#include "vcrf/sweep_csv.h"

#include <charconv>
#include <cstdio>

namespace vcrf {
namespace {

/// The shortest text that reads back as the same double: parameters appear as they were given.
std::string exact(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string timing(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", seconds);
  return buf;
}

}  // namespace

std::string sweep_csv_header() {
  return "run_id,grid_runs,grid_id,surface,cutter,ro,ri,side_step,forward_step,drop_tolerance_mm,tilt_tolerance_deg,"
         "positions,lifts,two_contacts,limited_at_p,single_contact,flat_contact,no_surface,"
         "index_s,plan_s,plan_ms_per_position,verify_s,worst_gouge_mm,verdict,threads,"
         "passes,cutting_length_mm,simulated_scallop_mm";
}

const std::vector<std::string>& sweep_csv_timing_columns() {
  static const std::vector<std::string> columns{"index_s", "plan_s", "plan_ms_per_position", "verify_s"};
  return columns;
}

std::string sweep_csv_row(const SweepRun& run, const SweepIdentity& sweep, const SweepOutcome& o) {
  std::string row = std::to_string(run.id) + "," + std::to_string(sweep.grid_runs) + "," + sweep.grid_id + "," +
                    run.surface + "," +
                    std::string(to_string(run.cutter.kind)) + "," + exact(run.cutter.ro) + "," + exact(run.cutter.ri) +
                    "," + exact(run.side_step) + "," + exact(run.forward_step) + "," + exact(run.drop_tolerance_mm) +
                    "," + exact(run.tilt_tolerance_deg);
  for (int count : {o.positions, o.lifts, o.two_contacts, o.limited_at_p, o.single_contact, o.flat_contact, o.no_surface})
    row += "," + std::to_string(count);
  const double ms_per_position = o.positions > 0 ? o.plan_seconds * 1e3 / o.positions : 0;
  row += "," + timing(o.index_seconds) + "," + timing(o.plan_seconds) + "," + timing(ms_per_position) + "," + timing(o.verify_seconds);
  row += "," + (o.checked ? timing(o.worst_gouge_mm) : std::string());
  row += std::string(",") + (o.passed ? "PASS" : "FAIL") + "," + std::to_string(o.threads);
  row += "," + std::to_string(o.passes) + "," + timing(o.cutting_length_mm) + "," +
         (o.simulated ? timing(o.simulated_scallop_mm) : std::string());
  return row;
}

}  // namespace vcrf
