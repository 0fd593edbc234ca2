// The verifier's check of the planned motion between two consecutive rows (docs/verifier.md, "Motion").
//
// The motion (docs/motion.md): tip linear, axis interpolated linearly and renormalised (nlerp),
//   tip(s) = (1 - s) T0 + s T1,   axis(s) = ((1 - s) A0 + s A1) / |(1 - s) A0 + s A1|,   s in [0, 1],
// exactly what the simulator's CutRun::pose does.
//
// Why sub-steps bounded by a movement are enough. The depth of a pose is max over surface points X of
// Ri - D(X), D the distance to the cutter's core set K (major circle or disk, verify/penetration.h).
// D(X) is 1-Lipschitz in K for the Hausdorff distance, so if no point of K moves more than m between
// two poses, their depths differ by at most m. Between s and t the tool is translated by
// |tip(t) - tip(s)| and, being symmetric about its axis, turned about the tip by the angle phi between
// axis(s) and axis(t); a point of K lies within r = sqrt(Ri^2 + Ro^2) of the tip, so it moves at most
//   m(s, t) = |tip(t) - tip(s)| + r phi.
// Hence on a sub-step [a, b] with measured depths d_a, d_b and movement m, the depth is at most the
// peak of the tent min(d_a + m (s - a) / (b - a), d_b + m (b - s) / (b - a)): (d_a + d_b + m) / 2 if
// |d_a - d_b| < m, else max(d_a, d_b). Sub-steps are chosen so that m is at most a fraction of the
// verifier's sample spacing (the resolution at which it already resolves the surface around one
// pose); around the deepest sampled poses whose tent could exceed the tolerance a golden-section
// search in s finds the local maximum to a movement of kRefineMovementMm.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/toolpath.h"
#include "vcrf/verifier.h"
#include "iteration_limits.h"

namespace vcrf::verify {

/// The deepest point of the surface inside the cutter at one pose; depth -infinity: no surface in reach.
struct PoseDepth {
  double depth = -std::numeric_limits<double>::infinity();
  Vec3 point{0, 0, 0};
  int face = -1;  ///< index into Part::faces() of `point`; -1: a mesh, or no surface point
};

/// Whether the verifier checks the move from `from` to the row after it, `to`: both rows in the same
/// pass, or either a link row (retract, rapid, approach).
[[nodiscard]] bool is_checked_move(const ToolPosition& from, const ToolPosition& to);

/// The planned motion from one row to the next.
class PlannedMove {
 public:
  /// @throw InputError if the axes are opposite (the interpolated axis passes through zero).
  PlannedMove(const ToolPosition& from, const ToolPosition& to, int from_row);

  [[nodiscard]] Vec3 tip(double s) const { return (1 - s) * tip0_ + s * tip1_; }
  [[nodiscard]] Vec3 axis(double s) const { return ((1 - s) * axis0_ + s * axis1_).normalized(); }

  /// m(s, t): no point of the cutter's core set moves farther between the poses at s and t.
  [[nodiscard]] double movement(double s, double t, double core_radius) const;

