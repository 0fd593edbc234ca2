// Subdivision of a cut block by bisection of the planned motion.
//
// A sub-block runs from key a to key b, each a parameter s of the planned motion and the machine axes
// written for it. The machine's pose at a fraction l of the sub-block (joints interpolated linearly,
// or with RTCP the tip linear and the rotaries joint-linear) is compared with the planned pose at
// s_a + l (s_b - s_a): the tip distance and the angle between the axes, at l = 0, 1/8, ..., 1. Where
// either exceeds its tolerance the sub-block is halved: the planned pose at the middle s, by inverse
// kinematics, taking of the two solutions (and the turns of C) the one nearest to the joint-linear
// middle, so that the path stays on the segment's continuous solution.
//
// Near the C singularity (the axis within a few hundredths of a degree of C) the C needed can change
// by a large amount within a tiny stretch of the motion: the table turns while the tool hardly moves,
// and bisection in s would never catch up. There the turn is taken at the near-vertical end of the
// sub-block instead: keys at the same s, the same tilt, C stepping between the two ends. Any C is
// nearly right for a near-vertical axis, so the axis stays within 2 |t| of the planned one (|t| is at
// most a quarter of the axis tolerance there), and the tip is exactly on the planned point; the C
// steps are halved until the joint-linear motion of the linear axes between them holds the tip too.
#include "post/block_subdivision.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace vcrf {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Points checked per sub-block: l = 0, 1/8, ..., 1. Joint-linear deviations are smooth in l (one or
/// two bumps per block at these scales), so 9 points see the largest within a few per cent.
constexpr int kCheckIntervals = 8;

/// Halvings allowed per block: up to 2^16 sub-blocks; a block that still fails is reported.
constexpr int kMaxDepth = 16;

/// A sub-block end whose tilt is below this fraction of the axis tolerance may take a C turn in place.
constexpr double kSpinTiltFraction = 0.25;

/// C changes below this (degrees) are never taken in place: bisection handles them.
constexpr double kSpinMinTurnDeg = 1e-3;

struct Key {
  double s = 0;
  MachineAxes axes;
};

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

MachineAxes lerp(const MachineAxes& a, const MachineAxes& b, double l) {
  return {a.x + l * (b.x - a.x), a.y + l * (b.y - a.y), a.z + l * (b.z - a.z),
          a.tilt_deg + l * (b.tilt_deg - a.tilt_deg), a.c_deg + l * (b.c_deg - a.c_deg)};
}

double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

class Subdivider {
 public:
  Subdivider(const Machine& m, const PlannedMove& move, const LinearisationTolerance& tol)
      : m_(m), move_(move), tol_(tol) {}

  void run(const Key& a, const Key& b, int depth) {
    Deviation at_ends;
    const Deviation d = deviation(a, b, at_ends);
    const bool ok = d.tip_mm <= tol_.tip_mm && d.axis_rad <= tol_.axis_rad;
    // Ends off by more than the tolerance (the output's rounding, a pose kept near the singularity)
    // cannot be helped by halving.
    const bool hopeless = at_ends.tip_mm > tol_.tip_mm || at_ends.axis_rad > tol_.axis_rad;
    if (ok || hopeless || depth >= kMaxDepth || !result_.limit_problem.empty()) {
      if (!ok) result_.within = false;
      result_.largest.tip_mm = std::max(result_.largest.tip_mm, d.tip_mm);
      result_.largest.axis_rad = std::max(result_.largest.axis_rad, d.axis_rad);
      result_.records.push_back(b.axes);
      return;
    }
    const Key mid = middle(a, b);
    run(a, mid, depth + 1);
    run(mid, b, depth + 1);
  }

  SubdividedBlock take() { return std::move(result_); }

 private:
  Deviation deviation(const Key& a, const Key& b, Deviation& at_ends) const {
    Deviation d;
    for (int i = 0; i <= kCheckIntervals; ++i) {
      const double l = static_cast<double>(i) / kCheckIntervals;
      const ToolPose machine = interpolated_pose(m_, a.axes, b.axes, l, tol_.rtcp);
      const ToolPose planned = move_.at(a.s + l * (b.s - a.s));
      const double tip = (machine.tip - planned.tip).norm(), axis = angle_between(machine.axis, planned.axis);
      d.tip_mm = std::max(d.tip_mm, tip);
      d.axis_rad = std::max(d.axis_rad, axis);
      if (i == 0 || i == kCheckIntervals)
        at_ends.tip_mm = std::max(at_ends.tip_mm, tip), at_ends.axis_rad = std::max(at_ends.axis_rad, axis);
    }
    return d;
  }

