// The first steps of the pose pipeline under an orientation policy: the tool leant to the policy's
// axis is dropped along that axis (the vertical drop's closed form in the tool's frame,
// planner/axial_clearance.h) onto its first contact P, and P's pivot frame is built about that axis.
// Turning about the frame's pivot axis through O1 keeps the tool tangent at P exactly as in the paper's
// frame (the insert circle through P turns into itself), so the circular rays and the tilt search run
// unchanged, and every tilt between 0 and the first contact's is gouge-free (docs/method.md, "Any smaller
// tilt is gouge-free"): the dropped pose touches only at P.
#pragma once

#include <optional>

#include "planner/axial_clearance.h"
#include "planner/orientation/orientation_rule.h"
#include "planner/pivot_frame.h"

namespace vcrf {

/// The pose dropped along a policy's axis and the frame its tilt turns in.
struct OrientedDrop {
  Vec3 tip, axis;   ///< the dropped pose (tilt 0 in `frame`)
  SurfacePoint p;   ///< its first contact
  PivotFrame frame; ///< the pseudo-insert through p, about `axis`
  int evaluations = 0;
};

/// The pivot frame of a tool with insert-centre `centre` and unit `axis` touching at `p`; none where p
/// is on the axis or, for a bull-nose, on its flat bottom (no pseudo-insert).
[[nodiscard]] std::optional<PivotFrame> pivot_frame_about(const Cutter& cutter, const Vec3& centre, const Vec3& axis,
                                                          const Vec3& p);

/// The unit normal of the tool (towards its inside) at its contact p: (O1 - p) / |O1 - p| through the
/// frame's pseudo-insert centre; +z where there is no frame (a bull-nose resting on its flat bottom).
[[nodiscard]] Vec3 contact_normal(const std::optional<PivotFrame>& frame, const Vec3& p);

/// From the vertical drop (tip at `vertical_tip`, first contact `p0`, normal `normal0` there), the tool
/// leant to the rule's axis is dropped along it: the axis line goes through the vertical drop's tip, and
/// the rule is asked again at the contact found (kRuleRefits times), so that the axis it leans from is
/// the normal where the tool lands. None where the rule gives no axis or the contact has no pivot frame:
/// the caller keeps the vertical drop there.
[[nodiscard]] std::optional<OrientedDrop> drop_along_policy_axis(const ExactSurface& surface, const Cutter& cutter,
                                                                 const OrientationRule& rule, const Vec2& feed,
                                                                 const Vec3& vertical_tip, const Vec3& p0,
                                                                 const Vec3& normal0, double stop_mm,
                                                                 AxialTouchScratch& scratch);

/// The frame a planned pose was tilted in, turned back to tilt 0: from its pivot frame now (about its
/// axis, through its first contact) turned by -tilt about the same pivot axis through O1 (apply_tilt's
/// inverse). None where the pose has no first contact or no pseudo-insert there.
[[nodiscard]] std::optional<PivotFrame> untilted_frame(const Cutter& cutter, const ToolPosition& pos);

}  // namespace vcrf
