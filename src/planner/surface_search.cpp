#include "planner/surface_search.h"

#include <cmath>
#include <numbers>
#include <algorithm>
#include <limits>

#include "planner/local_search.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The cost of a face parameter: +infinity where the face's trim leaves the parameter out.
double cost_at(const PartSurface& surface, int face, const Vec2& uv, const PointCost& cost) {
  return surface.admits(face, uv) ? cost(surface.point(face, uv)) : kInf;
}

}  // namespace

SurfaceSearchResult search_in_parameters(const PartSurface& surface, int face, const Vec2& start, const PointCost& cost,
                                         double stop_mm, double value_tolerance, const Vec3& zone_centre,
                                         double zone_radius_mm) {
  const ParamDomain d = surface.domain(face);
  LocalSearchOptions opt;
  opt.lo = d.lo;
  opt.hi = d.hi;
  opt.step = d.cell;
  opt.stop_fraction = stop_mm / d.cell_mm;
  opt.value_tolerance = value_tolerance;
  const auto in_zone = [&](const Vec2& uv) {
    return (surface.point(face, uv) - zone_centre).squaredNorm() < zone_radius_mm * zone_radius_mm;
  };
  if (zone_radius_mm > 0) opt.abort_at = in_zone;
  const LocalSearchResult r = local_minimize([&](const Vec2& uv) { return cost_at(surface, face, uv, cost); }, start, opt);
  SurfaceSearchResult out;
  out.at = surface.at(face, r.x);
  out.value = r.value;
  out.evaluations = r.evaluations;
  out.entered_zone = r.aborted;
  return out;
}

SurfaceSearchResult search_across_edges(const PartSurface& surface, SurfaceSearchResult found, const PointCost& cost,
                                        double stop_mm, double value_tolerance) {
  constexpr int kMaxCrossings = 4;  // a corner where four faces meet is crossed at most this often
  for (int k = 0; k < kMaxCrossings; ++k) {
    const std::optional<SurfacePoint> other = surface.across_edge(found.at);
    if (!other) break;
    SurfaceSearchResult next = search_in_parameters(surface, other->face, other->param, cost, stop_mm, value_tolerance);
    found.evaluations += next.evaluations;
    if (!(next.value < found.value)) break;
    next.evaluations = found.evaluations;
    found = next;
  }
  return found;
}

namespace {

/// param = centre + exp(tau) (cos psi, sin psi) * cell: exp(tau) counts cells, each at most cell_mm.
Vec2 polar_param(const ParamDomain& d, const SurfacePoint& centre, double tau, double psi) {
  const double r = std::exp(tau);
  return Vec2(centre.param.x() + r * std::cos(psi) * d.cell.x(), centre.param.y() + r * std::sin(psi) * d.cell.y());
}

}  // namespace

void polar_starts_with_rise(const PartSurface& surface, const SurfacePoint& centre, const PointCost& cost,
                            double r_min_mm, double r_max_mm, int radii, int angles, int count, PolarScratch& scratch,
                            std::vector<PolarStart>& out) {
  const ParamDomain d = surface.domain(centre.face);
  const double tau_min = std::log(r_min_mm / d.cell_mm), tau_max = std::log(r_max_mm / d.cell_mm);
  std::vector<double>& value = scratch.value;
  std::vector<Vec2>& param = scratch.param;
  value.resize(static_cast<size_t>(radii) * angles);
  param.resize(value.size());
  for (int i = 0; i < radii; ++i)
    for (int j = 0; j < angles; ++j) {
      const double tau = tau_min + (tau_max - tau_min) * i / std::max(radii - 1, 1);
      const Vec2 uv = polar_param(d, centre, tau, 2 * std::numbers::pi * j / angles).cwiseMax(d.lo).cwiseMin(d.hi);
      param[i * angles + j] = uv;
      value[i * angles + j] = cost_at(surface, centre.face, uv, cost);
    }
  using Minimum = PolarScratch::Minimum;
  std::vector<Minimum>& minima = scratch.minima;
  minima.clear();
  for (int i = 0; i < radii; ++i)
    for (int j = 0; j < angles; ++j) {
      const double v = value[i * angles + j];
      if (!std::isfinite(v)) continue;
      bool lowest = true;
      double rise = -kInf;
      for (int di = -1; di <= 1 && lowest; ++di)
        for (int dj = -1; dj <= 1 && lowest; ++dj) {
          const int ii = i + di, jj = (j + dj + angles) % angles;
          if ((di == 0 && dj == 0) || ii < 0 || ii >= radii) continue;
          const double w = value[ii * angles + jj];
          lowest = v < w || (v == w && i * angles + j < ii * angles + jj);
          if (std::isfinite(w)) rise = std::max(rise, w - v);
        }
      if (lowest) minima.push_back({v, i * angles + j, rise > -kInf ? rise : kInf});
    }
  std::sort(minima.begin(), minima.end(),
            [](const Minimum& a, const Minimum& b) { return a.value < b.value || (a.value == b.value && a.at < b.at); });
  out.clear();
  for (int k = 0; k < std::min(count, static_cast<int>(minima.size())); ++k)
    out.push_back({param[minima[k].at], minima[k].value, minima[k].rise});
}

