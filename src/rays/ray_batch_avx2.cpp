// The batch kernels for AVX2 with FMA: four lanes. Compiled with -mavx2 -mfma (src/CMakeLists.txt);
// called only where the CPU has both (ray_batch.cpp).
#include "rays/ray_batch_kernel.h"

namespace vcrf::ray_kernel {
void fire_avx2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative) {
  fire<xsimd::fma3<xsimd::avx2>>(c, n, x, y, s, max_turn, positive, negative);
}
void touch_avx2(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out) {
  touch<xsimd::fma3<xsimd::avx2>>(c, f, n, x, y, z, out);
}
}  // namespace vcrf::ray_kernel
