#include "planner/orientation/oriented_drop.h"

#include <cmath>
#include <numbers>

namespace vcrf {
namespace {

/// The rule is asked again at the contact its axis found, and the tool dropped again along the new axis,
/// until the axis settles: the first ask uses the normal where the vertical tool touched, up to 2 Ro
/// away; each drop moves the contact less. The last drop is kept whether or not it settled: it is exact and gouge-free either way,
/// only its frame lies a little off the policy's direction.
constexpr int kMaxDrops = 12;
constexpr double kAxisSettled = 1e-7;  // radians between the axis dropped along and the rule's next one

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
  std::optional<Vec3> axis = rule.drop_axis({p0, normal0, feed});
  std::optional<OrientedDrop> out;
  int evaluations = 0;
  Vec3 history[3];
  for (int drop = 0; drop < kMaxDrops && axis; ++drop) {
    // The tool comes from above: an axis (or a contact normal, below) pointing down means the contact is
    // not a point of the part's top the tool can lean on (a part's edge met by the insert's upper half);
    // the caller then keeps the paper's vertical drop there.
    if (!(axis->z() > 0)) return std::nullopt;
    ToolPosition pose;
    pose.kind = PositionKind::Cut;
    pose.axis = *axis;
    pose.tip = vertical_tip;
    const std::optional<AxialTouch> touch =
        touch_along_axis(surface, cutter, pose, stop_mm, scratch, AxialRefinement::InParametersThenOnElements);
    if (!touch) break;
    evaluations += touch->evaluations;
    pose.tip += touch->shift * pose.axis;
    const std::optional<PivotFrame> frame =
        pivot_frame_about(cutter, pose.tip + cutter.ri * pose.axis, pose.axis, touch->contact.p);
    if (!frame) break;
    out = OrientedDrop{pose.tip, pose.axis, touch->contact, *frame, evaluations};
    const Vec3 normal = contact_normal(frame, touch->contact.p);
    if (!(normal.z() > 0)) return std::nullopt;
    axis = rule.drop_axis({touch->contact.p, normal, feed});
    if (axis && std::atan2(axis->cross(pose.axis).norm(), axis->dot(pose.axis)) < kAxisSettled) break;
    // The iteration converges linearly, slowly where the contact slides far for a small turn of the
    // axis (a trough along the feed: the ratio is about 1 - (Ro + Ri) / rho). Every third axis is
    // extrapolated from the last three along their dominant direction (Aitken's delta squared).
    if (!axis) break;
    history[drop % 3] = *axis;
    if (drop % 3 == 2) {
      const Vec3 d1 = history[1] - history[0], d2 = history[2] - history[1], dd = d2 - d1;
      const double den = d2.dot(dd);
      if (den != 0) {
        const Vec3 jumped = history[2] - d2 * (d2.squaredNorm() / den);
        if (jumped.allFinite() && jumped.norm() > 0) axis = jumped.normalized();
      }
    }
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
