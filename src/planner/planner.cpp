#include "vcrf/planner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "planner/axial_clearance.h"
#include "planner/body_clearance.h"
#include "planner/full_grid.h"
#include "planner/local_tilt_limit.h"
#include "planner/orientation/oriented_drop.h"
#include "planner/parallel_chunks.h"
#include "planner/pass_memory.h"
#include "planner/pivot_frame.h"
#include "planner/pose_interference.h"
#include "planner/surface_search.h"
#include "rays/circular_ray.h"
#include "rays/ray_batch.h"
#include "rays/vertical_ray.h"
#include "sampling/sample_neighbours.h"
#include "sampling/shadow_index.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180;
/// Radius about P inside which a second contact counts as P's own limit, as a fraction of Ri (0.05 mm
/// at the paper's Ri = 6 mm): there the circular rays' angles tend, direction by direction, to finite
/// limits as the point nears P (docs/method.md, "Tilt limit at P"), and carry an error of about theta / r
/// from an error theta in P's tangent plane. Both depend on the distance to P relative to the tool, so
/// the radius scales with it: a fixed 0.05 mm swallowed every second contact of the paper's tool scaled
/// to 1e-3 (the tool turned to P's curvature limit through them), and at 1e3 to 1e4 let a spurious
/// contact 0.07 mm from P stop the tilt short (tests/geometry/hostile_geometry_test.cpp).
constexpr double kNearPPerRi = 0.05 / 6;
/// The drop is refined until its moves gain less than this (mm), far below any drop tolerance: the
/// circular rays fired from P's neighbourhood are only as good as P and the tool's height (an error
/// that tilts the tool's tangent plane at P by theta moves their angles by about theta / r at distance r).
constexpr double kDropSettle = 1e-13;
/// Circular rays are not fired from within this distance of P (mm): the closed form's B = |S - O1|^2 - Ri^2
/// vanishes at P and loses digits near it (relative error ~1e-14 mm^2 / B, with B ~ r^2). For tools
/// smaller than the paper's it shrinks with Ri (kExclusionPerRi, 1e-3 mm at Ri = 6 mm), as kNearPPerRi
/// does; it does not grow past 1e-3 mm for larger ones: where P is not smooth (a corner) P's limit is
/// read from the rays at this distance, and its error grows with it (Ri / 6000 = 2.5e-3 mm let a torus of
/// Ri = 15 mm turn 1.5 um into the corner of a part smaller than itself).
constexpr double kExclusion = 1e-3;
constexpr double kExclusionPerRi = kExclusion / 6;
/// Radius about P, in sample spacings, inside which circular-ray searches run in polar coordinates
/// about P: the angles form a cone at P, whose valley a search in (u, v) would crawl down.
constexpr double kPolarZoneSpacings = 3;
/// Discrete minima offered per circular-ray search, as a multiple of the searches spent on them.
constexpr int kStartsOffered = 4;
/// More starts than samples in any shadow is a typing error; the bound keeps kStartsOffered * starts an int.
constexpr int kMaxStartsPerSearch = 100000;
/// The polar grid about P: radii (log-spaced from near_p_mm to the polar zone) x directions, and how many of
/// its discrete minima start searches. Where the surface is not smooth at P (meshes, patch edges) the
/// valleys running out from P are narrow and the grid is finer.
struct PolarGrid {
  int radii, angles, starts;
};
constexpr PolarGrid kPolarSmooth{6, 24, 2};
constexpr PolarGrid kPolarRough{12, 48, 4};
/// Warm starts: a sample start this close to a separate contact already found (in sample spacings) is in
/// that contact's region and not searched again; the samples' own rays (the safety net) still hold the
/// turn to theirs there.
constexpr double kSameRegionSpacings = 2;
/// The final check refines every local maximum of the samples' axial clearance within this many sample
/// spacings of touching (src/planner/pose_interference.h): a basin's peak rising more than that above its
/// best sample would need a slope above 1 in the tool's frame.
constexpr double kCheckBandSpacings = 1.0;
/// Its refinements stop once steps move less than this fraction of the drop tolerance (its question is
/// only whether anything is deeper than that tolerance).
constexpr double kCheckStopFraction = 0.1;
/// Re-drops the final check may make at one position (each lifts the tool onto the deepest point found).
constexpr int kMaxRedrops = 4;
/// Halvings of the tilt when the final check turns a pose back to a lower tilt.
constexpr int kMaxTiltHalvings = 60;
/// Lifts along the axis onto an exact surface the final check may make at one position.
constexpr int kMaxLifts = 4;

/// A drop found by the final check: the insert-centre plane's height and the first contact.
struct DropFound {
  double centre_z;
  SurfacePoint p;
};

/// What one sense of rotation found.
struct SenseOutcome {
  double separate = kInf;  // smallest turn to a separate contact (radians)
  SurfacePoint q;
  double limit = kInf;     // largest turn before cutting in at P
  int evaluations = 0;
};

/// Longest run of one pass planned in order (warm starts): longer passes are cut into runs of this many
/// points, each starting cold, so that a footprint of a few long passes still spreads over the threads.
constexpr std::size_t kMaxRun = 64;

/// Where each run of footprint points starts (and, last, the footprint's size): a run is a stretch of
/// consecutive points of the same pass, at most kMaxRun long.
std::vector<std::size_t> pass_runs(const std::vector<FootprintPoint>& footprint) {
  std::vector<std::size_t> starts{0};
  for (std::size_t k = 1; k < footprint.size(); ++k)
    if (footprint[k].pass != footprint[k - 1].pass || k - starts.back() == kMaxRun) starts.push_back(k);
  starts.push_back(footprint.size());
  return starts;
}

}  // namespace

