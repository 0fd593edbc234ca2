#include "motion/segment_refinement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
/// Blending aims this far (relative) inside the axis-step limit, so that the round-off of the turned
/// poses' axes cannot carry a step over it.
constexpr double kBlendMargin = 1e-6;
/// Iterations of the one-dimensional searches on a tilt (golden section, bisection): far past double
/// precision on a tilt below pi.
constexpr int kTiltIterations = 80;
/// Sweeps of the blend before the fallback (each zeroes a tilt, so it ends): the sweeps converge in a
/// handful on real passes, this only bounds a pathological one.
constexpr int kMaxBlendSweeps = 200;
/// Where the motion between neighbours is checked (the fraction s of the step; the verifier and the
/// simulator sample it differently, hence the gouge fraction in the options). Eighths: on a mesh the
/// depth along a move is only piecewise smooth (facets), and quarters missed a 1.25 um peak at s = 0.86.
constexpr double kChordSamples[] = {0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875};
/// The chord's gaps are wanted to this fraction of the chordal tolerance (1e-7 mm for the default
/// 1e-3): the exact touch's search settles there instead of crawling along a conforming contact
/// (20x faster on the paper's surfaces; the gaps move by < 1e-6 mm, measured).
constexpr double kGapSettleFraction = 1e-4;
/// A tilt this close (radians) to the planned one is the planned one.
constexpr double kSameTilt = 1e-12;
/// Where the motion leaves the tolerance at the minimum step, the axis still turns there: a turn by
/// theta about O1 (not about the tip, which moves linearly) leaves a chord of about
/// |O1 - tip| (1 - cos(theta / 2)), 2 um for 2.5 deg. So the limit of that step is halved, down to
/// this fraction of the option's limit (0.16 deg: a chord of about 9e-6 mm), before giving up.
constexpr double kFloorStepLimitFraction = 1.0 / 16;

double turn_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// The axis of `planned` turned back about its pseudo-insert axis to the tilt magnitude c (radians): the
/// pivot axis is horizontal, so the axis stays in the vertical plane through the planned one, at angle
/// c from the vertical (t' = t cos c - e sin c with e horizontal; docs/method.md, "Frames").
/// Under an orientation policy (docs/scallop.md) tilt 0 is not vertical: the axis turns back about the
/// pivot axis e x t, e the unit direction from the axis towards P across it, by planned tilt - c.
Vec3 axis_at(const ToolPosition& planned, double c) {
  if (planned.p1 && planned.tilt_deg != 0) {
    const Vec3 d = *planned.p1 - planned.tip;
    const Vec3 radial = d - d.dot(planned.axis) * planned.axis;
    const double b = planned.tilt_deg * kDeg;
    if (radial.norm() > 0) {
      const Vec3 e = radial.normalized();
      const Vec3 untilted = planned.axis * std::cos(b) + e * std::sin(b);
      // |untilted - z| below which the pose is the paper's (vertical drop): its own formula below. A pose
      // touched again on a mesh (smooth model) has p1 moved to its counterpart, ~1e-4 off; a policy's
      // untilted axis this close to vertical turns in the vertical plane to within this angle too.
      constexpr double kVertical = 1e-3;
      if ((untilted - Vec3::UnitZ()).norm() > kVertical) {
        const double back = b - std::copysign(c, b);
        return (planned.axis * std::cos(back) + e * std::sin(back)).normalized();
      }
    }
  }
  const Vec2 h = planned.axis.head<2>();
  const double n = h.norm();
  if (n == 0 || c == 0) return Vec3(0, 0, 1);
  return Vec3(h.x() / n * std::sin(c), h.y() / n * std::sin(c), std::cos(c));
}

