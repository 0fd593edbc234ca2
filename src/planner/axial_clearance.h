// The last step on a surface that stands in for another (a smooth fit to a mesh): the planned pose
// moves along its own axis until it touches the exact surface without entering it anywhere. The same
// closed form as the vertical drop, in the tool's frame: a ray parallel to the axis from a surface
// point meets the tool's lower sheet at the height touch_height() gives (docs/meshes.md).
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "sampling/sample_neighbours.h"
#include "rays/ray_batch.h"
#include "rays/vertical_ray.h"
#include "sampling/shadow_index.h"
#include "vcrf/cutter.h"
#include "vcrf/part_surface.h"
#include "vcrf/planner.h"
#include "vcrf/toolpath.h"

namespace vcrf {

/// The tool's own frame: centre of the insert-centre plane, and the axis with two unit normals.
struct ToolFrame {
  Vec3 centre, axis, u, w;
  ToolFrame(const Cutter& cutter, const ToolPosition& pos) : centre(pos.tip + cutter.ri * pos.axis), axis(pos.axis) {
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    u = axis.cross(helper).normalized();
    w = axis.cross(u);
  }
  /// The same frame for the batch rays (rays/ray_batch.h).
  [[nodiscard]] AxialFrame axial() const { return {centre, axis, u, w}; }
  /// The touch's shape, for a surface's closed forms (vcrf/part_surface.h).
  [[nodiscard]] AxialTouchShape shape(const Cutter& cutter) const { return {centre, axis, cutter.ro, cutter.ri, cutter.kind}; }
  /// Height along the axis, above the insert-centre plane, at which the tool moving along its axis
  /// touches s (-infinity where the axis-parallel ray through s misses the tool).
  [[nodiscard]] double touch(const Cutter& cutter, const Vec3& s) const {
    const Vec3 d = s - centre;
    const double a = d.dot(u), b = d.dot(w);  // mm: no overflow, hypot's care costs 5 % of a plan
    return touch_height(cutter, std::sqrt(a * a + b * b), d.dot(axis));
  }
};

struct AxialTouch {
  double shift = 0;  ///< along the axis (mm): > 0 lifts the tool off a point it entered, < 0 lowers it to touch
  SurfacePoint contact;  ///< where the moved tool touches the exact surface
  int evaluations = 0;
};

/// The exact surface with what the axial touch needs to search it: its samples' index and neighbours,
/// borrowed (the planner lends its own for the surface it plans on; IndexedSurface owns a pair).
struct ExactSurface {
  const PartSurface& surface;
  const ShadowIndex& index;
  const SampleNeighbours& neighbours;
};

/// A surface with an index and neighbours of its own (a clearance surface the planner does not plan on).
struct IndexedSurface {
  ShadowIndex index;
  SampleNeighbours neighbours;
  ExactSurface view;
  explicit IndexedSurface(const PartSurface& s)
      : index(s.samples()), neighbours(s.samples()), view{s, index, neighbours} {}
  IndexedSurface(const IndexedSurface&) = delete;
  IndexedSurface& operator=(const IndexedSurface&) = delete;
};

/// Scratch for touch_along_axis; by_sample must hold +infinity for every sample of the exact surface.
struct AxialTouchScratch {
  std::vector<int> ids;
  SampleCoordinates coords;
  std::vector<double> cost, by_sample;
};

/// The parameter search of InParametersThenOnElements ends once its last moves together gained less
/// than this (mm of touch height), as the drop's.
inline constexpr double kAxialTouchSettle = 1e-13;

/// How each discrete local maximum of the touch height is refined.
enum class AxialRefinement {
  /// On the surface's own elements near the sample (lowest_near): exact on a mesh, where every facet
  /// within reach is examined; on a smooth surface it leaves the sample as it is.
  OnElements,
  /// As OnElements, then, where the elements left the sample as it was (a smooth surface), a local
  /// search in the surface's parameters (Newton, as the drop's): converged on smooth surfaces too.
  InParametersThenOnElements,
};

/// The axial move that makes the pose touch the exact surface: the largest touch height over its
/// samples within reach, refined from every discrete local maximum. None where no point of it is
/// within reach.
[[nodiscard]] std::optional<AxialTouch> touch_along_axis(const ExactSurface& exact, const Cutter& cutter,
                                                         const ToolPosition& pos, double stop_mm,
                                                         AxialTouchScratch& scratch,
                                                         AxialRefinement refinement = AxialRefinement::OnElements,
                                                         double settle_mm = kAxialTouchSettle);

/// The point of `exact` near `near` that comes closest to the pose along its axis (a contact's
/// counterpart on the exact surface). Adds the rays it fires to `evaluations`.
[[nodiscard]] SurfacePoint closest_along_axis(const PartSurface& exact, const Cutter& cutter, const ToolPosition& pos,
                                              const SurfacePoint& near, double stop_mm, int& evaluations);

}  // namespace vcrf
