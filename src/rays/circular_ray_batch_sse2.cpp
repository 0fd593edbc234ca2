// The batch kernel for SSE2 (every x86-64 CPU): two lanes.
#include "rays/circular_ray_batch_kernel.h"

namespace vcrf::circular_ray_kernel {
void fire_sse2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative) {
  fire<xsimd::sse2>(c, n, x, y, s, max_turn, positive, negative);
}
}  // namespace vcrf::circular_ray_kernel
