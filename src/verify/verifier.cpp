// The gouge verifier on a part of faces. Per call: every face's dense sample grid (trimmed faces keep
// their samples inside the trim and add samples along it), all bucketed together on x, y
// (verify/face_samples.h). Per cut position: the samples within reach of the tool give the depth of
// the surface inside the cutter (verify/penetration.h); the deepest few, far enough apart, are refined
// by a pattern search in their face's parameters that never leaves the face's trim. The given contacts
// p1, p2 are measured against the surface (the closest point inside the trim of each face in reach, by
// the same search) and against the tool surface. Points come from the part's exact evaluation
// (Face::point); nothing here uses the planner's rays or sample sets.
#include "vcrf/verifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "verify/body_check.h"
#include "verify/depth_bound.h"
#include "verify/face_samples.h"
#include "verify/motion.h"
#include "verify/penetration.h"
#include "verify/report_building.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRefinedMaxima = 4;               // deepest samples refined per position
constexpr int kMaximaSeparation = 2;            // in grid steps: refined samples lie further apart than this
constexpr double kSeparationSlack = 0.5;        // in grid steps: rounding margin of that comparison in t
constexpr double kDepthParamStep = 1e-9;        // final pattern-search step in t, depth refinement
constexpr double kContactParamStep = 1e-12;     // same for the closest point to a contact
constexpr int kMaxSearchEvaluations = 20000;    // safety stop of one pattern search
// The motion's poses, many more than the positions: fewer, shorter searches (a step of 1e-7 in t is
// far below a micrometre on any sensible face; depth is flat at a maximum).
constexpr int kMotionRefinedMaxima = 2;
constexpr double kMotionParamStep = 1e-7;
constexpr double kShellSlackMm = 0.5;           // motion: samples re-sorted when the cutter moved this far
// The exhaustive search of a position (docs/verifier.md, "Exhaustive search").
constexpr long long kMaxBoundCells = 400000;     // cells bounded per position before it gives up (undecided)
constexpr int kMaxBoundLevel = 40;               // halvings of a cell (far below rounding of any parameter)
/// Cells start on the samples within reach plus this many sample coverages: a cell holding a point within
/// reach has its centre within a coverage of it, and a trimmed face's cells around its edge samples lie
/// within 1.5 grid cells more.
constexpr double kBoundGatherCoverages = 2.5;

using verify::FaceGrid;
using verify::FaceSample;
using verify::FaceSamples;

// --------------------------------------------------------------------------------- local search

struct SearchResult {
  Vec2 t;
  double value;
};

