#include "verify/motion.h"

#include <string>

#include "verify/report_building.h"
#include "vcrf/error.h"

namespace vcrf::verify {
namespace {
constexpr double kOppositeAxes = 1e-9;  // |A0 + A1| below this: the interpolated axis would vanish
constexpr double kMotionStepFraction = 0.5;  // sub-step movement <= this x the sample spacing
constexpr double kRefineFraction = 0.1;      // golden-section search to this x the tolerance ...
constexpr double kRefineMovementMaxMm = 1e-4;  // ... at most this movement ...
constexpr double kRefineMovementMinMm = 1e-7;  // ... and at least this one
constexpr int kPieces = 64;                  // sub-step placement: pieces of the move in s
}  // namespace

bool is_checked_move(const ToolPosition& from, const ToolPosition& to) {
  return from.pass == to.pass || is_link(from.kind) || is_link(to.kind);
}

PlannedMove::PlannedMove(const ToolPosition& from, const ToolPosition& to, int from_row)
    : tip0_(from.tip), tip1_(to.tip), axis0_(from.axis), axis1_(to.axis) {
  // (1 - s) A0 + s A1 vanishes for some s only if A1 = -A0 (both unit).
  if ((axis0_ + axis1_).norm() < kOppositeAxes)
    throw InputError("toolpath rows " + std::to_string(from_row) + " (pass " + std::to_string(from.pass) + ", index " +
                     std::to_string(from.index) + ") and " + std::to_string(from_row + 1) + " (pass " +
                     std::to_string(to.pass) + ", index " + std::to_string(to.index) +
                     "): the axis reverses, the motion between them is undefined");
}

double PlannedMove::movement(double s, double t, double core_radius) const {
  const Vec3 as = axis(s), at = axis(t);
  const double angle = std::atan2(as.cross(at).norm(), as.dot(at));
  return (tip(t) - tip(s)).norm() + core_radius * angle;
}

double lowest_tool_z(const Cutter& cutter, const Vec3& tip, const Vec3& axis) {
  const double horizontal = std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
  return tip.z() + cutter.ri * axis.z() - cutter.ro * horizontal - cutter.ri;
}

std::vector<double> sub_step_parameters(const PlannedMove& move, double core_radius, double max_step_mm,
                                        int max_poses) {
  // kPieces uniform pieces in s, each cut into as many equal sub-steps as its movement needs: the axis
  // turns faster mid-move under nlerp, so the sub-steps follow the movement, not s. A sub-step still
  // too long (the rate varies inside a piece) is halved.
  const double whole = move.movement(0, 1, core_radius);
  const int pieces = std::clamp(static_cast<int>(std::ceil(whole / max_step_mm)), 1, std::clamp(max_poses, 1, kPieces));
  std::vector<double> s{0.0};
  for (int j = 0; j < pieces; ++j) {
    const double lo = static_cast<double>(j) / pieces, hi = static_cast<double>(j + 1) / pieces;
    const int steps = static_cast<int>(s.size()) - 1;  // sub-steps so far
    const int free = std::max(1, (max_poses - steps) / (pieces - j));
    const int n = std::clamp(static_cast<int>(std::ceil(move.movement(lo, hi, core_radius) / max_step_mm)), 1, free);
    for (int k = 1; k <= n; ++k) {
      const double a = lo + (hi - lo) * (k - 1) / n, b = k == n ? hi : lo + (hi - lo) * k / n;
      const int still_to_come = (n - k + 1) + (pieces - j - 1);
      if (move.movement(a, b, core_radius) > max_step_mm && static_cast<int>(s.size()) - 1 + still_to_come < max_poses)
        s.push_back((a + b) / 2);
      s.push_back(b);
    }
  }
  return s;
}

double tent_peak(double d_a, double d_b, double m) {
  if (!(std::abs(d_a - d_b) < m)) return std::max(d_a, d_b);
  return (d_a + d_b + m) / 2;
}

MotionSettings motion_settings(const Cutter& cutter, const VerifyOptions& options, double part_top_z) {
  MotionSettings m;
  m.cutter = cutter;
  m.tolerance_mm = options.tolerance_mm;
  m.max_sub_step_mm = kMotionStepFraction * options.sample_spacing_mm;
  m.refine_movement_mm =
      std::clamp(kRefineFraction * options.tolerance_mm, kRefineMovementMinMm, kRefineMovementMaxMm);
  m.part_top_z = part_top_z;
  return m;
}

}  // namespace vcrf::verify
