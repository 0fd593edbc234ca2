#include "baseline_rows.h"

#include "vcrf/bezier_patch.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/tessellate.h"

namespace vcrf::cli {
namespace {

/// The tool kept vertical: every circular ray needs more than this turn, so no position tilts (the
/// planner refuses 0).
constexpr double kVerticalMaxTiltDeg = 0.001;
/// The planner's sample spacing on every part (the planner refines on the exact surface).
constexpr double kSampleSpacingMm = 1.0;
/// The mesh part: the concave surface in 150 x 150 cells (1 mm, 45,000 triangles).
constexpr int kMeshCells = 150;

PlanOptions vertical() {
  PlanOptions o;
  o.max_tilt_deg = kVerticalMaxTiltDeg;
  return o;
}

/// The curvature-matched orientation policy (docs/scallop.md, "Orientation policies"): the passes run
/// along y (MotionOptions' default raster angle, 90 degrees), the policy's default feed direction.
PlanOptions curvature_matched() {
  PlanOptions o;
  o.orientation.policy = OrientationPolicy::CurvatureMatched;
  return o;
}

std::vector<Vec2> rectangle(double x0, double x1, double y0, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

}  // namespace

std::vector<BaselineRow> baseline_rows() {
  return {
      {"vertical", "(a) tool kept vertical, scallop-driven", BaselineMethod::AdaptiveSideStep, vertical(), "", {}},
      {"today-adaptive", "(c) today's orientation, scallop-driven", BaselineMethod::AdaptiveSideStep, {}, "", {}},
      {"today-uniform", "(b) today's orientation, best uniform step", BaselineMethod::BestUniformSideStep, {},
       "today-adaptive", {}},
      {"matched-adaptive", "(c') curvature-matched orientation, scallop-driven", BaselineMethod::AdaptiveSideStep,
       curvature_matched(), "", {}},
      {"widest-adaptive", "(c*) widest strip of (c) and (c'), scallop-driven", BaselineMethod::AdaptiveSideStep,
       curvature_matched(), "", {PlanOptions{}}},
      {"ball", "(d) ball-end mill R = Ro + Ri, closed form", BaselineMethod::BallClosedForm, {}, "", {}},
  };
}

std::vector<BaselinePart> baseline_parts() {
  std::vector<BaselinePart> out;
  for (const char* s : {"convex", "concave", "saddle"})
    out.push_back({s, std::string("the paper's ") + s + " surface, 150 x 150 mm",
                   [s] { return std::make_unique<PatchSurface>(paper_surface(s), kSampleSpacingMm); }, {}});
  out.push_back({"concave-mesh", "the concave surface as a mesh of 150 x 150 cells (45,000 triangles)",
                 [] { return std::make_unique<MeshSurface>(tessellate(paper_surface("concave"), kMeshCells, kMeshCells),
                                                           kSampleSpacingMm); },
                 {}});
  out.push_back({"convex-strip", "the convex surface, x 50..90, y 60..78 (the --quick part)",
                 [] { return std::make_unique<PatchSurface>(paper_surface("convex"), kSampleSpacingMm); },
                 rectangle(50, 90, 60, 78)});
  return out;
}

}  // namespace vcrf::cli
