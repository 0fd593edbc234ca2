// Circular rays of many surface points about one pivot frame at once: the samples' rays of a
// position (planner step 4), structure-of-arrays in and out, vectorised (xsimd: AVX2 with FMA where
// the CPU has it, else SSE2, chosen at run time). The same closed form as fire_circular_ray
// (rays/circular_ray.h; derivation docs/method.md, "Circular rays"), lane by lane; the hit with the
// smallest turn in each sense is picked by pseudo-angle and only its angle computed, so the answers
// agree with the scalar ray's to round-off (a few 1e-16 rad), not bit for bit.
#pragma once

#include "vcrf/cutter.h"

namespace vcrf {

/// Which instance runs: the best this CPU has, or SSE2 whatever it has (for tests of that instance).
enum class RayInstructions { Best, Sse2 };

/// Pivot-frame coordinates of `n` points (x, y, s as in PivotPoint) in; the smallest turn in each sense
/// that brings each onto the tool out (radians; 0 where a point is already inside the tool, +infinity
/// where its circle misses the tool or the turn exceeds `max_turn`). Does not allocate.
void fire_circular_rays(const Cutter& cutter, int n, const double* x, const double* y, const double* s,
                        double max_turn, double* positive, double* negative,
                        RayInstructions instructions = RayInstructions::Best);

/// The instruction set fire_circular_rays uses on this CPU ("avx2+fma" or "sse2").
[[nodiscard]] const char* circular_rays_instruction_set();

}  // namespace vcrf
