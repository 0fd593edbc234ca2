#include "rays/circular_ray_batch.h"

#include "rays/circular_ray_batch_kernel.h"  // the instances' declarations (nothing instantiated here)

namespace vcrf {


namespace {
bool has_avx2_fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}
}  // namespace

void fire_circular_rays(const Cutter& cutter, int n, const double* x, const double* y, const double* s,
                        double max_turn, double* positive, double* negative, RayInstructions instructions) {
  const circular_ray_kernel::Tool tool{cutter.ro, cutter.ri, cutter.kind == CutterKind::Bullnose};
  if (instructions == RayInstructions::Best && has_avx2_fma())
    circular_ray_kernel::fire_avx2(tool, n, x, y, s, max_turn, positive, negative);
  else
    circular_ray_kernel::fire_sse2(tool, n, x, y, s, max_turn, positive, negative);
}

const char* circular_rays_instruction_set() { return has_avx2_fma() ? "avx2+fma" : "sse2"; }

}  // namespace vcrf
