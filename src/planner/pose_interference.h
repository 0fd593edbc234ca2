// The planner's final interference check of a chosen pose (docs/method.md, "Final interference check"):
// the safety net behind the drop's few refined basins, the exact touch on a mesh and the closed-form
// limit at P. Cheap on the samples the planner already has, exact where it matters:
//
// 1. Every sample within reach of the tool (all of the tool lies within Ro + Ri of its centre, so within
//    that horizontal distance) gets its signed axial clearance to the tool in closed form
//    (ToolFrame::touch: how far the tool must move back along its axis to clear it; > 0 inside).
// 2. Every discrete local maximum of it within `band_mm` of touching, and clear by no more than the
//    steepest fall from it to a neighbouring sample (a peak between samples rises above the best of them
//    by at most a quarter of that where it is quadratic), is refined on the exact surface: a search in
//    its face's parameters (Newton, as the drop's), then on the surface's own elements (lowest_near:
//    every facet near it on a mesh).
//
// The band is what a basin's peak can rise above its best sample: a basin whose samples all lie more
// than the band clear of the tool would need a slope above band / spacing in the tool's frame between
// its samples, which the refined sample grid never leaves (docs/method.md). The check proves nothing by
// itself; the independent verifier is the oracle (docs/verifier.md).
#pragma once

#include <limits>
#include <vector>

#include "planner/axial_clearance.h"

namespace vcrf {

struct PoseInterference {
  /// Largest axial penetration found (mm): > 0 the part is inside the tool by that much along its
  /// axis; -infinity where no surface lies within reach.
  double depth_mm = -std::numeric_limits<double>::infinity();
  SurfacePoint point;  ///< where (on the exact surface when refined, else a sample)
  int refined = 0;     ///< local maxima refined
  int evaluations = 0; ///< exact evaluations spent refining
};

/// Scratch for pose_interference, reused from pose to pose: no allocation once it has grown.
struct PoseCheckScratch {
  std::vector<int> ids;
  SampleCoordinates coords;       // their coordinates (the batch rays)
  std::vector<double> clearance;  // -touch of each of ids (a cost: lower is deeper)
  std::vector<double> by_sample;  // +infinity for every sample of the surface on entry and on return
};

/// The deepest point of `exact` inside the tool at `pose` along its axis, from the samples within reach
/// and the refinement of every local maximum within band_mm of touching (see above) until its steps move
/// less than stop_mm on the surface. Depths up to resolve_mm need not be told apart: where the deepest
/// point is deeper, it is found as ever; elsewhere the depth returned is at most resolve_mm (a mesh's
/// elements that cannot reach deeper are skipped). Thread-safe with scratch of its own.
[[nodiscard]] PoseInterference pose_interference(const ExactSurface& exact, const Cutter& cutter,
                                                 const ToolPosition& pose, double band_mm, double stop_mm,
                                                 double resolve_mm, PoseCheckScratch& scratch);

}  // namespace vcrf