struct Node {
  ToolPosition planned;       // as planned: the blend never tilts further than this
  ToolPosition pose;          // as cut: planned, or planned turned back to `cap`
  double cap = 0;             // tilt magnitude the blend allows (radians), at most |planned tilt|
  double step_limit = 0;      // the axis-step limit of the step to the next node (radians)
  double applied_cap = -1;    // the cap `pose` was built for (-1: none yet)
  bool split_after = false;   // the segment ends here: no cut to the next node
  bool axis_settled = false;  // the axis rule's halving of the step to the next node is done
  bool chord_checked = false; // the motion to the next node was checked with the current poses
  double chord_gouge = 0;     // what that check found: deepest pose inside the part (mm, >= 0)
  double chord_excess = 0;    // and the widest gap (mm, >= 0)
  [[nodiscard]] double planned_tilt() const { return std::abs(planned.tilt_deg) * kDeg; }
  [[nodiscard]] bool blended() const { return cap < planned_tilt() - kSameTilt; }
  [[nodiscard]] Vec3 blend_axis() const { return axis_at(planned, cap); }
};

class Refiner {
 public:
  Refiner(const Planner& planner, const SegmentRefinementOptions& opt, const PositionAcceptance& accept)
      : planner_(planner), opt_(opt), accept_(accept), limit_(opt.max_axis_step_deg * kDeg) {}

  RefinedSegment run(const std::vector<ToolPosition>& segment);

 private:
  const Planner& planner_;
  const SegmentRefinementOptions& opt_;
  const PositionAcceptance& accept_;
  double limit_;
  AxialGapScratch gap_scratch_;  // for the chord checks' gaps (one value per sample), reused
  std::vector<Node> nodes_;
  SegmentRefinementReport report_;

  std::optional<Node> midpoint(const Node& a, const Node& b);
  void split_after(Node& n) {
    n.split_after = true;
    ++report_.splits;
  }
  void halve_for_axis(const Node& a, const Node& b, double parent_turn, std::vector<Node>& out);
  void subdivide_for_axis();
  void blend();
  bool lower_to_limit(Node& k, const Vec3& other, double limit) const;
  void apply_blend();
  bool check_chords_and_subdivide();
};

std::optional<Node> Refiner::midpoint(const Node& a, const Node& b) {
  const Vec2 xy = 0.5 * (a.planned.footprint + b.planned.footprint);
  ToolPosition pos = planner_.plan_position(xy, PositionKind::Cut).position;
  pos.pass = a.planned.pass;
  pos.index = a.planned.index;
  if (!pos.p1 || pos.status == ContactStatus::NoSurface || !accept_(pos)) return std::nullopt;
  Node m;
  m.planned = pos;
  m.cap = m.planned_tilt();
  // A position inserted in a blended stretch starts as blended as its neighbours; the blend then
  // settles it with the rest.
  if (a.blended() || b.blended()) m.cap = std::min(m.cap, std::max(a.cap, b.cap));
  m.step_limit = a.step_limit;  // both halves keep the step's limit
  return m;
}

// Halves the step a -> b while the planned axes turn by more than the limit, down to the minimum step,
// and stops at a jump (the halves turn nearly as much as the whole). Appends the inserted nodes.
void Refiner::halve_for_axis(const Node& a, const Node& b, double parent_turn, std::vector<Node>& out) {
  const double turn = turn_between(a.planned.axis, b.planned.axis);
  if (turn <= limit_) return;
  if (parent_turn > 0 && turn > opt_.jump_ratio * parent_turn) return;
  if (0.5 * (b.planned.footprint - a.planned.footprint).norm() < opt_.min_forward_step_mm) return;
  std::optional<Node> m = midpoint(a, b);
  if (!m) {
    ++report_.splits_not_accepted;
    split_after(out.back());
    return;
  }
  ++report_.added_for_axis;
  halve_for_axis(a, *m, turn, out);
  out.push_back(*m);
  halve_for_axis(*m, b, turn, out);
}

void Refiner::subdivide_for_axis() {
  std::vector<Node> out;
  out.reserve(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    out.push_back(nodes_[i]);
    if (i + 1 == nodes_.size() || nodes_[i].split_after || nodes_[i].axis_settled) continue;
    const Node left = out.back();  // a copy: `out` grows under the recursion
    halve_for_axis(left, nodes_[i + 1], 0, out);
  }
  // Every step is now settled for the axis rule: what remains over the limit is a jump, for the blend.
  for (Node& n : out) n.axis_settled = true;
  nodes_ = std::move(out);
}

