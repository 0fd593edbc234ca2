// Random test cases for the property tests (tests/property/): parts of bounded slope, cutters of both
// models, footprints and raster angles, each drawn from one seed so that a failure reproduces from the
// seed alone. The seeds come from the environment for long runs by hand:
//   VCRF_PROPERTY_SEED  the first seed (default 1)
//   VCRF_PROPERTY_CASES how many consecutive seeds (default: the small fixed set CI runs)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/nurbs_shapes.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/cutter.h"
#include "vcrf/footprint.h"
#include "vcrf/nurbs_patch.h"
#include "vcrf/part.h"

namespace vcrf::test {

/// The seeds to run: VCRF_PROPERTY_SEED, VCRF_PROPERTY_SEED + 1, ... (VCRF_PROPERTY_CASES of them), or
/// `ci_cases` seeds from 1 when the variables are unset. A malformed value is a test set-up error.
inline std::vector<unsigned> property_seeds(unsigned ci_cases) {
  const auto read = [](const char* name, unsigned fallback) {
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    char* end = nullptr;
    const unsigned long v = std::strtoul(text, &end, 10);
    if (*end != '\0' || v > 1000000000ul) {
      std::fprintf(stderr, "%s must be a whole number, not '%s'\n", name, text);
      std::abort();
    }
    return static_cast<unsigned>(v);
  };
  const unsigned first = read("VCRF_PROPERTY_SEED", 1);
  const unsigned count = read("VCRF_PROPERTY_CASES", ci_cases);
  std::vector<unsigned> seeds;
  for (unsigned k = 0; k < count; ++k) seeds.push_back(first + k);
  return seeds;
}

/// Names each parameterised test after its seed ("seed_17"), for --gtest_filter.
struct SeedName {
  template <class ParamInfo>
  std::string operator()(const ParamInfo& p) const { return "seed_" + std::to_string(p.param); }
};

/// A uniform number in [lo, hi) from the generator's own bits (std::uniform_real_distribution is
/// implementation-defined: a seed must give the same case with any standard library).
inline double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

/// How to run one seed again, for every failure message.
inline std::string rerun_hint(unsigned seed) {
  return "seed " + std::to_string(seed) + " (rerun: VCRF_PROPERTY_SEED=" + std::to_string(seed) +
         " VCRF_PROPERTY_CASES=1)";
}

/// A height field z = f(x, y) over [x0, x0 + size] x [y0, y0 + size] with |df/dx|, |df/dy| <= slope, plus its
/// closed-form inverse: every random part is one, so that "the contact lies on the part" is a closed
/// form (the vertical distance bounds the distance to the part from above).
struct RandomPart {
  Part part = Part::of_faces("empty", {PartFace{std::make_shared<BezierPatch>(
                                           std::vector<std::vector<Vec3>>{{Vec3(0, 0, 0), Vec3(0, 1, 0)},
                                                                          {Vec3(1, 0, 0), Vec3(1, 1, 0)}}),
                                       {}, "unit"}});
  std::shared_ptr<const Face> graph;  ///< one face with x = x0 + size u, y = y0 + size v (the whole part)
  double x0 = 0, y0 = 0, size = 1;
  double slope = 0;                   ///< bound of |df/dx| and |df/dy| the net was drawn with
  std::string description;

