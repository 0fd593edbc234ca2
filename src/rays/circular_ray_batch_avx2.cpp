// The batch kernel for AVX2 with FMA: four lanes. Compiled with -mavx2 -mfma (src/CMakeLists.txt);
// called only where the CPU has both (circular_ray_batch.cpp).
#include "rays/circular_ray_batch_kernel.h"

namespace vcrf::circular_ray_kernel {
void fire_avx2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative) {
  fire<xsimd::fma3<xsimd::avx2>>(c, n, x, y, s, max_turn, positive, negative);
}
}  // namespace vcrf::circular_ray_kernel
