#include "rays/ray_batch.h"

#include "rays/ray_batch_kernel.h"  // the instances' declarations (nothing instantiated here)

namespace vcrf {


namespace {
bool has_avx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
}  // namespace

void fire_circular_rays(const Cutter& cutter, int n, const double* x, const double* y, const double* s,
                        double max_turn, double* positive, double* negative, RayInstructions instructions) {
  const ray_kernel::Tool tool{cutter.ro, cutter.ri, cutter.kind == CutterKind::Bullnose};
  if (instructions == RayInstructions::Best && has_avx2())
    ray_kernel::fire_avx2(tool, n, x, y, s, max_turn, positive, negative);
  else
    ray_kernel::fire_sse2(tool, n, x, y, s, max_turn, positive, negative);
}

void touch_heights(const Cutter& cutter, const AxialFrame& frame, int n, const double* x, const double* y,
                   const double* z, double* out, RayInstructions instructions) {
  const ray_kernel::Tool tool{cutter.ro, cutter.ri, cutter.kind == CutterKind::Bullnose};
  ray_kernel::Frame f{};
  for (int k = 0; k < 3; ++k)
    f.centre[k] = frame.centre[k], f.axis[k] = frame.axis[k], f.u[k] = frame.u[k], f.w[k] = frame.w[k];
  if (instructions == RayInstructions::Best && has_avx2())
    ray_kernel::touch_avx2(tool, f, n, x, y, z, out);
  else
    ray_kernel::touch_sse2(tool, f, n, x, y, z, out);
}

const char* ray_batch_instruction_set() { return has_avx2() ? "avx2" : "sse2"; }

}  // namespace vcrf
