#include "planner/full_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "planner/pivot_frame.h"
#include "rays/circular_ray.h"
#include "rays/vertical_ray.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180;
/// Circular rays are not fired from within this distance of P (mm), as in the refined strategy: there
/// the closed form's B = |S - O1|^2 - Ri^2 vanishes.
constexpr double kExclusion = 1e-3;
/// A best circular ray within this many grid steps of P is P's own limit, not a separate contact: the
/// grid cannot tell them apart any closer.
constexpr double kNearPSteps = 2;

/// A rectangle of the parameter grid: points lo + (i, j) * step, 0 <= i < n_u, 0 <= j < n_v, the last
/// row and column on the rectangle's far edges (a contact on the patch's edge is on the grid).
struct ParamGrid {
  int face = 0;
  Vec2 lo, hi, step;
  int n_u = 0, n_v = 0;
  [[nodiscard]] Vec2 at(int i, int j) const {
    return {std::min(lo.x() + i * step.x(), hi.x()), std::min(lo.y() + j * step.y(), hi.y())};
  }
};

/// The grids over the parameter rectangles holding the shadow of radius `radius` about `centre`, one
/// per face with samples there: the rectangle of the face's coarse samples in the shadow, one sample
/// cell wider on each side, clamped to the face's domain. Empty when no sample lies in the shadow.
std::vector<ParamGrid> shadow_grids(const PartSurface& surface, const ShadowIndex& index, const Vec2& centre,
                                    double radius, double spacing_mm, std::vector<int>& ids) {
  const SampleSet& samples = surface.samples();
  index.samples_within(centre, radius + samples.spacing_mm, ids);
  std::vector<ParamGrid> grids;
  for (int id : ids) {
    const int face = samples.face_of(id);
    auto g = std::find_if(grids.begin(), grids.end(), [&](const ParamGrid& x) { return x.face == face; });
    if (g == grids.end()) {
      grids.push_back(ParamGrid{face, samples.params[id], samples.params[id], Vec2::Zero(), 0, 0});
    } else {
      g->lo = g->lo.cwiseMin(samples.params[id]);
      g->hi = g->hi.cwiseMax(samples.params[id]);
    }
  }
  for (ParamGrid& g : grids) {
    const ParamDomain d = surface.domain(g.face);
    g.lo = (g.lo - d.cell).cwiseMax(d.lo);
    g.hi = (g.hi + d.cell).cwiseMin(d.hi);
    // One cell step moves at most cell_mm on the surface, so this step moves at most spacing_mm.
    g.step = d.cell * (spacing_mm / d.cell_mm);
    g.n_u = 1 + static_cast<int>(std::ceil((g.hi.x() - g.lo.x()) / g.step.x()));
    g.n_v = 1 + static_cast<int>(std::ceil((g.hi.y() - g.lo.y()) / g.step.y()));
  }
  return grids;
}

/// Calls visit(point) for every grid point of `grids` that belongs to the part; returns how many.
template <class Visit>
int for_each_grid_point(const PartSurface& surface, const std::vector<ParamGrid>& grids, Visit&& visit) {
  int count = 0;
  for (const ParamGrid& g : grids)
    for (int i = 0; i < g.n_u; ++i)
      for (int j = 0; j < g.n_v; ++j) {
        const Vec2 uv = g.at(i, j);
        if (!surface.admits(g.face, uv)) continue;
        ++count;
        visit(surface.point(g.face, uv));
      }
  return count;
}

}  // namespace

double full_grid_spacing(const Cutter& cutter, const PlanOptions& options) {
  if (options.full_grid_spacing_mm > 0) return options.full_grid_spacing_mm;
  // Near the best grid point the drop falls off as (k / 2) d^2 with the distance d from the true
  // contact; the nearest grid point is at most h / sqrt(2) away, so the drop error is at most k h^2 / 4.
  // Over a horizontal flat k = 1 / Ri, whence h = 2 sqrt(Ri * tolerance); slopes (k = 1 / (Ri cos^3))
  // and convex surfaces raise k, so this is the flat part's spacing, not a bound (docs/method.md).
  return 2 * std::sqrt(cutter.ri * options.drop_tolerance_mm);
}

PositionReport plan_full_grid(const PartSurface& surface, const ShadowIndex& index, const Cutter& cutter,
                              const PlanOptions& opt, const Vec2& xy, PositionKind kind, std::vector<int>& ids) {
  const double h = full_grid_spacing(cutter, opt);
  PositionReport report;
  ToolPosition& pos = report.position;
  pos.kind = kind;
  pos.footprint = xy;
  pos.axis = Vec3(0, 0, 1);

  // 1. Vertical rays from every grid point in the shadow; the highest touch is the drop.
  const double shadow = cutter.ro + cutter.ri;
  double centre_z = -kInf;
  Vec3 p;
  report.drop_samples = for_each_grid_point(surface, shadow_grids(surface, index, xy, shadow, h, ids), [&](const Vec3& s) {
    const double z = touch_height(cutter, (s.head<2>() - xy).norm(), s.z());
    if (z > centre_z) centre_z = z, p = s;
  });
  if (!place_dropped_tool(cutter, xy, centre_z, p, surface.bounds().max.z(), opt.lift_clearance_mm, pos))
    return report;
  const std::optional<PivotFrame> frame = pivot_frame(cutter, xy, centre_z, p);
  if (!frame) {
    pos.status = ContactStatus::FlatContact;
    return report;
  }

  // 2. Circular rays from every grid point the turning tool can reach; the smallest turn in each sense.
  const std::vector<ParamGrid> turn_grids =
      shadow_grids(surface, index, frame->origin.head<2>(), 2 * cutter.ro + cutter.ri, h, ids);
  double best[2] = {kInf, kInf};
  Vec3 q[2];
  const double max_tilt = opt.max_tilt_deg * kDeg;
  report.circular_samples = for_each_grid_point(surface, turn_grids, [&](const Vec3& s) {
    if ((s - p).squaredNorm() < kExclusion * kExclusion) return;
    const CircularRayHit hit = fire_circular_ray(cutter, frame->local(s));
    if (hit.positive < best[0] && hit.positive <= max_tilt) best[0] = hit.positive, q[0] = s;
    if (hit.negative < best[1] && hit.negative <= max_tilt) best[1] = hit.negative, q[1] = s;
  });

  // 3. The same choice as the refined strategy: two contacts first, then the smaller turn.
  int chosen = -1;
  bool chosen_two = false;
  for (int k = 0; k < 2; ++k) {
    if ((opt.sense == TiltSense::Positive && k == 1) || (opt.sense == TiltSense::Negative && k == 0)) continue;
    if (!(best[k] < kInf)) continue;
    const bool two = (q[k] - p).norm() > kNearPSteps * h;
    if (chosen < 0 || (two && !chosen_two) || (two == chosen_two && best[k] < best[chosen])) chosen = k, chosen_two = two;
  }
  if (chosen < 0) {
    pos.status = ContactStatus::SingleContact;
    return report;
  }
  const double beta = (chosen == 0 ? 1 : -1) * best[chosen];
  pos.status = chosen_two ? ContactStatus::TwoContacts : ContactStatus::LimitedAtP;
  if (chosen_two) pos.p2 = q[chosen];
  pos.tilt_deg = beta / kDeg;
  apply_tilt(cutter, *frame, beta, pos);
  return report;
}

}  // namespace vcrf