// Lowers k's cap so that its blended axis turns by at most the limit (less the margin) from `other`;
// where no cap of k achieves it, to the cap that comes closest. Returns whether the cap decreased.
bool Refiner::lower_to_limit(Node& k, const Vec3& other, double limit) const {
  const double target = limit * (1 - kBlendMargin);
  const auto f = [&](double c) { return turn_between(axis_at(k.planned, c), other); };
  // The turn from a fixed axis to the points of a great-circle arc shorter than pi is unimodal in c.
  double lo = 0, hi = k.cap;
  const double inv_phi = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < kTiltIterations; ++it) {
    const double c1 = hi - inv_phi * (hi - lo), c2 = lo + inv_phi * (hi - lo);
    if (f(c1) <= f(c2))
      hi = c2;
    else
      lo = c1;
  }
  const double closest = 0.5 * (lo + hi);
  double next = closest;
  if (f(closest) <= target) {
    // The largest feasible cap: f rises from `closest` to k.cap, where it is over the limit.
    double feasible = closest, infeasible = k.cap;
    for (int it = 0; it < kTiltIterations; ++it) {
      const double mid = 0.5 * (feasible + infeasible);
      (f(mid) <= target ? feasible : infeasible) = mid;
    }
    next = feasible;
  }
  if (!(next < k.cap)) return false;
  k.cap = next;
  return true;
}

// Lowers tilts until no step between blend axes turns by more than the limit: the larger-tilted side of
// each violating pair goes down to the tilt that makes the step the limit, sweeping forwards and
// backwards. Tilts only decrease and tilt 0 everywhere is vertical, so this ends; a sweep budget and a
// fallback that zeroes the larger side of a violating pair bound it.
void Refiner::blend() {
  const auto violating = [&](size_t i) {
    const double threshold = nodes_[i].step_limit * (1 - 0.5 * kBlendMargin);
    return !nodes_[i].split_after && turn_between(nodes_[i].blend_axis(), nodes_[i + 1].blend_axis()) > threshold;
  };
  const auto fix = [&](size_t i) {
    Node &a = nodes_[i], &b = nodes_[i + 1];
    Node& k = a.cap >= b.cap ? a : b;
    const Vec3 other = (&k == &a ? b : a).blend_axis();
    return lower_to_limit(k, other, a.step_limit);
  };
  const size_t n = nodes_.size();
  for (int sweep = 0; sweep < kMaxBlendSweeps; ++sweep) {
    bool any = false, progress = false;
    for (size_t i = 0; i + 1 < n; ++i)
      if (violating(i)) any = true, progress |= fix(i);
    for (size_t i = n - 1; i-- > 0;)
      if (violating(i)) any = true, progress |= fix(i);
    if (!any) return;
    if (!progress) break;
  }
  // Fallback: each round zeroes a tilt, so at most n rounds.
  for (bool any = true; any;) {
    any = false;
    for (size_t i = 0; i + 1 < n; ++i) {
      if (!violating(i)) continue;
      Node &a = nodes_[i], &b = nodes_[i + 1];
      (a.cap >= b.cap ? a : b).cap = 0;
      any = true;
    }
  }
}

void Refiner::apply_blend() {
  for (size_t i = 0; i < nodes_.size(); ++i) {
    Node& n = nodes_[i];
    if (!n.blended()) n.cap = n.planned_tilt();
    if (n.applied_cap == n.cap) continue;
    if (n.blended()) {
      const double tilt = std::copysign(std::min(n.cap / kDeg, std::abs(n.planned.tilt_deg)), n.planned.tilt_deg);
      n.pose = planner_.retilted(n.planned, tilt);
    } else {
      n.pose = n.planned;
    }
    n.applied_cap = n.cap;
    n.chord_checked = false;
    if (i > 0) nodes_[i - 1].chord_checked = false;
  }
}