  /// The part's height above (x, y), inside its XY square.
  [[nodiscard]] double height(const Vec2& xy) const {
    return graph->point(Vec2((xy.x() - x0) / size, (xy.y() - y0) / size)).z();
  }
  [[nodiscard]] bool over(const Vec2& xy, double margin) const {
    return xy.x() >= x0 - margin && xy.x() <= x0 + size + margin && xy.y() >= y0 - margin &&
           xy.y() <= y0 + size + margin;
  }
};

namespace detail {

/// Heights of a smooth trend (a plane and a product of sines) plus independent noise, the two sharing
/// the slope budget: along a net direction with abscissae x_i the differences z_{i+1} - z_i stay within
/// slope (x_{i+1} - x_i) (the trend by the mean value theorem, the noise by its amplitude), and a
/// B-spline or Bézier whose x(u) is linear then has |dz/dx| <= slope (its derivative is a convex
/// combination of the difference quotients).
struct HeightDraw {
  double gx, gy, wave, kx, ky, phase_x, phase_y, noise, base;
  HeightDraw(std::mt19937& rng, double size, double slope, double min_gap) {
    const auto unit = [&rng] { return uniform(rng, -1, 1); };
    const auto pos = [&rng] { return uniform(rng, 0, 1); };
    const double trend = slope * (0.3 + 0.5 * pos());  // the rest of the budget is noise
    gx = trend * 0.4 * unit(), gy = trend * 0.4 * unit();
    kx = 2 * std::numbers::pi / (size * (0.4 + 1.6 * pos()));
    ky = 2 * std::numbers::pi / (size * (0.4 + 1.6 * pos()));
    // |d/dx (wave sin sin)| <= wave kx: what is left of the trend's share after the plane.
    const double left = trend - std::hypot(gx, gy);
    wave = left / std::max(kx, ky) * unit();
    phase_x = std::numbers::pi * unit(), phase_y = std::numbers::pi * unit();
    noise = 0.5 * (slope - trend) * min_gap * pos();
    base = size * (0.1 + 0.3 * pos());
  }
  [[nodiscard]] double at(double x, double y, std::mt19937& rng) const {
    return base + gx * x + gy * y + wave * std::sin(kx * x + phase_x) * std::sin(ky * y + phase_y) + noise * uniform(rng, -1, 1);
  }
};

/// A clamped knot vector of degree p for n control points over [0, 1], interior knots drawn at random
/// but no two closer than a third of the uniform spacing (so that no span is degenerate).
inline std::vector<double> random_knots(std::mt19937& rng, int p, int n) {
  const int interior = n - p - 1;
  std::vector<double> knots(p + 1, 0.0);
  const double spacing = 1.0 / (interior + 1);
  for (int k = 1; k <= interior; ++k) knots.push_back(k * spacing + uniform(rng, -spacing / 3, spacing / 3));
  knots.insert(knots.end(), p + 1, 1.0);
  return knots;
}

/// Greville abscissae of a knot vector: the control abscissae for which x(u) = u exactly (linear precision).
inline std::vector<double> greville(const std::vector<double>& knots, int p, int n) {
  std::vector<double> g(n);
  for (int i = 0; i < n; ++i) {
    double s = 0;
    for (int k = 1; k <= p; ++k) s += knots[i + k];
    g[i] = s / p;
  }
  return g;
}

inline double min_gap(const std::vector<double>& a) {
  double g = 1;
  for (std::size_t i = 1; i < a.size(); ++i) g = std::min(g, a[i] - a[i - 1]);
  return g;
}

}  // namespace detail

/// A random Bézier patch, a random B-spline (clamped, random interior knots), or a Bézier patch cut
/// into four faces at a random parameter (a part of several faces: the same surface), over a square of
/// random size and position, with |dz/dx|, |dz/dy| <= slope.
inline RandomPart random_part(std::mt19937& rng, double max_slope) {
  const auto pos = [&rng] { return uniform(rng, 0, 1); };
  RandomPart out;
  out.size = 20 + 100 * pos();
  out.x0 = 200 * (pos() - 0.5), out.y0 = 200 * (pos() - 0.5);
  out.slope = max_slope * (0.2 + 0.8 * pos());
  const int kind = static_cast<int>(rng() % 3);
  std::ostringstream what;
  what.precision(4);
  if (kind == 1) {
    NurbsData d;
    d.degree_u = 2 + static_cast<int>(rng() % 2), d.degree_v = 2 + static_cast<int>(rng() % 2);
    const int nu = d.degree_u + 1 + static_cast<int>(rng() % 5), nv = d.degree_v + 1 + static_cast<int>(rng() % 5);
    d.knots_u = detail::random_knots(rng, d.degree_u, nu);
    d.knots_v = detail::random_knots(rng, d.degree_v, nv);
    const std::vector<double> gu = detail::greville(d.knots_u, d.degree_u, nu);
    const std::vector<double> gv = detail::greville(d.knots_v, d.degree_v, nv);
    const detail::HeightDraw h(rng, out.size, out.slope, out.size * std::min(detail::min_gap(gu), detail::min_gap(gv)));
    d.control_points.assign(nu, std::vector<Vec3>(nv));
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const double x = out.x0 + out.size * gu[i], y = out.y0 + out.size * gv[j];
        d.control_points[i][j] = Vec3(x, y, h.at(x - out.x0, y - out.y0, rng));
      }
    what << "bspline degrees " << d.degree_u << "x" << d.degree_v << ", net " << nu << "x" << nv;
    out.graph = std::make_shared<NurbsPatch>(d);
    out.part = Part::of_faces("random bspline", {PartFace{out.graph, {}, "bspline"}});
  } else {
    const int m = 2 + static_cast<int>(rng() % 4), n = 2 + static_cast<int>(rng() % 4);
    const detail::HeightDraw h(rng, out.size, out.slope, out.size / std::max(m, n));
    std::vector<std::vector<Vec3>> net(m + 1, std::vector<Vec3>(n + 1));
    for (int i = 0; i <= m; ++i)
      for (int j = 0; j <= n; ++j) {
        const double x = out.size * i / m, y = out.size * j / n;
        net[i][j] = Vec3(out.x0 + x, out.y0 + y, h.at(x, y, rng));
      }
    const BezierPatch patch(net);
    out.graph = std::make_shared<BezierPatch>(patch);
    what << "bezier degrees " << m << "x" << n;
    if (kind == 0) {
      out.part = Part::of_faces("random bezier", {PartFace{out.graph, {}, "bezier"}});
    } else {
      const double su = 0.3 + 0.4 * pos(), sv = 0.3 + 0.4 * pos();
      std::vector<PartFace> faces;
      int k = 0;
      for (const BezierPatch& piece : split_bezier(patch, su, sv))
        faces.push_back(PartFace{std::make_shared<BezierPatch>(piece), {}, "piece " + std::to_string(++k)});
      out.part = Part::of_faces("random split bezier", std::move(faces));
      what << " cut into 4 faces at (" << su << ", " << sv << ")";
    }
  }
  what << ", square " << out.size << " mm at (" << out.x0 << ", " << out.y0 << "), slope <= " << out.slope;
  out.description = what.str();
  return out;
}

