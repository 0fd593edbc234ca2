#include "simulate/tool_lower_sheet.h"

#include <algorithm>
#include <cmath>

namespace vcrf::simulate {
namespace {

constexpr double kNewtonZone = 1e-3;      // mm: below this distance Newton steps take over
constexpr double kConverged = 1e-13;      // mm: distance (or step) at which the entry is reached
constexpr int kSlowSteps = 40;            // safe steps within kNewtonZone before a line counts as grazing
constexpr double kGrazingWindow = 0.5;    // mm: window above a grazing z searched for the lowest distance
constexpr int kGoldenIterations = 80;     // shrink that window to about 1e-17 of itself
constexpr int kBisections = 80;
constexpr double kInvPhi = 0.6180339887498949;
constexpr double kFlatDerivative = 0.05;  // |f'| below this: Newton would step too far, stay safe
constexpr double kOvershoot = 1e-11;      // mm: a Newton step may end this far inside the solid
// Every step moves z up by at least one unit in the last place, so the march ends; this cap is a guard on
// top of that (a sphere step is at least kConverged, or the loop has returned: far fewer steps than this
// cross a tool of any size the cutter validation allows at the float resolution of z).
constexpr int kMaxSteps = 1000000;

/// Distance from X = (x, y, z) to the core (major circle, or disk for a bull-nose), and the z
/// component of the unit vector from the nearest core point to X (the derivative of D along z).
struct CoreDistance {
  double d = 0, dz = 0;
};

CoreDistance core_distance(const Cutter& cutter, const Pose& p, double x, double y, double z) {
  const double dx = x - p.cx, dy = y - p.cy, dzc = z - p.cz;
  const double h = dx * p.tx + dy * p.ty + dzc * p.tz;
  const double rx = dx - h * p.tx, ry = dy - h * p.ty, rz = dzc - h * p.tz;  // radial part
  const double rho = std::sqrt(rx * rx + ry * ry + rz * rz);
  double core_rho = cutter.ro;                                              // nearest core point's radius
  if (cutter.kind == CutterKind::Bullnose) core_rho = std::min(rho, cutter.ro);
  const double gap = rho - core_rho;
  const double d = std::sqrt(gap * gap + h * h);
  if (d == 0) return {0, 0};
  // X - k = gap * (radial / rho) + h t; on the axis (rho = 0) any radial direction serves (torus),
  // and the z part of gap * radial / rho is then taken as 0.
  const double radial_z = rho > 0 ? rz / rho : 0.0;
  return {d, (gap * radial_z + h * p.tz) / d};
}

}  // namespace

ShadowBox shadow_box(const Cutter& cutter, const Pose& pose) {
  return {cutter.ro * std::sqrt(std::max(0.0, 1 - pose.tx * pose.tx)) + cutter.ri,
          cutter.ro * std::sqrt(std::max(0.0, 1 - pose.ty * pose.ty)) + cutter.ri};
}

double lowest_z(const Cutter& cutter, const Pose& pose) {
  return pose.cz - cutter.ro * std::sqrt(std::max(0.0, 1 - pose.tz * pose.tz)) - cutter.ri;
}

double entry_z(const Cutter& cutter, const Pose& pose, double x, double y) {
  const double reach = cutter.ro + cutter.ri;  // every point of the solid is within this of C
  const double r2 = (x - pose.cx) * (x - pose.cx) + (y - pose.cy) * (y - pose.cy);
  if (r2 > reach * reach) return kMiss;
  const double half_chord = std::sqrt(reach * reach - r2);
  const double top = pose.cz + half_chord;
  auto f = [&](double z) { return core_distance(cutter, pose, x, y, z).d - cutter.ri; };
  double z = std::max(pose.cz - half_chord, lowest_z(cutter, pose));
  int slow_steps = 0;
  for (int step = 0; z <= top; ++step) {
    // Guard: far from the origin (tips 1000 mm up) a step below the spacing of doubles at z leaves z
    // where it is; the distance left is then below what z can resolve: z is the entry.
    if (step == kMaxSteps) return z;
    const CoreDistance c = core_distance(cutter, pose, x, y, z);
    const double fz = c.d - cutter.ri;
    if (fz <= kConverged) return z;
    double advance = fz;  // safe: fz is the distance to the solid
    if (fz < kNewtonZone && c.dz < -kFlatDerivative) {
      const double newton = -fz / c.dz;
      if (f(z + newton) >= -kOvershoot) advance = newton;  // outside, on it, or a round-off inside
    }
    if (advance <= kConverged) return z;
    if (fz < kNewtonZone && advance == fz) ++slow_steps;
    if (slow_steps < kSlowSteps) {
      if (z + advance == z) return z;  // the distance left is below the resolution of z
      z += advance;
      continue;
    }
    // Grazing: sphere steps crawl. The lowest f on a short window above z decides: below zero, the
    // entry is the root between z and it (bisection); above zero, the line passes by here.
    slow_steps = 0;
    double a = z, b = std::min(top, z + kGrazingWindow);
    double lo = a, hi = b;
    for (int it = 0; it < kGoldenIterations; ++it) {
      const double m1 = hi - kInvPhi * (hi - lo), m2 = lo + kInvPhi * (hi - lo);
      (f(m1) < f(m2) ? hi : lo) = (f(m1) < f(m2) ? m2 : m1);
    }
    const double z_min = 0.5 * (lo + hi), f_min = f(z_min);
    if (f_min <= kConverged) {
      double in = z_min;  // f(a) > 0 >= f(in)
      for (int it = 0; it < kBisections && in - a > kConverged; ++it) {
        const double mid = 0.5 * (a + in);
        (f(mid) > 0 ? a : in) = mid;
      }
      return in;
    }
    const double next = std::max(z_min, a + fz);  // past the near miss, never backwards
    if (!(next > z)) return z;                     // no progress at the resolution of z: at the entry
    z = next;
  }
  return kMiss;
}

}  // namespace vcrf::simulate