/// A start of one sense's searches (Planner::Impl::search_sense).
struct SenseStart {
  int face;
  Vec2 param;
  bool polar;         // in polar coordinates about P (P's face only)
  double cost, rise;  // the start's own cost and rise (DiscreteMinimum)
  bool first;         // the previous position's Q: searched first, not out of the budget
};

/// Scratch for planning positions one after another, reused so that the hot loop does not allocate
/// once every vector has grown to its largest (the searches' and the polishing's own scratch aside:
/// on a mesh, polishing keeps its edge and facet answers per call).
struct Planner::Workspace {
  std::vector<int> ids;             // samples selected by the shadow index
  std::vector<double> cost;         // cost of each of them
  std::vector<double> by_sample;    // cost indexed by sample, +infinity outside the selection
  std::vector<double> turn[2];      // each selected sample's circular-ray turn, positive and negative sense
  SampleCoordinates coords;         // the selected samples' coordinates, for the batch rays
  std::vector<double> local[3];     // each selected sample in the pivot frame (x, y, s), for the batch rays
  std::vector<int> body_ids;        // samples within reach of the tool's body
  AxialTouchScratch touch;          // for the final touch on an exact surface (smooth models of meshes)
  PassMemory memory;                // the previous position of the pass being planned (warm starts)
  PoseCheckScratch check;           // for the final interference check
  AxialTouchScratch oriented;       // for the drop along an orientation policy's axis
  std::vector<DiscreteMinimum> minima;  // the starts of the drop's or of a sense's searches
  std::vector<PolarStart> polar;    // a sense's polar starts about P
  PolarScratch polar_grid;          // their grid
  std::vector<SenseStart> from_list;  // a sense's starts, in the order searched
  std::vector<Vec3> ends, found;    // where a sense's searches ended; its separate contacts (warm)
  explicit Workspace(int samples) : by_sample(samples, kInf) {}
};

struct Planner::Impl {
  const PartSurface& surface;
  Cutter cutter;
  PlanOptions opt;
  ShadowIndex index;
  SampleNeighbours neighbours;
  // Refinement stops when a step moves less than step_stop_mm on the surface, or when the last moves
  // gained less than tilt_settle (radians) in a circular-ray search (kDropSettle for the drop). Steps of a
  // hundredth of the tolerances leave smooth optima far inside them (errors ~ step^2) and non-smooth
  // ones (domain edges) within them.
  double step_stop_mm;
  double tilt_settle;
  double polar_zone_mm;  // circular-ray searches this close to P run in polar coordinates about P
  double near_p_mm;      // a second contact this close to P is P's own limit (kNearPPerRi)
  double exclusion_mm;   // no circular ray is fired this close to P (kExclusion)

  Impl(const PartSurface& s, const Cutter& c, const PlanOptions& o)
      : surface(s),
        cutter(c),
        opt(o),
        index(s.samples()),
        neighbours(s.samples()),
        step_stop_mm(0.01 * std::min(o.drop_tolerance_mm, o.tilt_tolerance_deg * kDeg * c.ri)),
        tilt_settle(1e-3 * o.tilt_tolerance_deg * kDeg),
        polar_zone_mm(kPolarZoneSpacings * s.samples().spacing_mm),
        near_p_mm(kNearPPerRi * c.ri),
        exclusion_mm(std::min(kExclusion, kExclusionPerRi * c.ri)) {}

  // Where the surface stands in for an exact one (a smooth fit to a mesh), each pose finally touches that.
  std::unique_ptr<IndexedSurface> exact =
      surface.clearance_surface() ? std::make_unique<IndexedSurface>(*surface.clearance_surface()) : nullptr;
  // The surface axial gaps are measured on: the exact one, else the planning surface with its own index.
  ExactSurface gap_surface() const { return exact ? exact->view : ExactSurface{surface, index, neighbours}; }

  // The orientation policy's rule (nullptr: the paper's vertical drop and frame).
  std::unique_ptr<OrientationRule> orientation = make_orientation_rule(opt.orientation.policy);

  // The tool's body, shank and holder, bottom up (vcrf/tool_body.h).
  std::vector<ToolCylinder> body = opt.body.cylinders(cutter);

  PositionReport plan(const Vec2& xy, PositionKind kind, Workspace& work) const {
    PositionReport report = plan_on_surface(xy, kind, work);
    if (exact) report.evaluations += touch_exact_surface(report.position, work.touch);
    if (opt.check_poses) final_check(xy, kind, report, work);
    check_body(report.position, work.body_ids);
    return report;
  }
  /// The final interference check of a chosen cut pose, on the exact surface, and its corrections
  /// (docs/method.md, "Final interference check").
  void final_check(const Vec2& xy, PositionKind kind, PositionReport& report, Workspace& work) const;
  /// pose_interference on `s`, its work added to `report`.
  PoseInterference interference(const ExactSurface& s, const ToolPosition& pose, Workspace& work,
                                PositionReport& report) const {
    const PoseInterference hit = pose_interference(s, cutter, pose, kCheckBandSpacings * s.surface.samples().spacing_mm,
                                                   kCheckStopFraction * opt.drop_tolerance_mm, opt.drop_tolerance_mm, work.check);
    report.check_refined += hit.refined;
    report.evaluations += hit.evaluations;
    return hit;
  }
  /// Marks a cut pose BodyCollision when a sample of the planning surface (or of the exact one it
  /// stands in for) lies deeper than the drop tolerance inside the body, shank or holder.
  void check_body(ToolPosition& pos, std::vector<int>& ids) const {
    if (pos.kind != PositionKind::Cut || pos.status == ContactStatus::NoSurface || !pos.p1) return;
    const auto hit = [&](const PartSurface& s, const ShadowIndex& idx) {
      return deepest_body_intrusion(body, pos.tip, pos.axis, s.samples(), idx, s.bounds().max.z(),
                                    opt.drop_tolerance_mm, ids).has_value();
    };
    if (hit(surface, index) || (exact && hit(exact->view.surface, exact->index)))
      pos.status = ContactStatus::BodyCollision;
  }
  /// Plans on the planning surface; with `found`, from that drop instead of the drop's own search.
  PositionReport plan_on_surface(const Vec2& xy, PositionKind kind, Workspace& work,
                                 const std::optional<DropFound>& found = std::nullopt) const;
  /// Moves a cut pose along its axis to touch the exact surface; returns the evaluations spent.
  int touch_exact_surface(ToolPosition& pos, AxialTouchScratch& scratch) const;
  /// `known_limit`: an upper bound of P's own limit in this sense (the closed form where P is smooth).
  /// `warm`: the position has a neighbour's memory; `warm_q`: where to search first (the neighbour's Q in
  /// this sense), if any.
  SenseOutcome search_sense(int sense, const PivotFrame& frame, const SurfacePoint& p, bool smooth_at_p,
                            double known_limit, bool warm, const std::optional<SurfacePoint>& warm_q,
                            Workspace& work) const;
  /// Starts for local searches: the discrete local minima of work.cost over work.ids, best first, into
  /// work.minima.
  const std::vector<DiscreteMinimum>& starts(Workspace& work, int count) const {
    discrete_local_minima_with_rise(work.ids, work.cost, neighbours, work.by_sample, count, work.minima);
    return work.minima;
  }
};