/// The planned motion between two rows at s in [0, 1]: tip linear, axis linear and renormalised.
ToolPosition motion_pose(const ToolPosition& a, const ToolPosition& b, double s) {
  ToolPosition p = a;
  p.tip = (1 - s) * a.tip + s * b.tip;
  p.axis = ((1 - s) * a.axis + s * b.axis).normalized();
  return p;
}

// Checks the motion of every unchecked step; inserts midpoints where it leaves the tolerance; at the
// minimum step tightens the step's axis limit while the axis turns there, then splits where a gouge
// remains. Returns whether anything changed (a midpoint or a limit), so that another round is needed.
bool Refiner::check_chords_and_subdivide() {
  const double gouge_allowed = opt_.gouge_fraction * opt_.chord_tolerance_mm;
  const double gap_settle = kGapSettleFraction * opt_.chord_tolerance_mm;
  std::vector<Node> out;
  out.reserve(nodes_.size());
  bool changed = false;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    out.push_back(nodes_[i]);
    Node& a = out.back();
    if (i + 1 == nodes_.size() || a.split_after || a.chord_checked) continue;
    const Node& b = nodes_[i + 1];
    double deepest = 0, widest = 0;
    for (double s : kChordSamples) {
      const std::optional<double> gap = planner_.axial_gap(motion_pose(a.pose, b.pose, s), gap_settle, gap_scratch_);
      if (!gap) continue;
      deepest = std::max(deepest, -*gap);
      widest = std::max(widest, *gap);
    }
    // Material left only counts between positions that both touch the part (all cut positions do).
    const bool gouge = deepest > gouge_allowed, excess = widest > opt_.chord_tolerance_mm;
    a.chord_checked = true;
    a.chord_gouge = deepest;
    a.chord_excess = widest;
    if (!gouge && !excess) continue;
    if (0.5 * (b.planned.footprint - a.planned.footprint).norm() < opt_.min_forward_step_mm) {
      const double turn = turn_between(a.pose.axis, b.pose.axis);
      if (turn > kFloorStepLimitFraction * limit_) {
        // The turn leaves the chord: a tighter limit for this step, then the blend and the check again.
        if (a.step_limit == limit_) ++report_.steps_tightened;
        a.step_limit = std::min(a.step_limit, 0.5 * turn);
        a.chord_checked = false;
        changed = true;
        continue;
      }
      if (gouge) {
        ++report_.splits_for_gouge;
        split_after(a);
      } else {
        ++report_.steps_material_left;
      }
      continue;
    }
    std::optional<Node> m = midpoint(a, b);
    if (!m) {
      ++report_.splits_not_accepted;
      split_after(a);
      continue;
    }
    ++report_.added_for_chord;
    a.chord_checked = false;
    m->axis_settled = true;
    out.push_back(*m);
    changed = true;
  }
  nodes_ = std::move(out);
  return changed;
}

