#include "verify/report_building.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "vcrf/error.h"

namespace vcrf::verify {
namespace {
constexpr double kAxisUnitTolerance = 1e-9;  // | |axis| - 1 | accepted as a unit axis
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string describe(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf;
}

static void check_options(const VerifyOptions& options) {
  if (!std::isfinite(options.tolerance_mm) || options.tolerance_mm < 0)
    throw InputError("verify tolerance must be a finite number >= 0 mm, got " + std::to_string(options.tolerance_mm));
  if (!std::isfinite(options.contact_tolerance_mm))
    throw InputError("verify contact tolerance must be a finite number of mm (negative: the gouge tolerance)");
  if (!std::isfinite(options.depth_bound_slack_mm))
    throw InputError("verify depth-bound slack must be a finite number of mm (negative: a tenth of the tolerance)");
  if (!std::isfinite(options.sample_spacing_mm) || options.sample_spacing_mm <= 0)
    throw InputError("verify sample spacing must be a finite number > 0 mm, got " +
                     std::to_string(options.sample_spacing_mm));
}

static void check_position(const ToolPosition& pos, int position) {
  const std::string where = "toolpath position " + std::to_string(position) + " (pass " + std::to_string(pos.pass) +
                            ", index " + std::to_string(pos.index) + "): ";
  if (!pos.tip.allFinite()) throw InputError(where + "tip " + describe(pos.tip) + " is not finite");
  if (!pos.axis.allFinite()) throw InputError(where + "axis " + describe(pos.axis) + " is not finite");
  if (!pos.footprint.allFinite() || !std::isfinite(pos.drop_z) || !std::isfinite(pos.tilt_deg))
    throw InputError(where + "footprint, drop_z or tilt_deg is not finite");
  if (pos.p1 && !pos.p1->allFinite()) throw InputError(where + "p1 " + describe(*pos.p1) + " is not finite");
  if (pos.p2 && !pos.p2->allFinite()) throw InputError(where + "p2 " + describe(*pos.p2) + " is not finite");
  const double length = pos.axis.norm();
  if (std::abs(length - 1) > kAxisUnitTolerance) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.12g", length);
    throw InputError(where + "axis " + describe(pos.axis) + " is not a unit vector (length " + buf + ")");
  }
}

void check_inputs(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options) {
  cutter.validate();
  check_options(options);
  for (int i = 0; i < static_cast<int>(path.positions.size()); ++i) check_position(path.positions[i], i);
}

void add_to_report(const PositionCheck& c, VerifyReport& report) {
  if (c.max_penetration_mm > -kInf) ++report.checked;
  report.with_p1 += c.has_p1 ? 1 : 0;
  report.with_p2 += c.has_p2 ? 1 : 0;
  report.gouging += c.gouge ? 1 : 0;
  report.contacts_off += c.contact_off ? 1 : 0;
  report.undecided += c.undecided ? 1 : 0;
  report.bound_cells += c.bound_cells;
  if (c.max_penetration_mm > -kInf && c.depth_bound_mm > -kInf)
    report.worst_bound_gap_mm = std::max(report.worst_bound_gap_mm, c.depth_bound_mm - c.max_penetration_mm);
  if (c.max_penetration_mm > report.worst_gouge_mm) {
    report.worst_gouge_mm = c.max_penetration_mm;
    report.worst_gouge_position = c.position;
    report.worst_gouge_point = c.worst_point;
    report.worst_gouge_face = c.worst_face;
  }
  const double contact_error = std::max({c.p1_surface_mm, c.p1_tool_mm, c.p2_surface_mm, c.p2_tool_mm});
  if ((c.has_p1 || c.has_p2) && (report.worst_contact_position < 0 || contact_error > report.worst_contact_error_mm)) {
    report.worst_contact_error_mm = contact_error;
    report.worst_contact_position = c.position;
  }
}

void settle_verdict(const ToolPosition& pos, const VerifyOptions& options, PositionCheck& c) {
  const double tolerance_mm = options.tolerance_mm;
  const double contact_mm = options.contact_tolerance_mm >= 0 ? options.contact_tolerance_mm : tolerance_mm;
  c.gouge = c.max_penetration_mm > tolerance_mm;
  c.undecided = !c.gouge && c.depth_bound_mm > tolerance_mm;
  c.has_p1 = pos.p1.has_value();
  c.has_p2 = pos.p2.has_value();
  c.contact_off = std::max({c.p1_surface_mm, c.p1_tool_mm, c.p2_surface_mm, c.p2_tool_mm}) > contact_mm;
}

void add_move_to_report(const MoveCheck& move, VerifyReport& report) {
  ++report.moves_checked;
  report.moves_gouging += move.gouge ? 1 : 0;
  report.motion_poses += move.poses;
  report.largest_sub_step_mm = std::max(report.largest_sub_step_mm, move.largest_sub_step_mm);
  if (move.max_penetration_mm > report.worst_motion_gouge_mm) {
    report.worst_motion_gouge_mm = move.max_penetration_mm;
    report.worst_move = static_cast<int>(report.moves.size()) - 1;  // `move` was just appended
  }
}

void settle_report(VerifyReport& report) {
  report.nothing_to_check = report.cut_positions == 0;
  report.passed = !report.nothing_to_check && report.gouging == 0 && report.undecided == 0 && report.contacts_off == 0 &&
                  report.moves_gouging == 0;
}

std::vector<int> checked_moves(const Toolpath& path) {
  std::vector<int> from;
  for (int i = 0; i + 1 < static_cast<int>(path.positions.size()); ++i)
    if (is_checked_move(path.positions[i], path.positions[i + 1])) from.push_back(i);
  return from;
}

}  // namespace vcrf::verify