Planner::Planner(const PartSurface& surface, const Cutter& cutter, const PlanOptions& options) {
  cutter.validate();
  std::ostringstream msg;
  if (!(options.drop_tolerance_mm > 0) || !std::isfinite(options.drop_tolerance_mm))
    msg << "drop tolerance must be a positive number of mm";
  else if (!(options.tilt_tolerance_deg > 0) || !std::isfinite(options.tilt_tolerance_deg))
    msg << "tilt tolerance must be a positive number of degrees";
  else if (!(options.max_tilt_deg > 0 && options.max_tilt_deg < 180))
    msg << "maximum tilt must be between 0 and 180 degrees";
  else if (!std::isfinite(options.lift_clearance_mm) || options.lift_clearance_mm < 0)
    msg << "lift clearance must be a non-negative number of mm";
  else if (!std::isfinite(options.full_grid_spacing_mm) || options.full_grid_spacing_mm < 0)
    msg << "full-grid spacing must be a non-negative number of mm (0: from the drop tolerance)";
  else if (options.starts_per_search < 1 || options.starts_per_search > kMaxStartsPerSearch)
    msg << "starts per search must be 1 to " << kMaxStartsPerSearch << ", got " << options.starts_per_search;
  else if (options.drop_only && options.strategy == PlanStrategy::FullGrid)
    msg << "drop-only is a mode of the refined strategy, not of the full-grid baseline";
  else if (options.drop_only && options.orientation.policy != OrientationPolicy::Paper)
    msg << "drop-only leaves the tool vertical: it takes no orientation policy (the " << to_string(options.orientation.policy)
        << " orientation was asked)";
  else if (options.orientation.policy != OrientationPolicy::Paper && options.strategy == PlanStrategy::FullGrid)
    msg << "the " << to_string(options.orientation.policy)
        << " orientation runs on the refined strategy only (full-grid is the paper's baseline)";
  else if (options.orientation.policy != OrientationPolicy::Paper &&
           !(options.orientation.feed_direction.allFinite() && options.orientation.feed_direction.norm() > 0))
    msg << "the feed direction of an orientation policy must be a finite, non-zero XY vector";
  if (!msg.str().empty()) throw InputError(msg.str());
  if (surface.samples().size() == 0) throw InputError("the surface has no samples");
  options.body.validate(cutter);
  PlanOptions settled = options;
  if (settled.orientation.policy != OrientationPolicy::Paper) settled.orientation.feed_direction.normalize();
  impl_ = std::make_unique<Impl>(surface, cutter, settled);
}

Planner::~Planner() = default;

const std::vector<ToolCylinder>& Planner::tool_body() const { return impl_->body; }

PositionReport Planner::plan_position(const Vec2& xy, PositionKind kind) const {
  Workspace work(impl_->surface.samples().size());
  return impl_->plan(xy, kind, work);
}

std::vector<PositionReport> Planner::plan_reports(const std::vector<FootprintPoint>& footprint,
                                                 const PlanExecution& run) const {
  if (footprint.empty()) throw InputError("the footprint is empty: no positions to plan");
  std::vector<PositionReport> reports(footprint.size());
  // The jobs are runs of consecutive points of one pass, each planned in order from a memory of its
  // own (warm starts): the runs depend on the footprint alone, so the result does not depend on which
  // worker plans a run, nor on how many there are.
  const std::vector<std::size_t> run_starts = pass_runs(footprint);
  std::atomic<std::size_t> planned{0};
  const auto plan_runs = [&](Workspace& work, std::size_t first, std::size_t last) {
    for (std::size_t r = first; r < last; ++r) {
      work.memory = {};
      for (std::size_t k = run_starts[r]; k < run_starts[r + 1]; ++k) {
        const FootprintPoint& f = footprint[k];
        reports[k] = impl_->plan(f.xy, f.kind, work);
        reports[k].position.pass = f.pass;
        reports[k].position.index = f.index;
      }
      planned += run_starts[r + 1] - run_starts[r];
    }
  };
  PlanProgress progress;
  if (run.progress) progress = [&](std::size_t, std::size_t) { run.progress(planned.load(), footprint.size()); };
  const int samples = impl_->surface.samples().size();
  for_each_chunk(run_starts.size() - 1, resolve_thread_count(run.threads), progress,
                 [&] { return std::make_unique<Workspace>(samples); }, plan_runs);
  const bool any_contact = std::any_of(reports.begin(), reports.end(), [](const PositionReport& r) {
    return r.position.kind == PositionKind::Cut && r.position.status != ContactStatus::NoSurface;
  });
  if (!any_contact) throw InputError("the footprint lies entirely off the surface: no cut position touches it");
  return reports;
}

