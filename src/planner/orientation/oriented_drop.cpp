#include "planner/orientation/oriented_drop.h"

#include <cmath>
#include <numbers>

namespace vcrf {
namespace {

/// Times the rule is asked again at the contact its axis found: the first ask uses the normal where the
/// vertical tool touched, up to 2 Ro away; once more at the new contact leaves the pivot axis within a
/// hair of the policy's direction on the paper's patches (the normal turns by ~0.05 deg over the move).
constexpr int kRuleRefits = 2;

}  // namespace

std::optional<PivotFrame> pivot_frame_about(const Cutter& cutter, const Vec3& centre, const Vec3& axis, const Vec3& p) {
  const Vec3 d = p - centre;
  const Vec3 radial = d - d.dot(axis) * axis;
  const double rho_p = radial.norm();
  constexpr double kOnFlat = 1e-9;  // relative, as pivot_frame's: P this far inside the flat's rim is on the flat
  if (rho_p <= kOnFlat * cutter.ro || (cutter.kind == CutterKind::Bullnose && rho_p < cutter.ro * (1 - kOnFlat)))
    return std::nullopt;
  PivotFrame frame;
  frame.e = radial / rho_p;
  frame.t = axis;
  frame.a = frame.e.cross(frame.t);
  frame.origin = centre + cutter.ro * frame.e;
  return frame;
}

Vec3 contact_normal(const std::optional<PivotFrame>& frame, const Vec3& p) {
  return frame ? Vec3((frame->origin - p).normalized()) : Vec3(0, 0, 1);
}

std::optional<OrientedDrop> drop_along_policy_axis(const ExactSurface& surface, const Cutter& cutter,
                                                   const OrientationRule& rule, const Vec2& feed,
                                                   const Vec3& vertical_tip, const Vec3& p0, const Vec3& normal0,
                                                   double stop_mm, AxialTouchScratch& scratch) {
  if (scratch.by_sample.empty()) scratch.by_sample.assign(surface.surface.samples().size(), std::numeric_limits<double>::infinity());
  Vec3 at = p0, normal = normal0;
  std::optional<OrientedDrop> out;
  int evaluations = 0;
  for (int fit = 0; fit < kRuleRefits; ++fit) {
    const std::optional<Vec3> axis = rule.drop_axis({at, normal, feed});
    if (!axis) return std::nullopt;
    ToolPosition pose;
    pose.kind = PositionKind::Cut;
    pose.axis = *axis;
    pose.tip = vertical_tip;
    const std::optional<AxialTouch> touch =
        touch_along_axis(surface, cutter, pose, stop_mm, scratch, AxialRefinement::InParametersThenOnElements);
    if (!touch) return std::nullopt;
    evaluations += touch->evaluations;
    pose.tip += touch->shift * pose.axis;
    const std::optional<PivotFrame> frame =
        pivot_frame_about(cutter, pose.tip + cutter.ri * pose.axis, pose.axis, touch->contact.p);
    if (!frame) return std::nullopt;
    out = OrientedDrop{pose.tip, pose.axis, touch->contact, *frame, evaluations};
    at = touch->contact.p;
    normal = contact_normal(frame, at);
  }
  return out;
}

std::optional<PivotFrame> untilted_frame(const Cutter& cutter, const ToolPosition& pos) {
  if (!pos.p1) return std::nullopt;
  const std::optional<PivotFrame> now = pivot_frame_about(cutter, pos.tip + cutter.ri * pos.axis, pos.axis, *pos.p1);
  if (!now) return std::nullopt;
  // apply_tilt(beta): t' = t cos b - e sin b and the centre's direction to O1 e' = e cos b + t sin b.
  const double b = pos.tilt_deg * std::numbers::pi / 180, c = std::cos(b), s = std::sin(b);
  PivotFrame frame = *now;
  frame.e = now->e * c - now->t * s;
  frame.t = now->t * c + now->e * s;
  frame.a = frame.e.cross(frame.t);
  return frame;
}

}  // namespace vcrf
