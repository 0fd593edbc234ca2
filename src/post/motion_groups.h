// A toolpath cut into motion groups, the units the posts write with one rotary solution: a cutting
// segment with the link rows that lead into it (rapid, approach) and out of it (retract), or, in the
// paper's scheme (lift rows, no links), a whole pass. Between groups the posts go through the safe
// height (docs/post-processing.md, "Segments and links").
#pragma once

#include <span>
#include <vector>

#include "vcrf/toolpath.h"

namespace vcrf {

/// How the tool moves to a row from the row before it in its group.
enum class MoveKind {
  Cut,     ///< at the cut feed: cut to cut, and into and out of the paper's lift rows
  Plunge,  ///< at the plunge feed: into the first cut of a segment (from its approach or lift row)
  Rapid,   ///< a rapid: to a retract, rapid or approach row
};

/// True when `row` cannot continue the group of `before`: a rapid row, an approach not after a rapid
/// or approach, anything but a retract after a retract, or another pass.
[[nodiscard]] inline bool starts_group(const ToolPosition& before, const ToolPosition& row) {
  if (row.kind == PositionKind::Rapid) return true;
  if (row.kind == PositionKind::Approach)
    return before.kind != PositionKind::Rapid && before.kind != PositionKind::Approach;
  if (before.kind == PositionKind::Retract) return row.kind != PositionKind::Retract;
  return row.pass != before.pass;
}

/// The move to `row` from `before`, both in one group.
[[nodiscard]] inline MoveKind move_to(const ToolPosition& before, const ToolPosition& row) {
  if (is_link(row.kind)) return MoveKind::Rapid;
  if (row.kind == PositionKind::Cut && before.kind != PositionKind::Cut) return MoveKind::Plunge;
  return MoveKind::Cut;
}

/// The move from the safe height down to a group's (or a split's) first row: a rapid to a link row, a
/// plunge to a cut or lift row (the paper's scheme: today's descent, at the plunge feed).
[[nodiscard]] inline MoveKind descent_to(const ToolPosition& row) {
  return is_link(row.kind) ? MoveKind::Rapid : MoveKind::Plunge;
}

[[nodiscard]] inline std::vector<std::span<const ToolPosition>> split_into_motion_groups(const Toolpath& path) {
  std::vector<std::span<const ToolPosition>> groups;
  const auto& all = path.positions;
  for (std::size_t begin = 0; begin < all.size();) {
    std::size_t end = begin + 1;
    while (end < all.size() && !starts_group(all[end - 1], all[end])) ++end;
    groups.emplace_back(all.data() + begin, end - begin);
    begin = end;
  }
  return groups;
}

}  // namespace vcrf
