#include "planner/pose_interference.h"

#include <algorithm>
#include <cmath>

#include "planner/surface_search.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The parameter search runs until its moves gain less than this (mm of axial clearance), as the drop's.
constexpr double kCheckSettle = 1e-13;
/// Around each refined maximum, every element of the surface within this many sample spacings is
/// examined (lowest_near; on a mesh the facets whose insides can hold a higher point than the samples).
constexpr double kAroundSpacings = 1.5;

}  // namespace

PoseInterference pose_interference(const ExactSurface& exact, const Cutter& cutter, const ToolPosition& pose,
                                   double band_mm, double stop_mm, PoseCheckScratch& scratch) {
  const ToolFrame frame(cutter, pose);
  const SampleSet& samples = exact.surface.samples();
  if (scratch.by_sample.size() != static_cast<size_t>(samples.size())) scratch.by_sample.assign(samples.size(), kInf);
  exact.index.samples_within(frame.centre.head<2>(), cutter.ro + cutter.ri, scratch.ids);
  scratch.clearance.resize(scratch.ids.size());
  PoseInterference out;
  for (size_t k = 0; k < scratch.ids.size(); ++k) {
    const int id = scratch.ids[k];
    const double depth = frame.touch(cutter, samples.points[id]);
    scratch.clearance[k] = -depth;
    scratch.by_sample[id] = -depth;
    if (depth > out.depth_mm) {
      out.depth_mm = depth;
      out.point = SurfacePoint{samples.points[id], samples.params[id], false, samples.face_of(id)};
    }
  }
  const PointCost cost = [&](const Vec3& s) {
    ++out.evaluations;
    return -frame.touch(cutter, s);
  };
  const double around = kAroundSpacings * samples.spacing_mm;
  for (size_t k = 0; k < scratch.ids.size(); ++k) {
    const double c = scratch.clearance[k];
    if (!(c <= band_mm)) continue;  // clear by more than the band (or out of the tool's shadow)
    const int id = scratch.ids[k];
    const auto nb = exact.neighbours.of(id);
    const bool lowest = std::all_of(nb.begin(), nb.end(), [&](int j) {
      return c < scratch.by_sample[j] || (c == scratch.by_sample[j] && id < j);
    });
    if (!lowest) continue;
    ++out.refined;
    const SurfacePoint sample{samples.points[id], samples.params[id], false, samples.face_of(id)};
    const SurfaceSearchResult r = search_across_edges(
        exact.surface, search_in_parameters(exact.surface, sample.face, sample.param, cost, stop_mm, kCheckSettle),
        cost, stop_mm, kCheckSettle);
    const SurfacePoint from = r.value < c ? r.at : sample;
    const SurfacePoint at = exact.surface.lowest_near(from, cost, around, stop_mm);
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
