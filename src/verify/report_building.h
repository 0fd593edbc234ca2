// What both verifiers (on patches and on meshes) share: checking their inputs and adding one
// position's and one move's verdict to the report, so that format_verify_report reads both reports alike.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/toolpath.h"
#include "vcrf/verifier.h"
#include "verify/motion.h"

namespace vcrf::verify {

/// The exhaustive search's slack (VerifyOptions::depth_bound_slack_mm; negative: a tenth of the tolerance),
/// at least 1e-7 mm: a zero slack would halve cells around a touching contact down to rounding.
[[nodiscard]] inline double depth_bound_slack(const VerifyOptions& options) {
  constexpr double kDefaultFraction = 0.1, kSmallest = 1e-7;
  return std::max(kSmallest, options.depth_bound_slack_mm >= 0 ? options.depth_bound_slack_mm
                                                                : kDefaultFraction * options.tolerance_mm);
}

/// "(x, y, z)" for messages.
[[nodiscard]] std::string describe(const Vec3& p);

/// Validates the cutter, the options and every position (finite values, unit axes).
/// @throw InputError naming the position (its pass and index) or the option.
void check_inputs(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options);

/// Sets the verdict of a check whose depth and contact distances are measured: gouge, which contacts
/// the position gives, and whether any lies farther than the tolerance from the surface or the tool.
void settle_verdict(const ToolPosition& pos, const VerifyOptions& options, PositionCheck& check);

/// Counts one position's verdict and keeps the worst gouge and contact.
void add_to_report(const PositionCheck& check, VerifyReport& report);

/// Counts one move's verdict, `move` being the last of report.moves, and keeps the worst motion gouge.
void add_move_to_report(const MoveCheck& move, VerifyReport& report);

/// Settles report.passed (and nothing_to_check) from the counts.
void settle_report(VerifyReport& report);

/// The moves that are checked: the rows `from` whose move to the row after it is (is_checked_move).
[[nodiscard]] std::vector<int> checked_moves(const Toolpath& path);

/// Runs `check(position, index)` on every cut position of `path` (lifts and links are counted, not
/// checked) and adds each verdict to `report`; then, with options.check_motion, checks every move with
/// `depth_of_pose(tip, axis) -> PoseDepth` (verify/motion.h), reusing the cut rows' depths at the
/// move's ends; settles `report.passed`. options.progress (may be empty) hears of each position and
/// move done.
template <class CheckPosition, class DepthOfPose>
void check_toolpath(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options, double part_top_z,
                    CheckPosition&& check, DepthOfPose&& depth_of_pose, VerifyReport& report) {
  const VerifyProgress& progress = options.progress;
  const std::vector<int> moves = options.check_motion ? checked_moves(path) : std::vector<int>{};
  const std::size_t total = path.positions.size() + moves.size();
  report.positions = static_cast<int>(path.positions.size());
  std::vector<int> check_of_row(path.positions.size(), -1);
  for (int i = 0; i < report.positions; ++i) {
    const ToolPosition& pos = path.positions[i];
    if (progress) progress(static_cast<std::size_t>(i), total);
    if (pos.kind != PositionKind::Cut) continue;
    ++report.cut_positions;
    check_of_row[i] = static_cast<int>(report.checks.size());
    report.checks.push_back(check(pos, i));
    add_to_report(report.checks.back(), report);
  }
  report.motion_checked = options.check_motion;
  if (options.check_motion) {
    const MotionSettings settings = motion_settings(cutter, options, part_top_z);
    auto known_depth = [&](int row) -> std::optional<PoseDepth> {
      if (check_of_row[row] < 0) return std::nullopt;
      const PositionCheck& c = report.checks[check_of_row[row]];
      return PoseDepth{c.max_penetration_mm, c.worst_point, c.worst_face};
    };
    for (std::size_t m = 0; m < moves.size(); ++m) {
      if (progress) progress(path.positions.size() + m, total);
      const int from = moves[m];
      report.moves.push_back(check_move(path, from, settings, known_depth(from), known_depth(from + 1), depth_of_pose));
      add_move_to_report(report.moves.back(), report);
    }
  }
  if (progress) progress(total, total);
  settle_report(report);
}

}  // namespace vcrf::verify