/// Compass search maximising f over the normalised parameters t in [0, 1]^2 of one face: poll the 8
/// neighbours (+-hu, 0), (0, +-hv), (+-hu, +-hv), clamped to the square, skipping those outside the
/// face (`inside(t)` false: beyond its trim, not part of the surface); move to the best one that
/// improves f, else halve (hu, hv). Stops when the larger step is below `final_step` (or after
/// kMaxSearchEvaluations evaluations). For a C^1 function the 8 directions positively span the plane,
/// so the search ends at a local maximum to within the step, or against the trim.
template <class F, class Inside>
SearchResult maximise_on_face(F&& f, Inside&& inside, Vec2 start, Vec2 step, double final_step) {
  static constexpr std::array<std::array<int, 2>, 8> kDirections{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  SearchResult best{start.cwiseMax(0.0).cwiseMin(1.0), 0};
  best.value = f(best.t);  // a sample: of the face (on its trim, for the samples along it)
  int evaluations = 1;
  while (step.maxCoeff() >= final_step && evaluations < kMaxSearchEvaluations) {
    SearchResult poll_best = best;
    for (const auto& d : kDirections) {
      const Vec2 t = (best.t + Vec2(d[0] * step.x(), d[1] * step.y())).cwiseMax(0.0).cwiseMin(1.0);
      if (t == best.t || !inside(t)) continue;  // clamped back onto the current point, or off the face
      const double value = f(t);
      ++evaluations;
      if (value > poll_best.value) poll_best = SearchResult{t, value};
    }
    if (poll_best.value > best.value)
      best = poll_best;
    else
      step *= 0.5;
  }
  return best;
}

// ------------------------------------------------------------------------------ one position

struct DepthAtSample {
  double depth;
  int sample;  // index into FaceSamples::samples()
};

struct SearchStarts {
  std::array<int, kRefinedMaxima> sample{};  // indices into FaceSamples::samples()
  int count = 0;
};

/// Up to kRefinedMaxima samples, deepest first, each on another face or more than kMaximaSeparation
/// grid steps (in u or v) from those already chosen.
SearchStarts separated_deepest(const std::vector<DepthAtSample>& depths, const FaceSamples& set, int at_most) {
  const std::vector<FaceSample>& samples = set.samples();
  SearchStarts chosen;
  auto near_chosen = [&](const FaceSample& s) {
    for (int c = 0; c < chosen.count; ++c) {
      const FaceSample& o = samples[chosen.sample[c]];
      if (o.face != s.face) continue;
      const Vec2 reach = (kMaximaSeparation + kSeparationSlack) * set.grid(s.face).t_step();
      if (std::abs(o.t.x() - s.t.x()) <= reach.x() && std::abs(o.t.y() - s.t.y()) <= reach.y()) return true;
    }
    return false;
  };
  while (chosen.count < at_most) {
    const DepthAtSample* best = nullptr;
    for (const DepthAtSample& d : depths)
      if ((best == nullptr || d.depth > best->depth) && !near_chosen(samples[d.sample])) best = &d;
    if (best == nullptr) break;
    chosen.sample[chosen.count++] = best->sample;
  }
  return chosen;
}

/// Checks cut positions against one part of faces and cutter; owns the per-call buffers.
class PositionVerifier {
 public:
  PositionVerifier(const Part& part, const Cutter& cutter, const VerifyOptions& options)
      : part_(part),
        cutter_(cutter),
        options_(options),
        samples_(part, options.sample_spacing_mm, verify::cutter_reach(cutter) / 2) {
    depths_.reserve(4096);
    nearest_.resize(part.faces().size());
    for (const PartFace& f : part.faces())
      bounds_.push_back(verify::FaceBounds{f.surface->speed_bound(), f.surface->second_derivative_bound()});
    second_order_ = std::all_of(bounds_.begin(), bounds_.end(), [](const verify::FaceBounds& b) { return b.second.has_value(); });
  }

  [[nodiscard]] const FaceSamples& samples() const { return samples_; }
  /// Whether every face gives second-derivative bounds (the exhaustive search's second-order bound).
  [[nodiscard]] bool second_order() const { return second_order_; }

  PositionCheck check(const ToolPosition& pos, int position) {
    PositionCheck out;
    out.position = position;
    out.pass = pos.pass;
    out.index = pos.index;
    const Vec3 centre = pos.tip + cutter_.ri * pos.axis;
    verify::PoseDepth deepest = find_deepest_point(centre, pos.axis);
    if (second_order_) bound_deepest(centre, pos.axis, deepest, out);
    out.max_penetration_mm = deepest.depth;
    out.worst_point = deepest.point;
    out.worst_face = deepest.face;
    if (pos.p1) measure_contact(*pos.p1, centre, pos.axis, out.p1_surface_mm, out.p1_tool_mm);
    if (pos.p2) measure_contact(*pos.p2, centre, pos.axis, out.p2_surface_mm, out.p2_tool_mm);
    verify::settle_verdict(pos, options_, out);
    return out;
  }

  /// The deepest surface point inside the cutter at a pose of the motion: the same search as for a
  /// position, over the samples that can matter (MotionShell).
  verify::PoseDepth depth_of_pose(const Vec3& tip, const Vec3& axis) {
    const Vec3 centre = tip + cutter_.ri * axis;
    const double reach = verify::cutter_reach(cutter_);
    const std::vector<FaceSample>& samples = samples_.samples();
    double moved = shell_.movement_from_base(tip, axis, verify::core_radius(cutter_));
    if (!(moved <= kShellSlackMm)) {
      rebuild_shell(tip, axis, centre);
      moved = 0;
    }
    // A sample's depth grew by at most `moved` since the shell was built; those that cannot come within
    // the coverage of the deepest so far are not measured (nor could they start a search that ends
    // deeper: every surface point lies within the coverage of a sample, depth is 1-Lipschitz).
    depths_.clear();
    double deepest = -kInf;
    const double margin = samples_.coverage_mm();
    for (const DepthAtSample& old : shell_.samples) {
      if (old.depth + moved < deepest - margin) break;
      const FaceSample& sm = samples[old.sample];
      const double dx = sm.p.x() - centre.x(), dy = sm.p.y() - centre.y();
      if (dx * dx + dy * dy > reach * reach) continue;
      const double depth = verify::penetration_depth(cutter_, centre, axis, sm.p);
      deepest = std::max(deepest, depth);
      depths_.push_back(DepthAtSample{depth, old.sample});
    }
    return refine_deepest(centre, axis, kMotionRefinedMaxima, kMotionParamStep);
  }

 private:
  /// The samples within reach + kShellSlackMm of a base pose that could become the deepest or start a
  /// search while no cutter point moves more than kShellSlackMm from it, deepest first. A pose that
  /// moved by m: depths change by at most m, and the deepest by at least -m, so a sample more than
  /// 2 slack + coverage below the base's deepest can never count.
  struct MotionShell {
    bool valid = false;
    Vec3 tip{0, 0, 0}, axis{0, 0, 1};
    std::vector<DepthAtSample> samples;
    [[nodiscard]] double movement_from_base(const Vec3& t, const Vec3& a, double core_radius) const {
      if (!valid) return kInf;
      return (t - tip).norm() + core_radius * std::atan2(axis.cross(a).norm(), axis.dot(a));
    }
  };

  void rebuild_shell(const Vec3& tip, const Vec3& axis, const Vec3& centre) {
    shell_.valid = true;
    shell_.tip = tip;
    shell_.axis = axis;
    shell_.samples.clear();
    const std::vector<FaceSample>& samples = samples_.samples();
    double deepest = -kInf;
    samples_.for_each_within(Vec2(centre.x(), centre.y()), verify::cutter_reach(cutter_) + kShellSlackMm,
                             [&](const FaceSample& s) {
                               const double depth = verify::penetration_depth(cutter_, centre, axis, s.p);
                               deepest = std::max(deepest, depth);
                               shell_.samples.push_back(DepthAtSample{depth, static_cast<int>(&s - samples.data())});
                             });
    const double keep = deepest - 2 * kShellSlackMm - samples_.coverage_mm();
    std::erase_if(shell_.samples, [&](const DepthAtSample& d) { return d.depth < keep; });
    std::sort(shell_.samples.begin(), shell_.samples.end(),
              [](const DepthAtSample& a, const DepthAtSample& b) { return a.depth > b.depth; });
  }

  /// Depth of the samples within reach (every point of the cutter lies within Ro + Ri of C, so within
  /// that horizontal distance), then a pattern search from the deepest few.
  /// The samples are gathered a little beyond reach, for the exhaustive search's cells (bound_deepest);
  /// with none within reach there is no surface in reach.
  verify::PoseDepth find_deepest_point(const Vec3& centre, const Vec3& axis) {
    depths_.clear();
    const std::vector<FaceSample>& samples = samples_.samples();
    const double reach = verify::cutter_reach(cutter_);
    bool any_in_reach = false;
    samples_.for_each_within(Vec2(centre.x(), centre.y()), reach + kBoundGatherCoverages * samples_.coverage_mm(),
                             [&](const FaceSample& s) {
                               const double dx = s.p.x() - centre.x(), dy = s.p.y() - centre.y();
                               any_in_reach = any_in_reach || dx * dx + dy * dy <= reach * reach;
                               depths_.push_back(DepthAtSample{verify::penetration_depth(cutter_, centre, axis, s.p),
                                                               static_cast<int>(&s - samples.data())});
                             });
    if (!any_in_reach) depths_.clear();
    return refine_deepest(centre, axis, kRefinedMaxima, kDepthParamStep);
  }

  /// The point of face `f` at normalised parameter t.
  [[nodiscard]] Vec3 point_at(int f, const Vec2& t) const {
    return part_.faces()[f].surface->point(samples_.grid(f).parameter(t));
  }
  /// Whether t is a parameter of face `f` (inside its trim; an untrimmed face: always).
  [[nodiscard]] bool inside(int f, const Vec2& t) const {
    const FaceGrid& g = samples_.grid(f);
    return !g.trimmed || part_.faces()[f].contains(g.parameter(t));
  }

  /// A pattern search in the sample's face to `final_step` from the deepest few (`starts`) samples of
  /// depths_.
  verify::PoseDepth refine_deepest(const Vec3& centre, const Vec3& axis, int starts_at_most, double final_step) {
    verify::PoseDepth out;
    const std::vector<FaceSample>& samples = samples_.samples();
    if (depths_.empty()) return out;  // no surface in reach: the depth stays -infinity
    const SearchStarts starts = separated_deepest(depths_, samples_, starts_at_most);
    for (int c = 0; c < starts.count; ++c) {
      const FaceSample& start = samples[starts.sample[c]];
      const int f = start.face;
      auto depth_at = [&](const Vec2& t) { return verify::penetration_depth(cutter_, centre, axis, point_at(f, t)); };
      auto in_face = [&](const Vec2& t) { return inside(f, t); };
      const SearchResult r = maximise_on_face(depth_at, in_face, start.t, samples_.grid(f).t_step(), final_step);
      if (r.value > out.depth) out = verify::PoseDepth{r.value, point_at(f, r.t), f};
    }
    return out;
  }

  /// A cell [lo, hi] of face `face`'s normalised parameters with a point c in it of known depth.
  struct Cell {
    int face;
    Vec2 lo, hi, c;
    double depth;
    int level;
  };

  /// Whether a cell of a trimmed face lies wholly outside its trim: its point c is outside and no
  /// trimming edge meets the cell (so no part of the trim, holes included, is inside it).
  [[nodiscard]] bool outside_trim(const Cell& cell) const {
    if (inside(cell.face, cell.c)) return false;
    const FaceGrid& g = samples_.grid(cell.face);
    const Vec2 lo = g.parameter(cell.lo), hi = g.parameter(cell.hi);
    for (const ParamLoop& loop : part_.faces()[cell.face].trim)
      for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
        if (segment_meets_box(loop[j], loop[i], lo, hi)) return false;
    return true;
  }
  /// Liang-Barsky: whether the segment a -> b meets the box [lo, hi].
  static bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
    double s0 = 0, s1 = 1;
    const Vec2 d = b - a;
    for (int k = 0; k < 2; ++k) {
      if (d[k] == 0) {
        if (a[k] < lo[k] || a[k] > hi[k]) return false;
        continue;
      }
      double r0 = (lo[k] - a[k]) / d[k], r1 = (hi[k] - a[k]) / d[k];
      if (r0 > r1) std::swap(r0, r1);
      s0 = std::max(s0, r0), s1 = std::min(s1, r1);
      if (s0 > s1) return false;
    }
    return true;
  }

  /// The exhaustive search (docs/verifier.md, "Exhaustive search"): the parameter domain around the
  /// samples within reach is cut into cells, one per grid sample (a trimmed face: also the grid cells
  /// around its samples, inside the trim or not), and every cell is halved until a proved bound
  /// (verify/depth_bound.h) shows no point in it deeper than the deepest found plus the slack. Points
  /// evaluated on the way that lie in the face (inside its trim) and within reach improve `best`.
  /// Records the bound proved and the cells bounded in `out`.
  void bound_deepest(const Vec3& centre, const Vec3& axis, verify::PoseDepth& best, PositionCheck& out) {
    const double slack = verify::depth_bound_slack(options_);
    const double reach = verify::cutter_reach(cutter_);
    cells_.clear();
    keys_.clear();
    const auto consider = [&](int f, const Vec2& t, const Vec3& p, double depth) {
      if (depth > best.depth && (p - centre).norm() <= reach && inside(f, t)) best = verify::PoseDepth{depth, p, f};
    };
    double proved = best.depth;  // the largest bound of a cell discarded, or of one left when the budget ran out
    long long bounded = 0;
    // A cell is discarded once it cannot hold a point deeper than the deepest found plus the slack; while
    // the deepest found is within the tolerance and that would reach past it, only once it cannot hold a
    // gouge at all (so that the verdict is proved either way).
    const double tolerance = options_.tolerance_mm;
    const auto threshold = [&] {
      return best.depth <= tolerance && best.depth + slack > tolerance ? tolerance : best.depth + slack;
    };
    // The cell of grid point (a, b) of face f; `sample`: its point and depth, where it is a sample.
    const auto grid_cell = [&](int f, long long a, long long b, const Vec3* sample, double sample_depth) {
      const FaceGrid& g = samples_.grid(f);
      const Vec2 step = g.t_step();
      const Vec2 c(static_cast<double>(a) / g.steps_u, static_cast<double>(b) / g.steps_v);
      const Vec3 p = sample ? *sample : point_at(f, c);
      const double depth = sample ? sample_depth : verify::penetration_depth(cutter_, centre, axis, p);
      const Cell cell{f, (c - 0.5 * step).cwiseMax(0.0), (c + 0.5 * step).cwiseMin(1.0), c, depth, 0};
      consider(f, c, p, depth);
      // Most cells are ruled out by the first-order bound at once: they never reach the stack.
      const double bound = verify::first_order_bound(
          depth, (cell.hi - c).cwiseMax(c - cell.lo).cwiseProduct(g.hi - g.lo), bounds_[f]);
      if (bound <= threshold()) {
        proved = std::max(proved, bound);
        ++bounded;
        return;
      }
      cells_.push_back(cell);
    };
    // The samples find_deepest_point gathered (within reach plus the margin), with their depths.
    for (const DepthAtSample& d : depths_) {
      const FaceSample& s = samples_.samples()[d.sample];
      const FaceGrid& g = samples_.grid(s.face);
      const long long a = std::llround(s.t.x() * g.steps_u), b = std::llround(s.t.y() * g.steps_v);
      if (!g.trimmed) {
        grid_cell(s.face, a, b, &s.p, d.depth);
        continue;
      }
      for (long long da = -1; da <= 1; ++da)
        for (long long db = -1; db <= 1; ++db) {
          const long long ga = a + da, gb = b + db;
          if (ga < 0 || gb < 0 || ga > g.steps_u || gb > g.steps_v) continue;
          keys_.push_back((static_cast<long long>(s.face) << 48) | (ga << 24) | gb);
        }
    }
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
    for (const long long key : keys_)
      grid_cell(static_cast<int>(key >> 48), (key >> 24) & 0xffffff, key & 0xffffff, nullptr, 0);
    while (!cells_.empty()) {
      const Cell cell = cells_.back();
      cells_.pop_back();
      ++bounded;
      const FaceGrid& g = samples_.grid(cell.face);
      const verify::FaceBounds& fb = bounds_[cell.face];
      const Vec2 range = g.hi - g.lo;
      const Vec2 reach_uv = (cell.hi - cell.c).cwiseMax(cell.c - cell.lo).cwiseProduct(range);
      double bound = verify::first_order_bound(cell.depth, reach_uv, fb);
      const Face& face = *part_.faces()[cell.face].surface;
      if (bound > threshold() && fb.second && !face.creased_within(g.parameter(cell.lo), g.parameter(cell.hi))) {
        const Vec2 uv = g.parameter(cell.c);
        const SurfaceJet jet = face.jet(uv);
        const verify::CorePoint core = verify::core_point(cutter_, centre, axis, jet.p);
        bound = std::min(bound, verify::second_order_bound(cutter_, core, jet, reach_uv, fb));
      }
      if (bound <= threshold() || (g.trimmed && outside_trim(cell))) {
        if (bound <= threshold()) proved = std::max(proved, bound);
        continue;
      }
      if (bounded >= kMaxBoundCells || cell.level >= kMaxBoundLevel) {
        proved = std::max(proved, bound);  // given up: the bound stays as it is
        continue;
      }
      const Vec2 mid = 0.5 * (cell.lo + cell.hi);
      for (int q = 0; q < 4; ++q) {
        Cell child{cell.face, cell.lo, cell.hi, Vec2::Zero(), 0, cell.level + 1};
        (q & 1 ? child.lo : child.hi).x() = mid.x();
        (q & 2 ? child.lo : child.hi).y() = mid.y();
        child.c = 0.5 * (child.lo + child.hi);
        const Vec3 p = point_at(cell.face, child.c);
        child.depth = verify::penetration_depth(cutter_, centre, axis, p);
        consider(cell.face, child.c, p, child.depth);
        cells_.push_back(child);
      }
    }
    out.depth_bound_mm = std::max(proved, best.depth);
    out.bound_cells = bounded;
  }

  void measure_contact(const Vec3& p, const Vec3& centre, const Vec3& axis, double& to_surface, double& to_tool) {
    to_surface = distance_to_surface(p);
    to_tool = verify::distance_to_tool_surface(cutter_, centre, axis, p);
  }

  /// min |S(u, v) - p| over the part: per face with a sample within reach horizontally (else over all
  /// samples, the one face of the nearest), a pattern search on -|S - p|^2 inside the face's trim from
  /// that face's nearest sample; the least of them.
  double distance_to_surface(const Vec3& p) {
    std::fill(nearest_.begin(), nearest_.end(), Nearest{});
    auto consider = [&](const FaceSample& s) {
      const double d2 = (s.p - p).squaredNorm();
      Nearest& n = nearest_[s.face];
      if (d2 < n.d2) n = Nearest{&s, d2};
    };
    samples_.for_each_within(Vec2(p.x(), p.y()), verify::cutter_reach(cutter_), consider);
    const bool any = std::any_of(nearest_.begin(), nearest_.end(), [](const Nearest& n) { return n.sample != nullptr; });
    if (!any) {
      Nearest overall;
      for (const FaceSample& s : samples_.samples()) {
        const double d2 = (s.p - p).squaredNorm();
        if (d2 < overall.d2) overall = Nearest{&s, d2};
      }
      if (overall.sample == nullptr) return kInf;  // no samples at all (cannot happen for a valid part)
      nearest_[overall.sample->face] = overall;
    }
    double best = kInf;
    for (int f = 0; f < static_cast<int>(nearest_.size()); ++f) {
      if (nearest_[f].sample == nullptr) continue;
      auto closeness = [&](const Vec2& t) { return -(point_at(f, t) - p).squaredNorm(); };
      auto in_face = [&](const Vec2& t) { return inside(f, t); };
      const SearchResult r =
          maximise_on_face(closeness, in_face, nearest_[f].sample->t, samples_.grid(f).t_step(), kContactParamStep);
      best = std::min(best, std::sqrt(-r.value));
    }
    return best;
  }

  struct Nearest {
    const FaceSample* sample = nullptr;
    double d2 = kInf;
  };

  const Part& part_;
  const Cutter& cutter_;
  const VerifyOptions& options_;
  FaceSamples samples_;
  std::vector<DepthAtSample> depths_;  // reused for every position
  std::vector<verify::FaceBounds> bounds_;  // per face, for the exhaustive search
  bool second_order_ = false;               // every face has second-derivative bounds: the search runs
  std::vector<Cell> cells_;                 // the exhaustive search's stack, reused
  std::vector<long long> keys_;             // grid cells of trimmed faces: (face, a, b), deduplicated
  std::vector<Nearest> nearest_;       // per face, reused for every contact
  MotionShell shell_;                  // for the poses of the motion
};

