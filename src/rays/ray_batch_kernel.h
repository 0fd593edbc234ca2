// The lane-by-lane closed forms of rays/ray_batch.h, for one xsimd architecture. Instantiated only
// by the per-architecture sources (ray_batch_{sse2,avx2}.cpp), which are compiled with that
// architecture's flags and without contraction into fused multiply-adds (-ffp-contract=off): both
// instances do the same operations in the same order, so they give the same bits, on any CPU
// (tests/rays/ray_batch_test.cpp). ray_batch.cpp includes it for the declarations at the end only.
// It uses nothing but xsimd (templates on the architecture), and the instances' entry points are
// flattened (every call inlined into them, whatever the optimisation level), so that no inline
// function shared with other translation units is emitted here with AVX2 instructions for the linker
// to pick.
#pragma once

#include <xsimd/xsimd.hpp>

namespace vcrf::ray_kernel {

/// The cutter as the kernel needs it: plain numbers.
struct Tool {
  double ro, ri;
  bool bullnose;
};

/// A point deeper than this inside the solid is already in contact (the scalar ray's kInsideTolerance).
constexpr double kInsideTolerance = 1e-9;

template <class B>
struct Best {
  B pseudo, dot, cross;
};

/// The scalar ray's "diamond angle" of (x, y), over lanes: a pseudo-angle increasing with the angle
/// over [0, 2 pi), from 0 to 4. Lanes not taken may divide by zero; their values are discarded.
template <class B>
B diamond_angle(const B& x, const B& y) {
  const B zero(0.0);
  const B upper = xsimd::select(x >= zero, xsimd::select(x + y > zero, y / (x + y), zero), B(1.0) - x / (y - x));
  const B lower = xsimd::select(x < zero, B(2.0) - y / (-x - y), B(3.0) + x / (x - y));
  return xsimd::select(y >= zero, upper, lower);
}

/// Offers the hit (hx, hy) of the point (px, py), where `valid`, to both senses' bests.
template <class B>
void offer(const B& hx, const B& hy, const B& px, const B& py, const typename B::batch_bool_type& valid, Best<B>& pos,
           Best<B>& neg) {
  const B cross = hx * py - hy * px, dot = hx * px + hy * py;
  const B pp = diamond_angle(dot, cross), pn = diamond_angle(dot, -cross);
  const auto take_p = valid && (pp < pos.pseudo), take_n = valid && (pn < neg.pseudo);
  pos = {xsimd::select(take_p, pp, pos.pseudo), xsimd::select(take_p, dot, pos.dot), xsimd::select(take_p, cross, pos.cross)};
  neg = {xsimd::select(take_n, pn, neg.pseudo), xsimd::select(take_n, dot, neg.dot), xsimd::select(take_n, -cross, neg.cross)};
}

/// The turn of a best hit: atan2(cross, dot) in [0, 2 pi); +infinity where there is none or beyond
/// `max_turn`; 0 where the point is inside.
template <class B>
B turn_of(const Best<B>& best, const typename B::batch_bool_type& inside, double max_turn) {
  constexpr double kInf = __builtin_inf();
  const B zero(0.0);
  // xsimd's atan2(0, 0) is NaN where std::atan2's is 0 (a hit on the point itself).
  const B a = xsimd::select(best.cross == zero && best.dot == zero, zero, xsimd::atan2(best.cross, best.dot));
  const B wrapped = xsimd::select(a < zero, a + B(2 * 3.14159265358979323846), a);
  const auto none = best.pseudo == B(kInf);
  const B t = xsimd::select(none || wrapped > B(max_turn), B(kInf), wrapped);
  return xsimd::select(inside, zero, t);
}

template <class B>
void lanes(const Tool& c, const B& x, const B& y, const B& s, double max_turn, B& positive, B& negative) {
  constexpr double kInf = __builtin_inf();
  const B zero(0.0), ro(c.ro), ri(c.ri), ri2(c.ri * c.ri);
  // Depth inside the solid, from the distance to its core (the major circle, or disk for a bull-nose).
  const B rx = x + ro, s2 = s * s;
  B radial = xsimd::sqrt(rx * rx + s2) - ro;
  if (c.bullnose) radial = xsimd::max(radial, zero);
  const auto inside = ri - xsimd::sqrt(radial * radial + y * y) > B(kInsideTolerance);
  Best<B> pos{B(kInf), zero, zero}, neg{B(kInf), zero, zero};
  // The torus (for a bull-nose its outer half): x_T = Ro (s^2 / B - 1) - B / (4 Ro), y_T = +- sqrt(R^2 - x_T^2).
  const B r2 = x * x + y * y, b = r2 + s2 - ri2;
  const auto b_positive = b > zero;
  const B bs = xsimd::select(b_positive, b, B(1.0));
  const B xt = ro * (s2 / bs - B(1.0)) - bs / (B(4.0) * ro);
  const B rest = r2 - xt * xt;
  auto on_torus = b_positive && rest >= zero;
  if (c.bullnose) on_torus = on_torus && (ro * s2 / bs + bs / (B(4.0) * ro) >= ro);
  const B yt = xsimd::sqrt(xsimd::max(rest, zero));
  offer(xt, -yt, x, y, on_torus, pos, neg);
  offer(xt, yt, x, y, on_torus, pos, neg);
  if (c.bullnose) {
    // The flat faces y = +- Ri of the disk rho <= Ro: x = +- sqrt(R^2 - Ri^2).
    const auto meets_plane = r2 >= ri2;
    const B xf = xsimd::sqrt(xsimd::max(r2 - ri2, zero));
    for (const B& xh : {xf, -xf}) {
      const auto on_disk = meets_plane && ((xh + ro) * (xh + ro) + s2 <= ro * ro);
      offer(xh, -ri, x, y, on_disk, pos, neg);
      offer(xh, ri, x, y, on_disk, pos, neg);
    }
  }
  positive = turn_of(pos, inside, max_turn);
  negative = turn_of(neg, inside, max_turn);
}

/// All `n` points: whole batches, then the rest through one padded batch.
template <class Arch>
void fire(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn, double* positive,
          double* negative) {
  using B = xsimd::batch<double, Arch>;
  constexpr int kWidth = static_cast<int>(B::size);
  int k = 0;
  for (; k + kWidth <= n; k += kWidth) {
    B p, q;
    lanes(c, B::load_unaligned(x + k), B::load_unaligned(y + k), B::load_unaligned(s + k), max_turn, p, q);
    p.store_unaligned(positive + k);
    q.store_unaligned(negative + k);
  }
  if (k == n) return;
  alignas(64) double tx[kWidth] = {}, ty[kWidth] = {}, ts[kWidth] = {}, tp[kWidth], tq[kWidth];
  for (int j = 0; k + j < n; ++j) tx[j] = x[k + j], ty[j] = y[k + j], ts[j] = s[k + j];
  B p, q;
  lanes(c, B::load_aligned(tx), B::load_aligned(ty), B::load_aligned(ts), max_turn, p, q);
  p.store_aligned(tp);
  q.store_aligned(tq);
  for (int j = 0; k + j < n; ++j) positive[k + j] = tp[j], negative[k + j] = tq[j];
}

/// A tool frame as plain numbers (AxialFrame).
struct Frame {
  double centre[3], axis[3], u[3], w[3];
};

/// touch_heights over whole batches, then the rest through one padded batch.
template <class Arch>
void touch(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out) {
  using B = xsimd::batch<double, Arch>;
  constexpr int kWidth = static_cast<int>(B::size);
  constexpr double kInf = __builtin_inf();
  const B ro(c.ro), ri2(c.ri * c.ri), zero(0.0);
  const auto lane = [&](const B& px, const B& py, const B& pz) {
    const B dx = px - B(f.centre[0]), dy = py - B(f.centre[1]), dz = pz - B(f.centre[2]);
    const B a = dx * B(f.u[0]) + dy * B(f.u[1]) + dz * B(f.u[2]);
    const B b = dx * B(f.w[0]) + dy * B(f.w[1]) + dz * B(f.w[2]);
    const B h = dx * B(f.axis[0]) + dy * B(f.axis[1]) + dz * B(f.axis[2]);
    const B off = xsimd::sqrt(a * a + b * b) - ro;
    const B d2 = ri2 - off * off;
    auto hits = d2 >= zero;
    B depth = xsimd::sqrt(xsimd::max(d2, zero));
    if (c.bullnose) {  // the flat bottom inside Ro
      const auto flat = off <= zero;
      depth = xsimd::select(flat, B(c.ri), depth);
      hits = hits || flat;
    }
    return xsimd::select(hits, h + depth, B(-kInf));
  };
  int k = 0;
  for (; k + kWidth <= n; k += kWidth)
    lane(B::load_unaligned(x + k), B::load_unaligned(y + k), B::load_unaligned(z + k)).store_unaligned(out + k);
  if (k == n) return;
  alignas(64) double tx[kWidth] = {}, ty[kWidth] = {}, tz[kWidth] = {}, to[kWidth];
  for (int j = 0; k + j < n; ++j) tx[j] = x[k + j], ty[j] = y[k + j], tz[j] = z[k + j];
  lane(B::load_aligned(tx), B::load_aligned(ty), B::load_aligned(tz)).store_aligned(to);
  for (int j = 0; k + j < n; ++j) out[k + j] = to[j];
}

/// The per-architecture instances (ray_batch_sse2.cpp, ray_batch_avx2.cpp).
void fire_sse2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative);
void fire_avx2(const Tool& c, int n, const double* x, const double* y, const double* s, double max_turn,
               double* positive, double* negative);
void touch_sse2(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out);
void touch_avx2(const Tool& c, const Frame& f, int n, const double* x, const double* y, const double* z, double* out);

}  // namespace vcrf::ray_kernel