std::vector<PolarStart> polar_starts_with_rise(const PartSurface& surface, const SurfacePoint& centre,
                                               const PointCost& cost, double r_min_mm, double r_max_mm, int radii,
                                               int angles, int count) {
  PolarScratch scratch;
  std::vector<PolarStart> out;
  polar_starts_with_rise(surface, centre, cost, r_min_mm, r_max_mm, radii, angles, count, scratch, out);
  return out;
}

std::vector<Vec2> polar_starts(const PartSurface& surface, const SurfacePoint& centre, const PointCost& cost,
                               double r_min_mm, double r_max_mm, int radii, int angles, int count) {
  std::vector<Vec2> out;
  for (const PolarStart& s : polar_starts_with_rise(surface, centre, cost, r_min_mm, r_max_mm, radii, angles, count))
    out.push_back(s.param);
  return out;
}

SurfaceSearchResult search_around(const PartSurface& surface, const SurfacePoint& centre, const Vec2& start,
                                  const PointCost& cost, double r_min_mm, double r_max_mm, double stop_mm,
                                  double value_tolerance, bool stop_at_centre) {
  const ParamDomain d = surface.domain(centre.face);
  // param = centre + exp(tau) (cos psi, sin psi) * cell: exp(tau) counts cells, each at most cell_mm.
  const double tau_min = std::log(r_min_mm / d.cell_mm), tau_max = std::log(r_max_mm / d.cell_mm);
  const auto param_at = [&](const Vec2& polar) {
    const double r = std::exp(polar.x());
    return Vec2(centre.param.x() + r * std::cos(polar.y()) * d.cell.x(),
                centre.param.y() + r * std::sin(polar.y()) * d.cell.y());
  };
  // Polar points beyond the domain's edge are taken to the edge (clamped), so that a minimum on the
  // edge can be slid along rather than walled in.
  const auto f = [&](const Vec2& polar) {
    return cost_at(surface, centre.face, param_at(polar).cwiseMax(d.lo).cwiseMin(d.hi), cost);
  };
  const Vec2 offset = (start - centre.param).cwiseQuotient(d.cell);
  const double r0 = offset.norm();
  const Vec2 polar0(std::clamp(std::log(std::max(r0, 1e-300)), tau_min, tau_max), std::atan2(offset.y(), offset.x()));
  LocalSearchOptions opt;
  constexpr double kTwoTurns = 4 * std::numbers::pi;  // psi is periodic: leave it room to wander
  opt.lo = Vec2(tau_min, polar0.y() - kTwoTurns);
  opt.hi = Vec2(tau_max, polar0.y() + kTwoTurns);
  opt.step = Vec2(0.5, 0.25);
  // A step (dtau, dpsi) moves at most r (|dtau| + |dpsi|) on the surface, r <= r_max.
  opt.stop_fraction = stop_mm / (r_max_mm * 0.75);
  opt.value_tolerance = value_tolerance;
  const double slack = 0.05;  // in tau: within 5 % of the bound in radius
  const auto at_centre = [&](const Vec2& polar) { return polar.x() < tau_min + slack; };
  if (stop_at_centre) opt.abort_at = at_centre;
  const LocalSearchResult r = local_minimize(f, polar0, opt);
  SurfaceSearchResult out;
  out.at = surface.at(centre.face, param_at(r.x).cwiseMax(d.lo).cwiseMin(d.hi));
  out.value = r.value;
  out.evaluations = r.evaluations;
  out.reached_centre = r.x.x() < tau_min + slack;
  out.reached_outer = r.x.x() > tau_max - slack;
  return out;
}

}  // namespace vcrf