Toolpath Planner::plan(const std::vector<FootprintPoint>& footprint, const PlanExecution& run) const {
  Toolpath path;
  path.positions.reserve(footprint.size());
  for (PositionReport& r : plan_reports(footprint, run)) path.positions.push_back(r.position);
  return path;
}

SenseOutcome Planner::Impl::search_sense(int sense, const PivotFrame& frame, const SurfacePoint& p,
                                         bool smooth_at_p, double known_limit, bool warm,
                                         const std::optional<SurfacePoint>& warm_q, Workspace& work) const {
  const SampleSet& samples = surface.samples();
  const double max_tilt = opt.max_tilt_deg * kDeg;
  SenseOutcome out;
  // Every ray fired counts: the polar grid, the searches, the polishing.
  const auto turn = [&](const Vec3& s) {
    if ((s - p.p).squaredNorm() < exclusion_mm * exclusion_mm) return kInf;
    ++out.evaluations;
    const double beta = fire_circular_ray(cutter, frame.local(s), sense);
    return beta <= max_tilt ? beta : kInf;
  };
  work.cost = work.turn[sense > 0 ? 0 : 1];  // the samples' own rays, fired once for both senses
  const PointCost cost_fn = turn;
  // What `turn` is, for the closed forms of a mesh's facets (TurnTouchShape).
  const TurnTouchShape turn_shape{frame.origin, frame.e, frame.t, frame.a, cutter.ro, cutter.ri, sense, max_tilt,
                                  p.p, exclusion_mm};
  // Starts whose basin an earlier search already ended in are skipped, so that the searches spent are
  // on distinct basins; ends in P's neighbourhood do not count, P's cone spans many basins' starts.
  std::vector<Vec3>& ends = work.ends;
  ends.clear();
  // P's neighbourhood is scanned on a polar grid of its own, whatever the samples there say.
  std::vector<SenseStart>& from_list = work.from_list;
  from_list.clear();
  const auto near_p = [&](int face, const Vec3& at) { return face == p.face && (at - p.p).norm() < polar_zone_mm; };
  if (warm_q) from_list.push_back({warm_q->face, warm_q->param, near_p(warm_q->face, warm_q->p), -kInf, kInf, true});
  const PolarGrid grid = smooth_at_p ? kPolarSmooth : kPolarRough;
  polar_starts_with_rise(surface, p, cost_fn, near_p_mm, polar_zone_mm, grid.radii, grid.angles, grid.starts,
                         work.polar_grid, work.polar);
  for (const PolarStart& g : work.polar) from_list.push_back({p.face, g.param, true, g.cost, g.rise, false});
  for (const DiscreteMinimum& m : starts(work, kStartsOffered * opt.starts_per_search)) {
    const int face = samples.face_of(m.id);
    from_list.push_back({face, samples.params[m.id], near_p(face, samples.points[m.id]), m.cost, m.rise, false});
  }
  // With a warm start, a start is searched only if its basin may hold a turn that changes the outcome:
  // one below the best separate contact so far or P's limit, within the tilt tolerance (a separate
  // contact that close to the limit counts as a second contact).
  const double tie = opt.tilt_tolerance_deg * kDeg;
  const auto outcome_bound = [&] {
    return std::min(out.separate, smooth_at_p ? known_limit : std::min(out.limit, known_limit));
  };
  // Warm: the separate contacts found so far. A start within kSameRegionSpacings of one is in that
  // contact's region: the many discrete minima along one long, flat valley (a nearly conforming
  // contact) would each end where the first search ended.
  std::vector<Vec3>& found = work.found;
  found.clear();
  const auto in_found_region = [&](const Vec3& at) {
    return std::any_of(found.begin(), found.end(), [&](const Vec3& e) {
      return (e - at).norm() < kSameRegionSpacings * samples.spacing_mm;
    });
  };
  int searches = 0;
  for (const auto& [face, from, polar, start_cost, rise, first] : from_list) {
    if (searches == opt.starts_per_search + grid.starts) break;
    if (warm && !first) {
      // A start skipped still counts against the budget: warm, no start is searched that a cold start
      // would not search (but the neighbour's Q). Polar starts take their rise on the polar grid: a
      // grid that stays above the outcome can still hide a lower valley running out from P between
      // its directions (measured: a random patch gouged by 9e-4 mm when they were held to the grid's
      // own values).
      if (!may_improve(start_cost, rise, outcome_bound(), -tie)) {
        ++searches;
        continue;
      }
    }
    const Vec3 s0 = surface.point(face, from);
    if (std::any_of(ends.begin(), ends.end(), [&](const Vec3& e) { return (e - s0).norm() < samples.spacing_mm; })) continue;
    if (warm && !first && !polar && in_found_region(s0)) {
      ++searches;
      continue;
    }
    if (!first) ++searches;
    // Searches near P run about P, in polar coordinates; one that leaves that zone, or enters it,
    // carries on in the other coordinates.
    const auto around_p = [&](const Vec2& at) {
      // Where P is smooth its limit is the closed form (within near_p_mm): a search that runs down there
      // has found P's limit and stops; elsewhere it runs on to the rays' own values next to P.
      return smooth_at_p ? search_around(surface, p, at, cost_fn, near_p_mm, polar_zone_mm, step_stop_mm, tilt_settle, true)
                         : search_around(surface, p, at, cost_fn, exclusion_mm, polar_zone_mm, step_stop_mm, tilt_settle);
    };
    SurfaceSearchResult r =
        polar ? around_p(from)
              : search_in_parameters(surface, face, from, cost_fn, step_stop_mm, tilt_settle, p.p, polar_zone_mm);
    if (r.entered_zone) {
      // On P's face the search carries on about P; on a neighbouring face, in that face's parameters.
      r = r.at.face == p.face ? around_p(r.at.param)
                              : search_in_parameters(surface, r.at.face, r.at.param, cost_fn, step_stop_mm, tilt_settle);
    }
    if (r.reached_outer) r = search_in_parameters(surface, r.at.face, r.at.param, cost_fn, step_stop_mm, tilt_settle);
    if (!r.reached_centre) r = search_across_edges(surface, r, cost_fn, step_stop_mm, tilt_settle);
    if (!r.reached_centre) {
      r.at = surface.polish(r.at, cost_fn, step_stop_mm, &turn_shape);
      r.value = turn(r.at.p);
    }
    if (!(r.value < kInf)) continue;
    if ((r.at.p - p.p).norm() >= polar_zone_mm) ends.push_back(r.at.p);
    if (r.reached_centre || (r.at.p - p.p).norm() < near_p_mm) {
      out.limit = std::min(out.limit, r.value);  // the search ran into P: its neighbourhood's own limit
    } else {
      if (warm && !in_found_region(r.at.p)) found.push_back(r.at.p);
      if (r.value < out.separate) {
        out.separate = r.value;
        out.q = r.at;
      }
    }
  }
  // Safety net: no sample away from P may reach the tool before the turn found. A basin whose start
  // was not searched (more minima than --starts) would otherwise let the tool turn into it.
  for (size_t k = 0; k < work.ids.size(); ++k) {
    const Vec3& q = samples.points[work.ids[k]];
    if (work.cost[k] < out.separate && (q - p.p).norm() >= near_p_mm) {
      out.separate = work.cost[k];
      out.q = SurfacePoint{q, samples.params[work.ids[k]], false, samples.face_of(work.ids[k])};
    }
  }
  return out;
}

