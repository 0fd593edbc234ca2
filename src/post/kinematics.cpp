// Forward and inverse kinematics of the table-table A/C, table-table B/C and head-table B/C families.
//
// Conventions (docs/post-processing.md): rotations are right-handed about +X (A), +Y (B) and +Z (C) of
// the machine, in degrees. A rotary table turning by an angle turns the part by it; the B head turning
// by b turns the spindle by b. With both rotaries at 0 the part frame is the machine frame moved to
// `part_origin_mm`. X Y Z are the spindle gauge point; the tip is `tool_length_mm` from it along the axis.
//
//   table-table:  tip_m = R_T(t) (R_Z(c) (p + o - k) + k - s) + s,        X = tip_m + L z
//                 axis_p = R_Z(-c) R_T(-t) z                              (R_T = R_X for A, R_Y for B)
//   head-table:   tip_m = R_Z(c) (p + o - k) + k,                          X = tip_m + (Lp + L) a_m - Lp z
//                 a_m = R_Y(b) z,  axis_p = R_Z(-c) a_m
//
// with p the tip in the part frame, o the part origin, k a point of the C axis, s a point of the tilt
// axis, L the tool length, Lp the head pivot length. In both, axis_p = R_Z(-c) h(t), where h(t) is the
// tool axis seen from the C table before it turns: its z is cos t, so t = +-atan2(|axis_p xy|, axis_p z),
// and c = angle(h(t) xy) - angle(axis_p xy).
#include "vcrf/post/kinematics.h"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace vcrf {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

Eigen::Matrix3d rotation(const Vec3& about, double angle_rad) { return Eigen::AngleAxisd(angle_rad, about).toRotationMatrix(); }

Eigen::Matrix3d rotate_z(double angle_rad) { return rotation(Vec3::UnitZ(), angle_rad); }

bool is_table_table(const Machine& m) { return m.family != KinematicFamily::HeadTableBC; }

/// The tilting table's axis direction (table-table only).
Vec3 tilt_axis_direction(const Machine& m) {
  return m.family == KinematicFamily::TableTableAC ? Vec3::UnitX() : Vec3::UnitY();
}

/// The tool axis seen from the C table before C turns: h(t) in the header comment.
Vec3 c_table_tool_axis(const Machine& m, double tilt_rad) {
  if (is_table_table(m)) return rotation(tilt_axis_direction(m), -tilt_rad) * Vec3::UnitZ();
  return rotation(Vec3::UnitY(), tilt_rad) * Vec3::UnitZ();
}

/// Among c + 360° k, the value within `limits` nearest to `previous_deg`, if any.
std::optional<double> nearest_turn_within(double c_deg, double previous_deg, const AxisRange& limits) {
  const double nearest = previous_deg + std::remainder(c_deg - previous_deg, 360.0);
  std::optional<double> best;
  for (int turns = -2; turns <= 2; ++turns) {
    const double candidate = nearest + 360.0 * turns;
    if (limits.contains(candidate) &&
        (!best || std::abs(candidate - previous_deg) < std::abs(*best - previous_deg)))
      best = candidate;
  }
  return best;
}

std::string range_text(const AxisRange& r) {
  std::ostringstream s;
  s << "[" << r.min << ", " << r.max << "]";
  return s.str();
}

}  // namespace

Vec3 machine_tool_axis(const Machine& machine, double tilt_deg) {
  if (is_table_table(machine)) return Vec3::UnitZ();
  return rotation(Vec3::UnitY(), tilt_deg / kDegPerRad) * Vec3::UnitZ();
}

ToolPose forward_kinematics(const Machine& m, const MachineAxes& axes) {
  const double t = axes.tilt_deg / kDegPerRad, c = axes.c_deg / kDegPerRad;
  const Vec3 gauge(axes.x, axes.y, axes.z);
  const Vec3& k = m.c_axis_point_mm;
  ToolPose pose;
  if (is_table_table(m)) {
    const Vec3 tip_m = gauge - m.tool_length_mm * Vec3::UnitZ();
    const Vec3 s = m.tilt_axis_point_mm;
    const Vec3 on_c_table = rotation(tilt_axis_direction(m), -t) * (tip_m - s) + s;
    pose.tip = rotate_z(-c) * (on_c_table - k) + k - m.part_origin_mm;
  } else {
    const Vec3 a_m = machine_tool_axis(m, axes.tilt_deg);
    const Vec3 tip_m = gauge + m.head_pivot_length_mm * Vec3::UnitZ() - (m.head_pivot_length_mm + m.tool_length_mm) * a_m;
    pose.tip = rotate_z(-c) * (tip_m - k) + k - m.part_origin_mm;
  }
  pose.axis = rotate_z(-c) * c_table_tool_axis(m, t);
  return pose;
}