 private:
  Vec3 tip0_, tip1_, axis0_, axis1_;
};

/// Lowest z of the cutter solid at a pose: C = tip + Ri axis, the core's lowest point is Ro |axis_xy|
/// below C, and the solid reaches Ri below that (torus and bull-nose alike).
[[nodiscard]] double lowest_tool_z(const Cutter& cutter, const Vec3& tip, const Vec3& axis);

/// sqrt(Ri^2 + Ro^2): no point of the core set is farther from the tip.
[[nodiscard]] inline double core_radius(const Cutter& cutter) { return std::hypot(cutter.ri, cutter.ro); }

/// The sub-step parameters 0 = s_0 < ... < s_n = 1 with m(s_k, s_k+1) <= max_step_mm (uniform, then
/// sub-steps still too long split again), at most max_poses of them (then steps grow beyond max_step).
[[nodiscard]] std::vector<double> sub_step_parameters(const PlannedMove& move, double core_radius, double max_step_mm,
                                                      int max_poses);

/// The largest depth the tent bound allows on a sub-step with end depths d_a, d_b and movement m.
[[nodiscard]] double tent_peak(double d_a, double d_b, double m);

/// What a move check needs besides the depth measure.
struct MotionSettings {
  Cutter cutter;
  double tolerance_mm = 1e-3;
  double max_sub_step_mm = 0.1;  ///< bound of the movement between sub-steps
  double refine_movement_mm = 1e-4;  ///< the golden-section search stops below this movement
  double part_top_z = 0;         ///< highest z of the part: a tool wholly above it cannot gouge
  int max_poses = 20000;         ///< sub-steps per move at most
  int refined_maxima = 3;        ///< sampled local maxima refined per move at most
};

[[nodiscard]] MotionSettings motion_settings(const Cutter& cutter, const VerifyOptions& options, double part_top_z);

/// Golden-section search for the largest f on [lo, hi], whose poses lie within `movement` of each other,
/// until the bracket's movement is below `final_movement`. f records what it measures; the search only
/// steers.
template <class F>
void golden_section_maximum(double lo, double hi, double movement, double final_movement, F&& f) {
  constexpr double kInvPhi = 0.6180339887498949;  // 1 / golden ratio
  if (!(movement > final_movement)) {
    f((lo + hi) / 2);
    return;
  }
  const double per_unit = movement / (hi - lo);
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < kMaxGoldenSectionSteps && (hi - lo) * per_unit > final_movement; ++it) {
    if (f1 >= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
}

/// Checks the move from row `from` to row from + 1 of `path`. depth_of_pose(tip, axis) -> PoseDepth is
/// the verifier's own measure; the depths at the ends may be given (the position checks of cut rows).
template <class DepthOfPose>
MoveCheck check_move(const Toolpath& path, int from, const MotionSettings& settings, std::optional<PoseDepth> at_start,
                     std::optional<PoseDepth> at_end, DepthOfPose&& depth_of_pose) {
  const ToolPosition& a = path.positions[from];
  const ToolPosition& b = path.positions[from + 1];
  const PlannedMove move(a, b, from);
  const double r = core_radius(settings.cutter);
  MoveCheck out;
  out.from = from;
  out.to = from + 1;
  out.from_pass = a.pass;
  out.from_index = a.index;
  out.to_pass = b.pass;
  out.to_index = b.index;

  auto keep = [&](double s, const PoseDepth& d) {
    if (d.depth > out.max_penetration_mm) {
      out.max_penetration_mm = d.depth;
      out.s = s;
      out.worst_point = d.point;
      out.worst_face = d.face;
    }
  };
  // A pose wholly above the part's top cannot gouge: its depth is at most top - lowest (< 0).
  auto measure = [&](double s) {
    const Vec3 tip = move.tip(s), axis = move.axis(s);
    ++out.poses;
    const double lowest = lowest_tool_z(settings.cutter, tip, axis);
    PoseDepth d = lowest > settings.part_top_z ? PoseDepth{settings.part_top_z - lowest, tip, -1} : depth_of_pose(tip, axis);
    keep(s, d);
    return d.depth;
  };

  const std::vector<double> s = sub_step_parameters(move, r, settings.max_sub_step_mm, settings.max_poses);
  const int n = static_cast<int>(s.size()) - 1;
  std::vector<double> depth(s.size()), step(n);
  for (int k = 0; k <= n; ++k) {
    const std::optional<PoseDepth>& known = k == 0 ? at_start : k == n ? at_end : std::optional<PoseDepth>{};
    if (known) {
      keep(s[k], *known);
      depth[k] = known->depth;
    } else {
      depth[k] = measure(s[k]);
    }
  }
  for (int k = 0; k < n; ++k) {
    step[k] = move.movement(s[k], s[k + 1], r);
    out.largest_sub_step_mm = std::max(out.largest_sub_step_mm, step[k]);
  }

  // Sampled local maxima, deepest first; each is refined on [s_k-1, s_k+1] while its tent could beat
  // both the tolerance and what the refinement found so far.
  std::vector<int> maxima;
  for (int k = 0; k <= n; ++k)
    if ((k == 0 || depth[k] >= depth[k - 1]) && (k == n || depth[k] >= depth[k + 1]) && depth[k] > -std::numeric_limits<double>::infinity())
      maxima.push_back(k);
  std::sort(maxima.begin(), maxima.end(), [&](int i, int j) { return depth[i] > depth[j]; });
  int refined = 0;
  for (const int k : maxima) {
    if (refined == settings.refined_maxima) break;
    const double left = k > 0 ? tent_peak(depth[k - 1], depth[k], step[k - 1]) : depth[k];
    const double right = k < n ? tent_peak(depth[k], depth[k + 1], step[k]) : depth[k];
    if (std::max(left, right) <= std::max(settings.tolerance_mm, out.max_penetration_mm)) continue;
    ++refined;
    const double lo = s[std::max(k - 1, 0)], hi = s[std::min(k + 1, n)];
    const double movement = (k > 0 ? step[k - 1] : 0) + (k < n ? step[k] : 0);
    golden_section_maximum(lo, hi, movement, settings.refine_movement_mm, measure);
  }
  out.gouge = out.max_penetration_mm > settings.tolerance_mm;
  return out;
}

}  // namespace vcrf::verify