int Planner::Impl::touch_exact_surface(ToolPosition& pos, AxialTouchScratch& scratch) const {
  if (pos.kind != PositionKind::Cut || !pos.p1) return 0;
  if (scratch.by_sample.empty()) scratch.by_sample.assign(exact->view.surface.samples().size(), kInf);
  const std::optional<AxialTouch> touch = touch_along_axis(exact->view, cutter, pos, step_stop_mm, scratch);
  if (!touch) return 0;
  pos.tip += touch->shift * pos.axis;
  if (pos.tilt_deg == 0) pos.drop_z += touch->shift;
  // The contacts become their counterparts on the exact surface: the points near them that come closest
  // to the moved tool (one of them, or some point between, is where it touches).
  int evaluations = touch->evaluations;
  const auto counterpart = [&](const Vec3& c) {
    return closest_along_axis(exact->view.surface, cutter, pos, SurfacePoint{c, c.head<2>(), false}, step_stop_mm,
                              evaluations).p;
  };
  pos.p1 = counterpart(*pos.p1);
  if (pos.p2) pos.p2 = counterpart(*pos.p2);
  return evaluations;
}

void Planner::Impl::final_check(const Vec2& xy, PositionKind kind, PositionReport& report, Workspace& work) const {
  if (report.position.kind != PositionKind::Cut || !report.position.p1) return;
  const double tolerance = opt.drop_tolerance_mm;
  const ExactSurface gap = gap_surface();
  PoseInterference hit = interference(gap, report.position, work, report);
  if (hit.depth_mm <= tolerance) return;
  int corrections = 0;
  const auto done = [&] { report.corrections = corrections; };
  // Work already spent stays counted when the position is planned again.
  const auto replan = [&](const DropFound& drop) {
    const PositionReport before = report;
    report = plan_on_surface(xy, kind, work, drop);
    report.drop_samples += before.drop_samples;
    report.circular_samples += before.circular_samples;
    report.evaluations += before.evaluations;
    report.check_refined += before.check_refined;
    if (exact) report.evaluations += touch_exact_surface(report.position, work.touch);
  };
  ToolPosition& pos = report.position;
  if (exact) {
    // On a surface that stands in for an exact one (a mesh's smooth model) the pose must touch the exact
    // one: where the touch failed or fell short, the tool moves back along its axis by what was found.
    for (int k = 0; k < kMaxLifts && hit.depth_mm > tolerance; ++k) {
      ++corrections;
      pos.tip += hit.depth_mm * pos.axis;
      if (pos.tilt_deg == 0) pos.drop_z += hit.depth_mm;
      pos.p1 = hit.point.p;
      hit = interference(gap, pos, work, report);
    }
  } else {
    // 1. The drop: the vertical tool at the drop height must clear the surface. A basin the drop left out
    //    (it refines the lowest few) lifts it by the penetration found there, and the position is
    //    planned again with the point found as its first contact.
    for (int k = 0; k < kMaxRedrops; ++k) {
      ToolPosition dropped = pos;
      dropped.axis = Vec3(0, 0, 1);
      dropped.tip = Vec3(xy.x(), xy.y(), pos.drop_z);
      const PoseInterference d = interference(gap, dropped, work, report);
      if (d.depth_mm <= tolerance) break;
      ++corrections;
      replan(DropFound{pos.drop_z + cutter.ri + d.depth_mm, d.point});
      if (pos.kind != PositionKind::Cut || !pos.p1) return done();
      hit = interference(gap, pos, work, report);
      if (hit.depth_mm <= tolerance) return done();
    }
    // 2. The tilt: with the drop right every tilt between 0 and the first contact's is gouge-free, so
    //    the largest clear one is found by halving; the point that stops it is the second contact.
    //    Under an orientation policy tilt 0 is the pose dropped along the policy's axis (as in retilted).
    const std::optional<PivotFrame> frame =
        !pos.p1 ? std::nullopt
                : orientation ? untilted_frame(cutter, pos) : pivot_frame(cutter, pos.footprint, pos.drop_z + cutter.ri, *pos.p1);
    if (hit.depth_mm > tolerance && pos.tilt_deg != 0 && frame) {
      const auto tilted = [&](double beta) {
        ToolPosition t = pos;
        apply_tilt(cutter, *frame, beta, t);
        t.tilt_deg = beta / kDeg;
        return t;
      };
      const double planned = pos.tilt_deg * kDeg;
      ToolPosition lo = tilted(0);
      PoseInterference at_lo = interference(gap, lo, work, report);
      if (at_lo.depth_mm <= tolerance) {
        ++corrections;
        double a = 0, b = planned;  // a clear, b not
        SurfacePoint blocker = hit.point;
        for (int k = 0; k < kMaxTiltHalvings && std::abs(b - a) > tilt_settle; ++k) {
          const double mid = 0.5 * (a + b);
          const ToolPosition t = tilted(mid);
          const PoseInterference h = interference(gap, t, work, report);
          if (h.depth_mm <= tolerance) {
            a = mid, lo = t, at_lo = h;
          } else {
            b = mid, blocker = h.point;
          }
        }
        pos = lo;
        pos.p2.reset();
        pos.p2_face = -1;
        pos.status = ContactStatus::Blended;
        // The point that stopped the turn, moved to where it comes closest to the tool: a second contact
        // when it is separate from P and touches to the tolerance.
        const ToolFrame at(cutter, pos);
        const auto closeness = [&](const Vec3& x) { return -at.touch(cutter, x); };
        const AxialTouchShape shape = at.shape(cutter);
        const SurfacePoint q = surface.polish(
            search_in_parameters(surface, blocker.face, blocker.param, closeness, step_stop_mm, kDropSettle).at,
            closeness, step_stop_mm, &shape);
        if ((q.p - *pos.p1).norm() >= near_p_mm && at.touch(cutter, q.p) >= -tolerance) {
          pos.status = ContactStatus::TwoContacts;
          pos.p2 = q.p;
          if (surface.face_count() > 1) pos.p2_face = q.face;
        }
        hit = at_lo;
      }
    }
  }
  if (hit.depth_mm > tolerance) pos.status = ContactStatus::Interference;  // nothing cleared it: not cut
  done();
}