RefinedSegment Refiner::run(const std::vector<ToolPosition>& segment) {
  report_.positions_in = static_cast<int>(segment.size());
  for (size_t k = 0; k < segment.size(); ++k) {
    const ToolPosition& p = segment[k];
    if (p.kind != PositionKind::Cut || !p.p1 || p.status == ContactStatus::NoSurface) {
      std::ostringstream msg;
      msg << "segment refinement: position " << k << " of the segment (pass " << p.pass << ", index " << p.index
          << ") is not a cut position with a first contact";
      throw InputError(msg.str());
    }
    if (k > 0) {
      report_.largest_axis_step_before_deg =
          std::max(report_.largest_axis_step_before_deg, turn_between(segment[k - 1].axis, p.axis) / kDeg);
    }
    Node n;
    n.planned = p;
    n.cap = n.planned_tilt();
    n.step_limit = limit_;
    nodes_.push_back(n);
  }
  // Each round: halve where the planned axes turn too fast, blend what remains, then check the motion
  // and halve where it leaves the tolerance (or tighten the step's limit at the minimum step). Rounds
  // end: every insertion keeps steps above the minimum step and every tightening halves a limit above a
  // floor; the guard only bounds a bug (steps it leaves unchecked are counted).
  const int max_rounds = 256;
  for (int round = 0; round < max_rounds; ++round) {
    subdivide_for_axis();
    blend();
    apply_blend();
    // Nothing changed: every step is checked with its final poses. (Splits may have freed the blend of
    // a constraint; the poses stay as they are, a looser blend is not needed for safety.)
    if (!check_chords_and_subdivide()) break;
  }
  RefinedSegment result;
  result.segments.emplace_back();
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    result.segments.back().push_back(n.pose);
    if (n.pose.status == ContactStatus::Blended && n.planned.status != ContactStatus::Blended) {
      ++report_.blended;
      if (n.planned.status == ContactStatus::TwoContacts) ++report_.second_contacts_given_up;
    }
    if (i + 1 == nodes_.size()) break;
    if (n.split_after) {
      result.segments.emplace_back();
      continue;
    }
    if (!n.chord_checked) ++report_.steps_unchecked;
    report_.largest_chord_gouge_after_mm = std::max(report_.largest_chord_gouge_after_mm, n.chord_gouge);
    report_.largest_chord_excess_after_mm = std::max(report_.largest_chord_excess_after_mm, n.chord_excess);
    const ToolPosition& next = nodes_[i + 1].pose;
    report_.largest_axis_step_after_deg =
        std::max(report_.largest_axis_step_after_deg, turn_between(n.pose.axis, next.axis) / kDeg);
  }
  report_.positions_out = static_cast<int>(nodes_.size());
  result.report = report_;
  return result;
}

}  // namespace

SegmentRefinementReport& SegmentRefinementReport::operator+=(const SegmentRefinementReport& o) {
  positions_in += o.positions_in;
  positions_out += o.positions_out;
  added_for_axis += o.added_for_axis;
  added_for_chord += o.added_for_chord;
  blended += o.blended;
  second_contacts_given_up += o.second_contacts_given_up;
  splits += o.splits;
  splits_not_accepted += o.splits_not_accepted;
  splits_for_gouge += o.splits_for_gouge;
  steps_tightened += o.steps_tightened;
  steps_unchecked += o.steps_unchecked;
  steps_material_left += o.steps_material_left;
  largest_axis_step_before_deg = std::max(largest_axis_step_before_deg, o.largest_axis_step_before_deg);
  largest_axis_step_after_deg = std::max(largest_axis_step_after_deg, o.largest_axis_step_after_deg);
  largest_chord_gouge_after_mm = std::max(largest_chord_gouge_after_mm, o.largest_chord_gouge_after_mm);
  largest_chord_excess_after_mm = std::max(largest_chord_excess_after_mm, o.largest_chord_excess_after_mm);
  return *this;
}

void validate(const SegmentRefinementOptions& o) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  std::string bad;
  if (!positive(o.max_axis_step_deg) || o.max_axis_step_deg >= 180)
    bad = "the maximum axis step must be a positive number of degrees below 180";
  else if (!positive(o.min_forward_step_mm))
    bad = "the minimum forward step must be a positive number of mm";
  else if (!positive(o.chord_tolerance_mm))
    bad = "the chordal tolerance must be a positive number of mm";
  else if (!(o.gouge_fraction > 0 && o.gouge_fraction <= 1))
    bad = "the gouge fraction of the chordal tolerance must be in (0, 1]";
  else if (!(o.jump_ratio > 0 && o.jump_ratio < 1))
    bad = "the jump ratio must be in (0, 1)";
  if (!bad.empty()) throw InputError(bad);
}

RefinedSegment refine_segment(const Planner& planner, const std::vector<ToolPosition>& segment,
                              const SegmentRefinementOptions& options, const PositionAcceptance& accept) {
  validate(options);
  if (segment.empty()) return {};
  return Refiner(planner, options, accept).run(segment);
}

}  // namespace vcrf