  bool near_vertical(const MachineAxes& a) const {
    return std::abs(a.tilt_deg) / kDegPerRad <= kSpinTiltFraction * tol_.axis_rad;
  }

  /// `a` with C turned to `c_deg`, the tip kept on the planned point at s.
  Key turned(const Key& a, double c_deg) {
    return {a.s, checked(linear_axes_for(m_, move_.at(a.s).tip, a.axes.tilt_deg, c_deg))};
  }

  Key middle(const Key& a, const Key& b) {
    const double turn = b.axes.c_deg - a.axes.c_deg;
    if (a.s == b.s) return turned(a, a.axes.c_deg + 0.5 * turn);  // a turn in place: halve it
    if (std::abs(turn) > kSpinMinTurnDeg) {
      // Near the singularity: turn C at the near-vertical end first.
      if (near_vertical(a.axes)) return turned(a, b.axes.c_deg);
      if (near_vertical(b.axes)) return turned(b, a.axes.c_deg);
    }
    const double s = 0.5 * (a.s + b.s);
    const ToolPose pose = move_.at(s);
    const MachineAxes guess = lerp(a.axes, b.axes, 0.5);
    const RotarySolution r = positive_tilt_solution(m_, pose.axis);
    MachineAxes best = guess;
    double best_cost = INFINITY;
    for (const double sign : {1.0, -1.0}) {
      double c = guess.c_deg;
      if (!r.singular) {
        const double c_raw = sign > 0 ? r.c_deg : r.c_deg + 180.0;
        c = guess.c_deg + std::remainder(c_raw - guess.c_deg, 360.0);
      }
      const double t = sign * r.tilt_deg;
      const double cost = std::abs(t - guess.tilt_deg) + std::abs(c - guess.c_deg);
      if (cost < best_cost) best_cost = cost, best.tilt_deg = t, best.c_deg = c;
    }
    return {s, checked(linear_axes_for(m_, pose.tip, best.tilt_deg, best.c_deg))};
  }

  /// Rounded as written, and checked against the limits (the first problem is kept).
  MachineAxes checked(const MachineAxes& raw) {
    const MachineAxes a = rounded_as_written(m_, raw);
    if (result_.limit_problem.empty()) {
      std::ostringstream why;
      if (!m_.limits.tilt.contains(a.tilt_deg)) why << tilt_axis_letter(m_.family) << " = " << a.tilt_deg << " deg";
      else if (!m_.limits.c.contains(a.c_deg)) why << "C = " << a.c_deg << " deg";
      else if (const auto bad = linear_limit_violation(m_, a)) why << *bad;
      if (why.tellp() > 0) result_.limit_problem = "an intermediate pose is outside the limits: " + why.str();
    }
    return a;
  }

  const Machine& m_;
  const PlannedMove& move_;
  const LinearisationTolerance& tol_;
  SubdividedBlock result_;
};

}  // namespace

ToolPose PlannedMove::at(double s) const {
  const Vec3 axis = from.axis + s * (to.axis - from.axis);
  const double n = axis.norm();
  return {from.tip + s * (to.tip - from.tip), n > 0 ? Vec3(axis / n) : from.axis};
}

ToolPose interpolated_pose(const Machine& m, const MachineAxes& a, const MachineAxes& b, double l, bool rtcp) {
  ToolPose pose = forward_kinematics(m, lerp(a, b, l));
  if (rtcp) {
    const Vec3 ta = forward_kinematics(m, a).tip, tb = forward_kinematics(m, b).tip;
    pose.tip = ta + l * (tb - ta);
  }
  return pose;
}

MachineAxes rounded_as_written(const Machine& m, const MachineAxes& a) {
  return {round_to(a.x, m.linear_decimals), round_to(a.y, m.linear_decimals), round_to(a.z, m.linear_decimals),
          round_to(a.tilt_deg, m.angular_decimals), round_to(a.c_deg, m.angular_decimals)};
}

SubdividedBlock subdivide_block(const Machine& m, const PlannedMove& move, const MachineAxes& from,
                                const MachineAxes& to, const LinearisationTolerance& tolerance) {
  Subdivider s(m, move, tolerance);
  s.run({0.0, from}, {1.0, to}, 0);
  return s.take();
}

}  // namespace vcrf