ToolPosition Planner::retilted(const ToolPosition& pos, double tilt_deg) const {
  const Impl& im = *impl_;
  std::ostringstream msg;
  msg << "retilt of the position at footprint (" << pos.footprint.x() << ", " << pos.footprint.y() << "): ";
  if (pos.kind != PositionKind::Cut || !pos.p1) throw InputError(msg.str() + "not a cut position with a first contact");
  if (!std::isfinite(tilt_deg) || tilt_deg * pos.tilt_deg < 0 || std::abs(tilt_deg) > std::abs(pos.tilt_deg)) {
    msg << "tilt " << tilt_deg << " deg is not between 0 and the planned " << pos.tilt_deg << " deg";
    throw InputError(msg.str());
  }
  if (tilt_deg == pos.tilt_deg) return pos;
  // Under an orientation policy tilt 0 is the pose dropped along the policy's axis, not the vertical one.
  const std::optional<PivotFrame> frame = im.orientation ? untilted_frame(im.cutter, pos)
                                                         : pivot_frame(im.cutter, pos.footprint, pos.drop_z + im.cutter.ri, *pos.p1);
  if (!frame) throw InputError(msg.str() + "its first contact has no pseudo-insert to turn about");
  ToolPosition out = pos;
  apply_tilt(im.cutter, *frame, tilt_deg * kDeg, out);
  out.tilt_deg = tilt_deg;
  out.status = ContactStatus::Blended;
  out.p2.reset();
  out.p2_face = -1;
  if (im.exact) {
    AxialTouchScratch scratch;
    (void)im.touch_exact_surface(out, scratch);
  }
  std::vector<int> ids;
  im.check_body(out, ids);
  return out;
}

AxialGapScratch::AxialGapScratch() : touch_(std::make_unique<AxialTouchScratch>()) {}
AxialGapScratch::~AxialGapScratch() = default;
AxialGapScratch::AxialGapScratch(AxialGapScratch&&) noexcept = default;
AxialGapScratch& AxialGapScratch::operator=(AxialGapScratch&&) noexcept = default;

std::optional<double> Planner::axial_gap(const ToolPosition& pose, double settle_mm) const {
  AxialGapScratch scratch;
  return axial_gap(pose, settle_mm, scratch);
}

std::optional<double> Planner::axial_gap(const ToolPosition& pose, double settle_mm, AxialGapScratch& gap_scratch) const {
  const bool finite = pose.tip.allFinite() && pose.axis.allFinite();
  constexpr double kUnitAxis = 1e-9;  // |axis| may differ from 1 by round-off only
  if (!finite || std::abs(pose.axis.norm() - 1) > kUnitAxis) {
    std::ostringstream msg;
    msg << "axial gap of the pose at tip (" << pose.tip.x() << ", " << pose.tip.y() << ", " << pose.tip.z()
        << "): the tip and a unit axis must be finite";
    throw InputError(msg.str());
  }
  const ExactSurface exact = impl_->gap_surface();
  AxialTouchScratch& scratch = *gap_scratch.touch_;
  // +infinity for every sample on entry (touch_along_axis leaves it so); sized for this surface.
  const auto samples = static_cast<std::size_t>(exact.surface.samples().size());
  if (scratch.by_sample.size() != samples) scratch.by_sample.assign(samples, kInf);
  const std::optional<AxialTouch> touch = touch_along_axis(exact, impl_->cutter, pose, impl_->step_stop_mm, scratch,
                                                           AxialRefinement::InParametersThenOnElements, settle_mm);
  if (!touch) return std::nullopt;
  return -touch->shift;
}