/// No point of the part is higher than this: per face, no point is above its hull box, and every point
/// is within the coverage of a sample of the face (verify/face_samples.h).
double part_top_z(const Part& part, const FaceSamples& samples) {
  double top = -kInf;
  for (int f = 0; f < samples.faces(); ++f)
    top = std::max(top, std::min(part.faces()[f].surface->hull_box().max.z(),
                                 samples.grid(f).highest_sample_z + samples.coverage_mm()));
  return top;
}

/// A part that holds `patch` without owning it (the caller keeps it alive for the call).
Part part_of_patch(const BezierPatch& patch) {
  return Part::of_faces("patch", {PartFace{std::shared_ptr<const Face>(&patch, [](const Face*) {}), {}, "patch"}});
}

VerifyReport verify_faces(const Toolpath& path, const Part& part, const Cutter& cutter, const VerifyOptions& options) {
  PositionVerifier verifier(part, cutter, options);
  VerifyReport report;
  const FaceSamples& samples = verifier.samples();
  report.faces = samples.faces();
  report.samples = static_cast<long long>(samples.samples().size());
  report.grid_u = samples.grid(0).steps_u + 1;
  report.grid_v = samples.grid(0).steps_v + 1;
  report.second_order_bound = verifier.second_order();
  for (const PartFace& f : part.faces()) report.face_labels.push_back(f.label);
  verify::check_toolpath(
      path, cutter, options, part_top_z(part, samples),
      [&](const ToolPosition& pos, int i) { return verifier.check(pos, i); },
      [&](const Vec3& tip, const Vec3& axis) { return verifier.depth_of_pose(tip, axis); }, report);
  std::vector<Vec3> points;
  points.reserve(samples.samples().size());
  for (const FaceSample& s : samples.samples()) points.push_back(s.p);
  verify::check_tool_body(path, cutter, options, verify::BodyPoints(std::move(points), samples.coverage_mm()), report);
  return report;
}

}  // namespace

VerifyReport verify_toolpath(const Toolpath& path, const Part& part, const Cutter& cutter,
                             const VerifyOptions& options) {
  if (const TriangleMesh* mesh = part.mesh()) return verify_toolpath(path, *mesh, cutter, options);
  verify::check_inputs(path, cutter, options);
  options.body.validate(cutter);
  return verify_faces(path, part, cutter, options);
}

VerifyReport verify_toolpath(const Toolpath& path, const BezierPatch& patch, const Cutter& cutter,
                             const VerifyOptions& options) {
  return verify_toolpath(path, part_of_patch(patch), cutter, options);
}

}  // namespace vcrf