MachineAxes linear_axes_for(const Machine& m, const Vec3& tip, double tilt_deg, double c_deg) {
  const double t = tilt_deg / kDegPerRad, c = c_deg / kDegPerRad;
  const Vec3& k = m.c_axis_point_mm;
  const Vec3 on_c_table = rotate_z(c) * (tip + m.part_origin_mm - k) + k;
  Vec3 gauge;
  if (is_table_table(m)) {
    const Vec3 s = m.tilt_axis_point_mm;
    const Vec3 tip_m = rotation(tilt_axis_direction(m), t) * (on_c_table - s) + s;
    gauge = tip_m + m.tool_length_mm * Vec3::UnitZ();
  } else {
    const Vec3 a_m = machine_tool_axis(m, tilt_deg);
    gauge = on_c_table + (m.head_pivot_length_mm + m.tool_length_mm) * a_m - m.head_pivot_length_mm * Vec3::UnitZ();
  }
  return {gauge.x(), gauge.y(), gauge.z(), tilt_deg, c_deg};
}

InverseKinematicsResult inverse_kinematics(const Machine& m, const ToolPose& pose, const MachineAxes& previous) {
  const Vec3 a = pose.axis.normalized();
  const double horizontal = std::hypot(a.x(), a.y());
  const double tilt = std::atan2(horizontal, a.z());  // 0..pi, well conditioned near the C axis
  InverseKinematicsResult result;
  result.singular = std::sin(tilt) < kCAxisSingularTiltRad;
  const char letter = tilt_axis_letter(m.family);
  std::ostringstream why;
  double best_cost = INFINITY;
  const std::array<double, 2> tilts = {tilt, -tilt};
  for (const double t : tilts) {
    const double t_deg = t * kDegPerRad;
    if (!m.limits.tilt.contains(t_deg)) {
      why << (why.tellp() > 0 ? "; " : "") << letter << " = " << t_deg << " deg is outside " << range_text(m.limits.tilt);
      continue;
    }
    double c_deg = previous.c_deg;  // singular: C is undefined, keep it (no spin)
    if (!result.singular) {
      const Vec3 h = c_table_tool_axis(m, t);
      const double c_raw = (std::atan2(h.y(), h.x()) - std::atan2(a.y(), a.x())) * kDegPerRad;
      const std::optional<double> c = nearest_turn_within(c_raw, previous.c_deg, m.limits.c);
      if (!c) {
        why << (why.tellp() > 0 ? "; " : "") << letter << " = " << t_deg << " deg needs C = "
            << std::remainder(c_raw, 360.0) << " deg (+ k 360), outside " << range_text(m.limits.c);
        continue;
      }
      c_deg = *c;
    } else if (!m.limits.c.contains(c_deg)) {
      continue;
    }
    const double cost = std::abs(t_deg - previous.tilt_deg) + std::abs(c_deg - previous.c_deg);
    if (cost < best_cost) {
      best_cost = cost;
      result.axes = linear_axes_for(m, pose.tip, t_deg, c_deg);
    }
  }
  if (!result.axes) result.failure = "no rotary solution within the limits: " + why.str();
  return result;
}

RotarySolution positive_tilt_solution(const Machine& m, const Vec3& axis) {
  const Vec3 a = axis.normalized();
  const double tilt = std::atan2(std::hypot(a.x(), a.y()), a.z());
  RotarySolution s;
  s.tilt_deg = tilt * kDegPerRad;
  s.singular = std::sin(tilt) < kCAxisSingularTiltRad;
  if (!s.singular) {
    const Vec3 h = c_table_tool_axis(m, tilt);
    s.c_deg = std::remainder((std::atan2(h.y(), h.x()) - std::atan2(a.y(), a.x())) * kDegPerRad, 360.0);
  }
  return s;
}

std::optional<std::string> linear_limit_violation(const Machine& m, const MachineAxes& axes) {
  const std::array<std::pair<char, std::pair<double, AxisRange>>, 3> linear = {
      {{'X', {axes.x, m.limits.x}}, {'Y', {axes.y, m.limits.y}}, {'Z', {axes.z, m.limits.z}}}};
  for (const auto& [letter, value_range] : linear) {
    const auto& [value, r] = value_range;
    if (!r.contains(value)) {
      std::ostringstream s;
      s << letter << " = " << value << " mm is outside the " << letter << " limits " << range_text(r);
      return s.str();
    }
  }
  return std::nullopt;
}

}  // namespace vcrf
