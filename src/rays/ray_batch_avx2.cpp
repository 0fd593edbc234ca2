// The batch kernels for AVX2: four lanes. Compiled with -mavx2 -ffp-contract=off -O2
// (src/CMakeLists.txt); called only where the CPU has AVX2 (ray_batch.cpp).
#include "rays/ray_batch_kernel.h"

namespace vcrf::ray_kernel {
__attribute__((flatten)) void fire_avx2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative) {
  fire<xsimd::avx2>(c, n, x, y, s, max_turn, positive, negative);
}
__attribute__((flatten)) void touch_avx2(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out) {
  touch<xsimd::avx2>(c, f, n, x, y, z, out);
}
}  // namespace vcrf::ray_kernel
