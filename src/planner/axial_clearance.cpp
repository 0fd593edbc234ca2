#include "planner/axial_clearance.h"

#include <cmath>
#include <limits>

#include "planner/surface_search.h"
#include "rays/ray_batch.h"
#include "rays/vertical_ray.h"

namespace vcrf {
namespace {

/// Refinements of the exact touch: from at most this many discrete local maxima, highest first.
constexpr int kStarts = 16;
constexpr double kAroundSpacings = 1.5;
/// Room (mm) for the axial shift in the first gathering of samples; the shift is about the mesh's
/// deviation from its smooth model (hundredths of a mm), so one gathering almost always does.
constexpr double kShiftMargin = 1.0;
constexpr int kReachAttempts = 4;

}  // namespace

std::optional<AxialTouch> touch_along_axis(const ExactSurface& exact, const Cutter& cutter, const ToolPosition& pos,
                                           double stop_mm, AxialTouchScratch& scratch, AxialRefinement refinement,
                                           double settle_mm) {
  const ToolFrame frame(cutter, pos);
  const SampleSet& samples = exact.surface.samples();
  // Every point of the tool is within Ro + Ri of its centre (in 3-D), so a point it touches once moved
  // by `shift` along the axis is within Ro + Ri + |shift| |axis_xy| of the centre in xy. The samples are
  // gathered with a margin for the shift, and again with a wider one if the shift turns out larger.
  const double tool_reach = cutter.ro + cutter.ri, axis_xy = frame.axis.head<2>().norm();
  double margin = kShiftMargin;
  int spent = 0;  // rays fired by earlier attempts
  for (int attempt = 0; attempt < kReachAttempts; ++attempt) {
    exact.index.samples_within(frame.centre.head<2>(), tool_reach + margin, scratch.ids, scratch.coords);
    scratch.cost.resize(scratch.ids.size());
    touch_heights(cutter, frame.axial(), static_cast<int>(scratch.ids.size()), scratch.coords.x.data(),
                  scratch.coords.y.data(), scratch.coords.z.data(), scratch.cost.data());
    for (double& c : scratch.cost) c = -c;  // lowest cost: highest touch
    // A conforming tool comes within a hair of the surface over a wide strip, so the highest touch can
    // be in any of the basins along it: each discrete local maximum of the touch is refined.
    const std::vector<int> starts =
        discrete_local_minima(scratch.ids, scratch.cost, exact.neighbours, scratch.by_sample, kStarts);
    if (starts.empty()) return std::nullopt;
    AxialTouch out;
    out.evaluations = spent + static_cast<int>(scratch.ids.size());
    const auto cost = [&](const Vec3& s) {
      ++out.evaluations;
      return -frame.touch(cutter, s);
    };
    out.shift = -std::numeric_limits<double>::infinity();
    // Around each, every element of the exact surface within a sample spacing and a half (the facets
    // whose insides can hold a higher touch than the samples around them) is examined.
    const double around = kAroundSpacings * samples.spacing_mm;
    const AxialTouchShape shape = frame.shape(cutter);
    for (int id : starts) {
      const SurfacePoint sample{samples.points[id], samples.params[id], false, samples.face_of(id)};
      SurfacePoint at = exact.surface.lowest_near(sample, cost, around, stop_mm, &shape);
      // A surface whose elements are not exact (smooth: lowest_near gave the sample back) gets the
      // search in its parameters; on a mesh the elements around were already examined exactly, and a
      // parameter search over its creases would crawl.
      if (refinement == AxialRefinement::InParametersThenOnElements && at.p == sample.p) {
        const SurfaceSearchResult r = search_in_parameters(exact.surface, sample.face, sample.param, cost, stop_mm, settle_mm);
        if (frame.touch(cutter, r.at.p) > frame.touch(cutter, sample.p))
          at = exact.surface.lowest_near(r.at, cost, around, stop_mm, &shape);
      }
      const double h_at = frame.touch(cutter, at.p), h_sample = frame.touch(cutter, sample.p);
      if (std::max(h_at, h_sample) > out.shift) {
        out.shift = std::max(h_at, h_sample);
        out.contact = h_at >= h_sample ? at : sample;
      }
    }
    const double needed = std::abs(out.shift) * axis_xy;
    if (needed <= margin) return out;
    margin = needed + kShiftMargin;
    spent = out.evaluations;
  }
  return std::nullopt;  // unreachable in practice: each attempt covers the shift the last one found
}

SurfacePoint closest_along_axis(const PartSurface& exact, const Cutter& cutter, const ToolPosition& pos,
                                const SurfacePoint& near, double stop_mm, int& evaluations) {
  const ToolFrame frame(cutter, pos);
  const auto cost = [&](const Vec3& s) {
    ++evaluations;
    return -frame.touch(cutter, s);
  };
  SurfacePoint start = near;
  start.p = exact.point(near.face, near.param);
  const AxialTouchShape shape = frame.shape(cutter);
  return exact.polish(start, cost, stop_mm, &shape);
}

}  // namespace vcrf