/// A cutter of either model with Ro in [0.5, 12] and Ri in [0.5, 10] mm; about a third of them with
/// Ri > Ro (a torus whose open centre closes: a spindle torus).
inline Cutter random_cutter(std::mt19937& rng) {
  const auto pos = [&rng] { return uniform(rng, 0, 1); };
  Cutter c;
  c.kind = rng() % 2 == 0 ? CutterKind::Torus : CutterKind::Bullnose;
  c.ro = 0.5 + 11.5 * pos();
  c.ri = 0.5 + 9.5 * pos();
  if (rng() % 3 == 0 && c.ri <= c.ro) std::swap(c.ro, c.ri);
  if (c.ri == c.ro) c.ri *= 1.1;
  return c;
}

inline std::string describe(const Cutter& c) {
  std::ostringstream s;
  s.precision(5);
  s << to_string(c.kind) << " Ro " << c.ro << " Ri " << c.ri;
  return s.str();
}

/// A footprint over part of the square (and up to a tenth of it beyond), along x or y, of about
/// 20 to 60 positions.
inline FootprintSpec random_footprint(std::mt19937& rng, const RandomPart& part) {
  const auto pos = [&rng] { return uniform(rng, 0, 1); };
  const double s = part.size;
  FootprintSpec f;
  f.axis = rng() % 2 == 0 ? PassAxis::Y : PassAxis::X;
  const double a0 = -0.1 * s + 0.4 * s * pos(), a1 = a0 + 0.3 * s + 0.4 * s * pos();
  const double b0 = -0.1 * s + 0.4 * s * pos(), b1 = b0 + 0.3 * s + 0.4 * s * pos();
  const bool y = f.axis == PassAxis::Y;
  f.across_start = (y ? part.x0 : part.y0) + a0, f.across_end = (y ? part.x0 : part.y0) + a1;
  f.along_start = (y ? part.y0 : part.x0) + b0, f.along_end = (y ? part.y0 : part.x0) + b1;
  const int passes = 2 + static_cast<int>(rng() % 3);
  f.side_step = (a1 - a0) / passes;
  f.forward_step = (b1 - b0) / (6 + static_cast<int>(rng() % 10));
  f.zigzag = rng() % 2 == 0;
  return f;
}

inline std::string describe(const FootprintSpec& f) {
  std::ostringstream s;
  s.precision(5);
  s << "footprint along " << (f.axis == PassAxis::Y ? "y" : "x") << ": across " << f.across_start << ".."
    << f.across_end << " step " << f.side_step << ", along " << f.along_start << ".." << f.along_end << " step "
    << f.forward_step << (f.zigzag ? ", zigzag" : "");
  return s.str();
}

/// The planner's sample spacing for a cutter, as `vcrf plan` settles it: 1 mm, at most (Ro + Ri) / 4.
inline double sample_spacing_for(const Cutter& c) { return std::min(1.0, (c.ro + c.ri) / 4); }

}  // namespace vcrf::test
