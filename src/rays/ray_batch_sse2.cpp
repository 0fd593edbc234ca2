// The batch kernels for SSE2 (every x86-64 CPU): two lanes.
#include "rays/ray_batch_kernel.h"

namespace vcrf::ray_kernel {
__attribute__((flatten)) void fire_sse2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative) {
  fire<xsimd::sse2>(c, n, x, y, s, max_turn, positive, negative);
}
__attribute__((flatten)) void touch_sse2(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out) {
  touch<xsimd::sse2>(c, f, n, x, y, z, out);
}
}  // namespace vcrf::ray_kernel
