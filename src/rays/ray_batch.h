// Rays of many surface points at once, structure-of-arrays in and out, vectorised (xsimd: AVX2 where
// the CPU has it, else SSE2, chosen at run time; both give the same bits):
// - circular rays about one pivot frame (the samples' rays of a position, planner step 4): the closed
//   form of fire_circular_ray (rays/circular_ray.h; docs/method.md, "Circular rays") lane by lane; the
//   hit with the smallest turn in each sense is picked by pseudo-angle and only its angle computed;
// - rays along a tool's axis (vertical rays for a vertical tool: the drop's samples, planner step 1;
//   the final check's and the axial touch's scans): touch_height (rays/vertical_ray.h) in the tool's
//   frame.
// The answers agree with the scalar rays' to round-off (a few 1e-16), not bit for bit.
#pragma once

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"

namespace vcrf {

/// Which instance runs: the best this CPU has, or SSE2 whatever it has (for tests of that instance).
enum class RayInstructions { Best, Sse2 };

/// Pivot-frame coordinates of `n` points (x, y, s as in PivotPoint) in; the smallest turn in each sense
/// that brings each onto the tool out (radians; 0 where a point is already inside the tool, +infinity
/// where its circle misses the tool or the turn exceeds `max_turn`). Does not allocate.
void fire_circular_rays(const Cutter& cutter, int n, const double* x, const double* y, const double* s,
                        double max_turn, double* positive, double* negative,
                        RayInstructions instructions = RayInstructions::Best);

/// A tool's own frame: the centre of its insert-centre plane, its axis and two unit normals to it
/// (ToolFrame, planner/axial_clearance.h).
struct AxialFrame {
  Vec3 centre, axis, u, w;
  /// The vertical tool over (x, y) with its insert-centre plane at height 0: touch heights are then
  /// the scalar touch_height(cutter, rho, z) of each point.
  [[nodiscard]] static AxialFrame vertical(const Vec2& xy) {
    return {Vec3(xy.x(), xy.y(), 0), Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()};
  }
};

/// The height above the insert-centre plane, along the axis, at which the tool moving along its axis
/// touches each of `n` points (x, y, z): d . axis + lower_sheet_depth(|d - (d . axis) axis|) with
/// d = point - centre; -infinity where the axis-parallel ray misses the tool. Does not allocate.
void touch_heights(const Cutter& cutter, const AxialFrame& frame, int n, const double* x, const double* y,
                   const double* z, double* out, RayInstructions instructions = RayInstructions::Best);

/// The instruction set the batch rays use on this CPU ("avx2" or "sse2").
[[nodiscard]] const char* ray_batch_instruction_set();

}  // namespace vcrf
