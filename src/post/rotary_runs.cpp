// The continuous joint path of a group and its placement within the limits.
//
// Every axis u has two rotary solutions, (t, c) and (-t, c + 180), each up to turns of C. Starting from
// one solution of the first row, the path takes at every next row the solution (and the turn of C)
// nearest in |dt| + |dC| to the row before. That follows the axis continuously: a swing across C = 180
// keeps turning (C runs on past 180), and an axis passing through the C axis lets the tilt change sign
// rather than spinning C by half a turn. The mirror path (-t, c + 180) and the 360 degree shifts of C
// are the only other continuous paths, so a group has 2 x (turns) candidates; the one within the tilt
// and C limits nearest to where the machine is wins. When none holds the whole group, the longest
// prefix any candidate holds is a run and the next run starts at its last row.
#include "post/rotary_runs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace vcrf {
namespace {

/// A continuous path of (tilt, C) over rows, before any 360 degree shift; `free_c` marks the rows with
/// the axis along C, whose C is arbitrary (the path gives them their neighbour's; the limits do not
/// bind them, and they are put within the C limits if a shift takes them out).
struct JointPath {
  std::vector<MachineAxes> rows;
  std::vector<bool> free_c;
  [[nodiscard]] std::size_t size() const { return rows.size(); }
  const MachineAxes& operator[](std::size_t i) const { return rows[i]; }
};

JointPath continuous_path(const Machine& m, std::span<const Vec3> axes, double previous_c) {
  std::vector<RotarySolution> solutions;
  solutions.reserve(axes.size());
  for (const Vec3& a : axes) solutions.push_back(positive_tilt_solution(m, a));
  JointPath joint_path;
  joint_path.rows.resize(axes.size());
  for (const RotarySolution& s : solutions) joint_path.free_c.push_back(s.singular);
  std::vector<MachineAxes>& path = joint_path.rows;
  std::size_t first_tilted = 0;
  while (first_tilted < axes.size() && solutions[first_tilted].singular) ++first_tilted;
  // Rows with the axis along C before the first tilted one take its C: any C is right for them (and
  // a group all along C keeps the machine's C).
  const double start_c = first_tilted < axes.size() ? solutions[first_tilted].c_deg : previous_c;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const RotarySolution& s = solutions[i];
    if (i <= first_tilted) {
      path[i].tilt_deg = s.tilt_deg, path[i].c_deg = start_c;
      continue;
    }
    const MachineAxes& before = path[i - 1];
    if (s.singular) {  // C undefined: keep it; the tilt (|t| < 1e-7 rad) keeps its sign
      path[i].tilt_deg = std::copysign(s.tilt_deg, before.tilt_deg), path[i].c_deg = before.c_deg;
      continue;
    }
    double best_cost = INFINITY;
    for (const double sign : {1.0, -1.0}) {
      const double c_raw = sign > 0 ? s.c_deg : s.c_deg + 180.0;
      const double c = before.c_deg + std::remainder(c_raw - before.c_deg, 360.0);
      const double t = sign * s.tilt_deg;
      const double cost = std::abs(t - before.tilt_deg) + std::abs(c - before.c_deg);
      if (cost < best_cost) best_cost = cost, path[i].tilt_deg = t, path[i].c_deg = c;
    }
  }
  return joint_path;
}

JointPath mirrored(const JointPath& path) {
  JointPath m = path;
  for (MachineAxes& a : m.rows) a.tilt_deg = -a.tilt_deg, a.c_deg += 180.0;
  return m;
}

/// The 360 degree shifts k that put C of rows [begin, end) within the limits: [k_lo, k_hi], maybe empty.
struct Turns {
  double lo = -INFINITY, hi = INFINITY;
  [[nodiscard]] bool empty() const { return lo > hi; }
};

/// The longest run of `path` from `begin` within the tilt limits with one C shift, and that shift's range.
std::pair<std::size_t, Turns> longest_run(const Machine& m, const JointPath& path, std::size_t begin) {
  double c_min = INFINITY, c_max = -INFINITY;
  Turns turns;
  std::size_t end = begin;
  for (; end < path.size(); ++end) {
    if (!m.limits.tilt.contains(path[end].tilt_deg)) break;
    if (path.free_c[end]) continue;
    const double lo = std::min(c_min, path[end].c_deg), hi = std::max(c_max, path[end].c_deg);
    const Turns t{std::ceil((m.limits.c.min - lo) / 360.0), std::floor((m.limits.c.max - hi) / 360.0)};
    if (t.empty()) break;
    c_min = lo, c_max = hi, turns = t;
  }
  return {end, turns};
}

/// The shift within `turns` that puts row `begin`'s C nearest to `previous_c`.
double nearest_turn(const Turns& turns, double c, double previous_c) {
  const double k = std::round((previous_c - c) / 360.0);
  return std::clamp(k, turns.lo, turns.hi);
}

}  // namespace

std::vector<RotaryRun> rotary_runs(const Machine& m, std::span<const Vec3> axes, const MachineAxes& previous) {
  const JointPath path = continuous_path(m, axes, previous.c_deg);
  const std::array<JointPath, 2> candidates = {path, mirrored(path)};
  std::vector<RotaryRun> runs;
  MachineAxes at = previous;
  std::size_t begin = 0;
  bool gap = false;
  while (begin < axes.size()) {
    std::optional<RotaryRun> best;
    double best_cost = INFINITY;
    for (const JointPath& candidate : candidates) {
      const auto [end, turns] = longest_run(m, candidate, begin);
      if (end == begin) continue;
      const double k = nearest_turn(turns, candidate[begin].c_deg, at.c_deg);
      const double cost = std::abs(candidate[begin].tilt_deg - at.tilt_deg) +
                          std::abs(candidate[begin].c_deg + 360.0 * k - at.c_deg);
      if (best && (end < best->end || (end == best->end && cost >= best_cost))) continue;
      best_cost = cost;
      best = RotaryRun{begin, end, {}, gap};
      for (std::size_t i = begin; i < end; ++i) {
        MachineAxes r = candidate[i];
        r.c_deg += 360.0 * k;
        if (candidate.free_c[i]) r.c_deg = std::clamp(r.c_deg, m.limits.c.min, m.limits.c.max);
        best->rotaries.push_back(r);
      }
    }
    if (!best) break;
    runs.push_back(*best);
    if (best->end == axes.size()) break;
    at = best->rotaries.back();
    // Resume at the run's last row when some solution holds it and the next one; otherwise skip it.
    const std::size_t last = best->end - 1;
    bool resumable = false;
    for (const JointPath& candidate : candidates) resumable |= longest_run(m, candidate, last).first >= last + 2;
    gap = !resumable;
    begin = resumable ? last : best->end;
  }
  return runs;
}

}  // namespace vcrf