PositionReport Planner::Impl::plan_on_surface(const Vec2& xy, PositionKind kind, Workspace& work,
                                              const std::optional<DropFound>& found) const {
  if (opt.strategy == PlanStrategy::FullGrid && !found) return plan_full_grid(surface, index, cutter, opt, xy, kind, work.ids);
  const SampleSet& samples = surface.samples();
  PositionReport report;
  ToolPosition& pos = report.position;
  pos.kind = kind;
  pos.footprint = xy;
  pos.axis = Vec3(0, 0, 1);

  // 1. Vertical rays from the samples in the shadow; refine the best few on the exact surface.
  // The previous position of this pass, where it is a neighbour: its contacts are the first starts.
  const PassMemory memory = !found && opt.warm_starts && work.memory.reaches(xy) ? work.memory : PassMemory{};
  const bool warm = memory.xy.has_value();
  work.memory = PassMemory{};  // what this position hands the next, filled in as it is found
  work.memory.xy = xy;
  index.samples_within(xy, cutter.ro + cutter.ri, work.ids, work.coords);
  const int shadow = static_cast<int>(work.ids.size());
  report.drop_samples = shadow;
  // Every ray fired beyond the samples' own counts: the searches' and the polishing's.
  const auto drop_cost = [&](const Vec3& s) {
    ++report.evaluations;
    return -touch_height(cutter, (s.head<2>() - xy).norm(), s.z());
  };
  work.cost.resize(shadow);
  touch_heights(cutter, AxialFrame::vertical(xy), shadow, work.coords.x.data(), work.coords.y.data(),
                work.coords.z.data(), work.cost.data());
  for (double& c : work.cost) c = -c;  // the drop: the negated touch height
  double centre_z = -kInf;
  SurfacePoint p;
  if (found) centre_z = found->centre_z, p = found->p;
  const AxialTouchShape drop_shape{Vec3(xy.x(), xy.y(), 0), Vec3::UnitZ(), cutter.ro, cutter.ri, cutter.kind};  // the vertical tool
  const auto search_drop = [&](int face, const Vec2& from) {
    SurfaceSearchResult r = search_across_edges(
        surface, search_in_parameters(surface, face, from, drop_cost, step_stop_mm, kDropSettle), drop_cost,
        step_stop_mm, kDropSettle);
    r.at = surface.polish(r.at, drop_cost, step_stop_mm, &drop_shape);
    r.value = drop_cost(r.at.p);
    if (-r.value > centre_z) {
      centre_z = -r.value;
      p = r.at;
    }
  };
  // The best sample starts (it lies within a cell of the touch, nearer than the previous position's P,
  // a forward step away); warm, the others only where their basin lies away from the contact found
  // and its samples leave room for a higher touch.
  if (found) work.minima.clear();
  for (const DiscreteMinimum& m : found ? work.minima : starts(work, opt.starts_per_search)) {
    const bool same_basin = (samples.points[m.id] - p.p).norm() < kSameBasinSpacings * samples.spacing_mm;
    if (warm && centre_z > -kInf && (same_basin || !may_improve(m.cost, m.rise, -centre_z, 0))) continue;
    search_drop(samples.face_of(m.id), samples.params[m.id]);
  }
  if (!place_dropped_tool(cutter, xy, centre_z, p.p, surface.bounds().max.z(), opt.lift_clearance_mm, pos))
    return report;
  const bool several_faces = surface.face_count() > 1;
  if (several_faces) pos.p1_face = p.face;

  // 2. The pseudo-insert through P. A bull-nose touching with its flat bottom has none. Under an
  //    orientation policy the tool is first dropped again along the policy's axis, and P is its contact.
  std::optional<PivotFrame> pivot = pivot_frame(cutter, xy, centre_z, p.p);
  if (orientation && contact_normal(pivot, p.p).z() > 0) {
    const std::optional<OrientedDrop> leant =
        drop_along_policy_axis(ExactSurface{surface, index, neighbours}, cutter, *orientation,
                               opt.orientation.feed_direction, pos.tip, p.p, contact_normal(pivot, p.p), step_stop_mm,
                               work.oriented);
    if (leant) {
      report.evaluations += leant->evaluations;
      p = leant->p;
      pivot = leant->frame;
      pos.p1 = p.p;
      pos.tip = leant->tip;
      pos.axis = leant->axis;
      if (several_faces) pos.p1_face = p.face;
    }
  }
  if (!pivot) {
    pos.status = ContactStatus::FlatContact;
    return report;
  }
  if (opt.drop_only) {
    pos.status = ContactStatus::SingleContact;  // vertical as dropped, no tilt searched
    return report;
  }
  const PivotFrame& frame = *pivot;
  const PivotPoint pl = frame.local(p.p);
  const double lambda_p = std::atan2(pl.y, pl.x);

  // 3. The limit set by P itself, from the surface's curvature there (where it is smooth and tangent).
  LocalTiltLimit limit{kInf, kInf};
  bool smooth_at_p = false;
  const Vec3 inward = (frame.origin - p.p) / cutter.ri;
  const std::optional<LocalShape> shape = p.on_boundary ? std::nullopt : surface.local_shape(p.face, p.param);
  constexpr double kTangent = 1e-4;  // radians between surface and tool normals that still count as tangent
  if (shape && std::abs(shape->normal.dot(inward)) > std::cos(kTangent)) {
    smooth_at_p = true;
    const Vec3 m = frame.a.cross(inward);  // along the insert circle at P
    limit = local_tilt_limit(cutter, lambda_p, shape->second_form(m, m, inward),
                             shape->second_form(m, frame.a, inward), shape->second_form(frame.a, frame.a, inward));
  }

  // 4. Circular rays from every sample the turning tool can reach (all lie within 2 Ro + Ri of O1).
  //    Turning about the pivot axis a keeps every tool point's a-coordinate, which is within Ro + Ri of
  //    O1's; and below a quarter turn no tool point gets further than sqrt(2) Ri beyond O1 along e (points
  //    on P's side of O1 lie within sqrt(2) Ri of it in the (e, t) plane, the others turn towards it by
  //    at most Ri sin(beta)). Samples outside that band cannot be reached (docs/method.md, "Reach").
  index.samples_within(frame.origin.head<2>(), 2 * cutter.ro + cutter.ri, work.ids, work.coords);
  const double max_tilt = opt.max_tilt_deg * kDeg;
  const double reach_e = max_tilt < std::numbers::pi / 2 ? std::sqrt(2.0) * cutter.ri : kInf;
  // One pass over the shadow: the samples within reach kept, in the pivot frame, structure-of-arrays.
  for (auto& v : work.local) v.resize(work.ids.size());
  std::size_t kept = 0;
  for (std::size_t k = 0; k < work.ids.size(); ++k) {
    const PivotPoint l = frame.local(Vec3(work.coords.x[k], work.coords.y[k], work.coords.z[k]));
    if (std::abs(l.s) > cutter.ro + cutter.ri || l.x > reach_e) continue;
    work.ids[kept] = work.ids[k];
    work.local[0][kept] = l.x, work.local[1][kept] = l.y, work.local[2][kept] = l.s;
    ++kept;
  }
  work.ids.resize(kept);
  report.circular_samples = static_cast<int>(kept);
  for (int k = 0; k < 2; ++k) work.turn[k].resize(kept);
  fire_circular_rays(cutter, static_cast<int>(kept), work.local[0].data(), work.local[1].data(),
                     work.local[2].data(), max_tilt, work.turn[0].data(), work.turn[1].data());
  for (std::size_t k = 0; k < kept; ++k)  // none is fired this close to P
    if ((samples.points[work.ids[k]] - p.p).squaredNorm() < exclusion_mm * exclusion_mm)
      work.turn[0][k] = work.turn[1][k] = kInf;
  // Where the surface is smooth at P its limit is the closed form; the rays' own values near P carry an
  // error of order (P's position error) / r and only stand in where there is no closed form.
  const LocalTiltLimit known = smooth_at_p ? limit : flat_face_limit(cutter, lambda_p);
  SenseOutcome senses[2] = {search_sense(+1, frame, p, smooth_at_p, known.positive, warm, memory.q[0], work),
                            search_sense(-1, frame, p, smooth_at_p, known.negative, warm, memory.q[1], work)};
  for (int k = 0; k < 2; ++k)
    if (senses[k].separate < kInf) work.memory.q[k] = senses[k].q;
  if (smooth_at_p) {
    senses[0].limit = limit.positive;
    senses[1].limit = limit.negative;
  } else {
    senses[0].limit = std::min(senses[0].limit, known.positive);
    senses[1].limit = std::min(senses[1].limit, known.negative);
  }
  report.evaluations += senses[0].evaluations + senses[1].evaluations;
  report.curvature_limit_positive_deg = limit.positive / kDeg;
  report.curvature_limit_negative_deg = limit.negative / kDeg;
  report.limit_positive_deg = senses[0].limit / kDeg;
  report.limit_negative_deg = senses[1].limit / kDeg;

  // 5. Each sense turns to a separate contact or to P's limit, whichever comes first (within the
  //    maximum tilt). A separate contact beats a turn stopped at the limit, then the smaller turn wins.
  //    With neither in either sense the tool stays as dropped.
  struct Choice {
    int sense;
    double turn;
    bool two;
  };
  std::optional<Choice> best;
  for (int k = 0; k < 2; ++k) {
    const TiltSense sense = orientation ? TiltSense::Positive : opt.sense;  // a policy rolls towards the normal
    if ((sense == TiltSense::Positive && k == 1) || (sense == TiltSense::Negative && k == 0)) continue;
    const SenseOutcome& s = senses[k];
    // A separate contact within the tilt tolerance of P's limit is a tie; it counts as two contacts.
    const bool two = s.separate <= s.limit + opt.tilt_tolerance_deg * kDeg;
    const Choice c{k, two ? std::min(s.separate, s.limit) : s.limit, two};
    if (!(c.turn <= opt.max_tilt_deg * kDeg)) continue;
    if (!best || (c.two && !best->two) || (c.two == best->two && c.turn < best->turn)) best = c;
  }
  if (!best) {
    pos.status = ContactStatus::SingleContact;
    return report;
  }
  const double beta = (best->sense == 0 ? 1 : -1) * best->turn;
  pos.status = best->two ? ContactStatus::TwoContacts : ContactStatus::LimitedAtP;
  if (best->two) {
    pos.p2 = senses[best->sense].q.p;
    if (several_faces) pos.p2_face = senses[best->sense].q.face;
  }
  pos.tilt_deg = beta / kDeg;

  // 6. Turn the tool by beta about the pivot axis through O1.
  apply_tilt(cutter, frame, beta, pos);
  return report;
}

}  // namespace vcrf
