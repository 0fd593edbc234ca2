// atan2 for the rays, one at a time, as the batch rays compute it lane by lane (xsimd's double
// atan2: |y / x| reduced to |t| <= tan(pi/8) about 0, pi/4 or pi/2, then Cephes's rational
// approximation t + t z P(z) / Q(z), z = t^2, with the low bits of pi/4 and pi/2 added back). Within a
// couple of ulp of std::atan2 and several times cheaper than glibc's, which is correctly rounded
// through slow paths: the searches' rays spent 17-21 % of a mesh plan and 9 % of a patch plan in it.
// Unlike std::atan2 (and xsimd's), atan2(0, 0) is 0 whatever the signs (the ray's hit on the point
// itself). Compiled without fused multiply-adds, the same bits as the SSE2 and AVX2 lanes.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace vcrf {

namespace ray_atan2_detail {
inline double coef(std::uint64_t bits) { return std::bit_cast<double>(bits); }
}  // namespace ray_atan2_detail

[[nodiscard]] inline double ray_atan2(double y, double x) {
  using ray_atan2_detail::coef;
  if (y == 0 && x == 0) return 0;
  const double q = std::abs(y / x), recq = 1 / q;
  // kernel_atan(q, 1 / q), q >= 0.
  const bool below_3pio8 = q < coef(0x4003504f333f9de6ull);             // tan(3 pi / 8)
  const bool from_pio4 = below_3pio8 && q >= coef(0x3fda827999fcef31ull);  // tan(pi / 8)
  double base = below_3pio8 ? 0.0 : coef(0x3ff921fb54442d18ull);  // pi / 2
  if (from_pio4) base = coef(0x3fe921fb54442d18ull);             // pi / 4
  double t = below_3pio8 ? q : -recq;
  if (from_pio4) t = (q - 1.0) / (q + 1.0);
  const double z = t * t;
  const double p = coef(0xc0503669fd28ec8eull) +
                   z * (coef(0xc05eb8bf2d05ba25ull) +
                        z * (coef(0xc052c08c36880273ull) + z * (coef(0xc03028545b6b807aull) + z * coef(0xbfec007fa1f72594ull))));
  const double r = coef(0x4068519efbbd62ecull) +
                   z * (coef(0x407e563f13b049eaull) +
                        z * (coef(0x407b0e18d2e2be3bull) +
                             z * (coef(0x4064a0dd43b8fa25ull) + z * (coef(0x4038dbc45b14603cull) + z))));
  double a = t * (z * (p / r)) + t;
  if (from_pio4) a = a + coef(0x3c81a62633145c07ull);  // the low bits of pi / 4
  a = a + (below_3pio8 ? 0.0 : coef(0x3c91a62633145c07ull));  // the low bits of pi / 2
  const double angle = base + a;
  const double folded = x > 0 ? angle : coef(0x400921fb54442d18ull) - angle;  // pi - angle
  return std::signbit(y) ? -folded : folded;
}

}  // namespace vcrf
