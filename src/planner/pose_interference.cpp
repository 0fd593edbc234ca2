#include "planner/pose_interference.h"

#include <algorithm>
#include <cmath>

#include "planner/surface_search.h"
#include "rays/ray_batch.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The parameter search runs until its moves gain less than this fraction of its stop (the check only
/// asks whether a point is deeper than the tolerance, the stop a tenth of it).
constexpr double kSettleFraction = 0.1;
/// A local maximum is refined when its clearance is within this many times the steepest fall from it
/// to a neighbouring sample (4 times what a quadratic peak between samples can rise), plus the floor.
constexpr double kFallFactor = 1.0;
constexpr double kFallFloorMm = 1e-6;
/// Around each refined maximum, every element of the surface within this many sample spacings is
/// examined (lowest_near; on a mesh the facets whose insides can hold a higher point than the samples).
constexpr double kAroundSpacings = 1.5;

}  // namespace

PoseInterference pose_interference(const ExactSurface& exact, const Cutter& cutter, const ToolPosition& pose,
                                   double band_mm, double stop_mm, double resolve_mm, PoseCheckScratch& scratch) {
  const ToolFrame frame(cutter, pose);
  const SampleSet& samples = exact.surface.samples();
  if (scratch.by_sample.size() != static_cast<size_t>(samples.size())) scratch.by_sample.assign(samples.size(), kInf);
  exact.index.samples_within(frame.centre.head<2>(), cutter.ro + cutter.ri, scratch.ids, scratch.coords);
  scratch.clearance.resize(scratch.ids.size());
  touch_heights(cutter, frame.axial(), static_cast<int>(scratch.ids.size()), scratch.coords.x.data(),
                scratch.coords.y.data(), scratch.coords.z.data(), scratch.clearance.data());
  PoseInterference out;
  for (size_t k = 0; k < scratch.ids.size(); ++k) {
    const int id = scratch.ids[k];
    const double depth = scratch.clearance[k];
    scratch.clearance[k] = -depth;
    scratch.by_sample[id] = -depth;
    if (depth > out.depth_mm) {
      out.depth_mm = depth;
      out.point = SurfacePoint{samples.points[id], samples.params[id], false, samples.face_of(id)};
    }
  }
  const auto cost = [&](const Vec3& s) {
    ++out.evaluations;
    return -frame.touch(cutter, s);
  };
  const double around = kAroundSpacings * samples.spacing_mm;
  const AxialTouchShape shape = frame.shape(cutter);
  for (size_t k = 0; k < scratch.ids.size(); ++k) {
    const double c = scratch.clearance[k];
    if (!(c <= band_mm)) continue;  // clear by more than the band (or out of the tool's shadow)
    const int id = scratch.ids[k];
    const auto nb = exact.neighbours.of(id);
    const bool lowest = std::all_of(nb.begin(), nb.end(), [&](int j) {
      return c < scratch.by_sample[j] || (c == scratch.by_sample[j] && id < j);
    });
    if (!lowest) continue;
    // How far the peak of the basin can rise above its best sample, judged by the samples around it:
    // for a quadratic peak between samples at most a quarter of the steepest fall to a neighbour (the
    // neighbour beyond it lies at least twice as far from the peak); steeper or narrower peaks fall
    // faster. A basin clear by more than that fall is not refined.
    double fall = 0;
    for (const int j : nb)
      if (std::isfinite(scratch.by_sample[j])) fall = std::max(fall, scratch.by_sample[j] - c);
    if (c > kFallFactor * fall + kFallFloorMm && nb.size() > 0) continue;
    ++out.refined;
    const SurfacePoint sample{samples.points[id], samples.params[id], false, samples.face_of(id)};
    const SurfaceSearchResult r = search_across_edges(
        exact.surface, search_in_parameters(exact.surface, sample.face, sample.param, cost, stop_mm, kSettleFraction * stop_mm),
        cost, stop_mm, kSettleFraction * stop_mm);
    const SurfacePoint from = r.value < c ? r.at : sample;
    const SurfacePoint at = exact.surface.lowest_near(from, cost, around, stop_mm, &shape, -resolve_mm);
    const double depth = std::max(frame.touch(cutter, at.p), frame.touch(cutter, from.p));
    if (depth > out.depth_mm) {
      out.depth_mm = depth;
      out.point = frame.touch(cutter, at.p) >= frame.touch(cutter, from.p) ? at : from;
    }
  }
  for (int id : scratch.ids) scratch.by_sample[id] = kInf;
  return out;
}

}  // namespace vcrf
