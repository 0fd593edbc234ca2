// The ridge between two passes (docs/scallop.md). Each pass's swept envelope on a vertical line comes
// from the same verify-independent lower sheet as the simulation (simulate/tool_lower_sheet.h): poses
// sampled along the pass, then a golden-section search in the interpolation parameter around each
// sampled local minimum near the lowest. On a cross section the lower envelope of the two passes rises
// from each pass line towards a crest where the two envelopes cross: samples find the crossings, and
// bisection puts each crest to kCrestToleranceMm.
#include "simulate/ridge.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "planner/parallel_chunks.h"
#include "simulate/tool_lower_sheet.h"
#include "vcrf/error.h"
#include "vcrf/footprint.h"
#include "iteration_limits.h"

namespace vcrf {
namespace {

constexpr double kInvPhi = 0.6180339887498949;   // 1 / golden ratio
constexpr double kParameterTolerance = 1e-7;     // golden-section stop, in steps between cuts
/// Sampled local minima this close to the lowest sample are refined (as the simulation does: the
/// sampling error of the lowest pose is far below it at any sensible step).
constexpr double kRefineMarginMm = 0.25;
constexpr double kCrestToleranceMm = 1e-4;       // bisection of a crossing of the two envelopes
/// Local maxima of the sections' ridge at or above this fraction of the target (or of the largest, with
/// no target) are refined between the sections.
constexpr double kRefineFraction = 0.5;
/// The finest refinement along the passes accepted.
constexpr double kFinestRefineMm = 1e-3;
/// Across a section, the highest local maxima of the sampled heights refined, and to what.
constexpr std::size_t kPeaksRefinedAcross = 2;
constexpr double kPeakToleranceMm = 0.01;
/// The judged box is this much larger, so that its edge (the first section, a clipped section's ends)
/// is inside it whatever the rounding.
constexpr double kEdgeSlackMm = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

simulate::Pose pose_at(const std::vector<ToolPosition>& run, double sigma, double ri) {
  const int last = static_cast<int>(run.size()) - 1;
  const int k = std::clamp(static_cast<int>(std::floor(sigma)), 0, std::max(0, last - 1));
  const double s = last == 0 ? 0.0 : std::clamp(sigma - k, 0.0, 1.0);
  const Vec3 tip = last == 0 ? run[0].tip : ((1 - s) * run[k].tip + s * run[k + 1].tip).eval();
  Vec3 axis = last == 0 ? run[0].axis : ((1 - s) * run[k].axis + s * run[k + 1].axis).eval();
  axis.normalize();
  const Vec3 c = tip + ri * axis;
  return {c.x(), c.y(), c.z(), axis.x(), axis.y(), axis.z()};
}

/// XY distance from `p` to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

struct Sample {
  int run;
  double sigma, z;
};

double golden_lowest(const std::vector<ToolPosition>& run, const Cutter& cutter, const Vec2& xy, double a, double b,
                     double z_known) {
  const auto f = [&](double sigma) { return simulate::entry_z(cutter, pose_at(run, sigma, cutter.ri), xy.x(), xy.y()); };
  if (b <= a) return z_known;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = f(c), fd = f(d);
  double best = std::min({z_known, fc, fd});
  for (int it = 0; it < kMaxGoldenSectionSteps && b - a > kParameterTolerance; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - kInvPhi * (b - a);
      fc = f(c);
      best = std::min(best, fc);
    } else {
      a = c, c = d, fc = fd;
      d = a + kInvPhi * (b - a);
      fd = f(d);
      best = std::min(best, fd);
    }
  }
  return best;
}

/// Refines a local maximum at `centre` (its neighbours `w` away lower): the points half as far on
/// either side are tried, the highest of the three kept, until `w` is below `finest` (at most
/// kMaxBisectionSteps halvings); points outside [lo, hi] are not tried. `higher(x)` evaluates x and
/// says whether it is higher than the best so far (and keeps it then).
template <class Higher>
void climb_peak(double centre, double w, double finest, double lo, double hi, Higher higher) {
  for (int it = 0; it < kMaxBisectionSteps && w >= finest; ++it, w /= 2) {
    const double c = centre;
    for (const double x : {c - w, c + w})
      if (x >= lo && x <= hi && higher(x)) centre = x;
  }
}

}  // namespace

void RidgeOptions::validate() const {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(section_spacing_mm)) throw InputError("ridge: the section spacing must be a positive number of mm");
  if (!positive(across_spacing_mm)) throw InputError("ridge: the spacing across must be a positive number of mm");
  if (!(end_margin_mm >= 0) || !std::isfinite(end_margin_mm))
    throw InputError("ridge: the end margin must be a non-negative number of mm");
  if (sub_steps < 1 || sub_steps > 64) throw InputError("ridge: the sub-steps must be 1 to 64");
  // (Finer than a micrometre the halving would run its 200 steps per peak: hours for a plan.)
  if (!(refine_spacing_mm == 0 || refine_spacing_mm >= kFinestRefineMm) || !std::isfinite(refine_spacing_mm))
    throw InputError("ridge: the refinement spacing must be 0 (none) or at least 0.001 mm");
  if (!(target_mm >= 0) || !std::isfinite(target_mm)) throw InputError("ridge: the target must be a non-negative number of mm");
  if (!std::isfinite(edge_margin_mm)) throw InputError("ridge: the edge margin must be a number of mm");
}

namespace {

/// pass_envelope_z() with the caller's scratch for the samples (no allocation per point once warm).
double envelope_z(const PassSweep& pass, const Cutter& cutter, const Vec2& xy, int sub_steps,
                  std::vector<Sample>& samples) {
  const double reach = cutter.ro + cutter.ri + 1e-9;  // the shadow's radius about the centre C
  const auto centre_xy = [&](const ToolPosition& p) -> Vec2 { return (p.tip + cutter.ri * p.axis).head<2>(); };
  // Candidate samples with the lowest z of their whole solid, a bound below their entry height: taken
  // lowest first, the rest skipped once the bound cannot come near the lowest entry found.
  samples.clear();
  for (int r = 0; r < static_cast<int>(pass.size()); ++r) {
    const std::vector<ToolPosition>& run = pass[r];
    double last_sigma = -1;
    for (int k = 0; k + 1 < static_cast<int>(run.size()); ++k) {
      if (distance_to_segment(xy, centre_xy(run[k]), centre_xy(run[k + 1])) > reach) continue;
      for (int j = 0; j <= sub_steps; ++j) {
        const double sigma = k + static_cast<double>(j) / sub_steps;
        if (sigma <= last_sigma) continue;
        samples.push_back({r, sigma, simulate::lowest_z(cutter, pose_at(run, sigma, cutter.ri))});
        last_sigma = sigma;
      }
    }
  }
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.z < b.z; });
  double best = kInf;
  std::size_t evaluated = 0;
  for (; evaluated < samples.size() && samples[evaluated].z < best + kRefineMarginMm; ++evaluated) {
    Sample& e = samples[evaluated];
    e.z = simulate::entry_z(cutter, pose_at(pass[e.run], e.sigma, cutter.ri), xy.x(), xy.y());
    best = std::min(best, e.z);
  }
  samples.resize(evaluated);  // the ones skipped count as higher
  std::sort(samples.begin(), samples.end(),
            [](const Sample& a, const Sample& b) { return a.run != b.run ? a.run < b.run : a.sigma < b.sigma; });
  if (!std::isfinite(best)) return kInf;
  const double h = 1.0 / sub_steps;
  double lowest = best;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (!(s.z <= best + kRefineMarginMm)) continue;
    const auto neighbour_lower = [&](std::size_t j, bool strictly) {
      return samples[j].run == s.run && std::abs(samples[j].sigma - s.sigma) < h + 1e-9 &&
             (strictly ? samples[j].z < s.z : samples[j].z <= s.z);
    };
    if ((i > 0 && neighbour_lower(i - 1, true)) || (i + 1 < samples.size() && neighbour_lower(i + 1, false))) continue;
    const std::vector<ToolPosition>& run = pass[s.run];
    const double a = std::max(0.0, s.sigma - h), b = std::min(static_cast<double>(run.size()) - 1, s.sigma + h);
    lowest = std::min(lowest, golden_lowest(run, cutter, xy, a, b, s.z));
  }
  return lowest;
}

}  // namespace

double pass_envelope_z(const PassSweep& pass, const Cutter& cutter, const Vec2& xy, int sub_steps) {
  std::vector<Sample> samples;
  return envelope_z(pass, cutter, xy, sub_steps, samples);
}

RidgeReport estimate_ridge(const PassSweep& a, const PassSweep& b, const Vec2& across, const PartSurface& part,
                           const Cutter& cutter, const RidgeOptions& options,
                           const std::vector<const PassSweep*>& earlier) {
  options.validate();
  const auto first_cut = [](const PassSweep& pass) -> const ToolPosition& {
    for (const auto& run : pass)
      if (!run.empty()) return run.front();
    throw InputError("ridge: a pass has no cut position");
  };
  const Vec2 n = across.normalized();
  const Vec2 d(-n.y(), n.x());
  const double offset_a = n.dot(first_cut(a).footprint), offset_b = n.dot(first_cut(b).footprint);
  // Along each pass, the stretch both its footprints and its contacts cover: beyond the outermost contact
  // the tool touches nothing, and past the last footprint its solid rounds off; what is left there (a
  // pass ending inside the part) is the pass end's, not the side step's.
  const auto along_extent = [&](const PassSweep& pass) {
    double lo = kInf, hi = -kInf, contact_lo = kInf, contact_hi = -kInf;
    for (const auto& run : pass)
      for (const ToolPosition& p : run) {
        const double t = d.dot(p.footprint);
        lo = std::min(lo, t), hi = std::max(hi, t);
        for (const auto& c : {p.p1, p.p2})
          if (c) contact_lo = std::min(contact_lo, d.dot(c->head<2>())), contact_hi = std::max(contact_hi, d.dot(c->head<2>()));
      }
    if (contact_lo <= contact_hi) lo = std::max(lo, contact_lo), hi = std::min(hi, contact_hi);
    return std::pair{lo, hi};
  };
  const auto [lo_a, hi_a] = along_extent(a);
  const auto [lo_b, hi_b] = along_extent(b);
  // The pass ends are left out by the margin, or the middle half of a stretch shorter than four margins.
  const double common_lo = std::max(lo_a, lo_b), common_hi = std::min(hi_a, hi_b);
  const double margin = std::min(options.end_margin_mm, std::max(0.0, common_hi - common_lo) / 4);
  const PartSurface& design = part.clearance_surface() ? *part.clearance_surface() : part;
  const Box3 bounds = design.bounds();
  double t_lo = common_lo + margin, t_hi = common_hi - margin;
  if (options.edge_margin_mm >= 0) {
    // No section beyond the judged box's extent along the passes (exact for passes along x or y).
    const double m = options.edge_margin_mm;
    double box_lo = kInf, box_hi = -kInf;
    for (const double x : {bounds.min.x() + m, bounds.max.x() - m})
      for (const double y : {bounds.min.y() + m, bounds.max.y() - m})
        box_lo = std::min(box_lo, d.dot(Vec2(x, y))), box_hi = std::max(box_hi, d.dot(Vec2(x, y)));
    t_lo = std::max(t_lo, box_lo), t_hi = std::min(t_hi, box_hi);
  }
  RidgeReport report;
  if (!(t_lo <= t_hi)) return report;
  const std::vector<double> sections = t_hi - t_lo < 1e-9 ? std::vector<double>{t_lo}
                                                          : evenly_spaced(t_lo, t_hi, options.section_spacing_mm);
  const auto judged = [&](const Vec2& xy) {
    const double m = options.edge_margin_mm;
    const double e = kEdgeSlackMm;  // a point on the box's edge by rounding is inside
    return m < 0 || (xy.x() >= bounds.min.x() + m - e && xy.x() <= bounds.max.x() - m + e &&
                     xy.y() >= bounds.min.y() + m - e && xy.y() <= bounds.max.y() - m + e);
  };
  // Across each section the passes touch the part at their contacts, not on their footprint lines: the
  // pair judges from pass a's contact nearest the passes before it to pass b's contact nearest a (the
  // stations nearest the section). a's own strip is judged here, with b; b's with the pass after it.
  const bool a_first = offset_a <= offset_b;
  const auto contact_across = [&](const PassSweep& pass, double t, bool farthest) {
    const ToolPosition* nearest = nullptr;
    double best = kInf;
    for (const auto& run : pass)
      for (const ToolPosition& p : run)
        if (const double dist = std::abs(d.dot(p.footprint) - t); dist < best) best = dist, nearest = &p;
    double v = n.dot(nearest->footprint);
    if (nearest->p1) {
      v = n.dot(nearest->p1->head<2>());
      if (nearest->p2) {
        const double q = n.dot(nearest->p2->head<2>());
        v = farthest == a_first ? std::max(v, q) : std::min(v, q);
      }
    }
    return v;
  };

  struct SectionResult {
    double ridge = -kInf;
    Vec2 where{0, 0};
    int uncut = 0;
  };
  // The largest ridge across the section at `t` along the passes.
  const auto section_ridge = [&](double t, std::vector<Sample>& scratch) {
    SectionResult out;
    double from = contact_across(a, t, false), to = contact_across(b, t, options.b_is_last);
    if (options.edge_margin_mm >= 0) {
      // Only the judged box's part of the section (Liang-Barsky), so that its edge is a sample.
      const Vec2 start = from * n + t * d, delta = (to - from) * n;
      const double m = options.edge_margin_mm;
      double u0 = 0, u1 = 1;
      // Keeps p u <= q + kEdgeSlackMm. A side parallel to the section within rounding (passes along y
      // have n = (1, -6e-17)) is decided by q alone: q / p there is rounding over rounding, and it
      // dropped the section on the box's edge.
      const auto clip = [&](double p, double q) {
        q += kEdgeSlackMm;
        if (std::abs(p) <= 1e-12 * std::abs(to - from)) return q >= 0;
        const double r = q / p;
        if (p < 0) u0 = std::max(u0, r);
        else u1 = std::min(u1, r);
        return u0 <= u1;
      };
      if (!clip(-delta.x(), start.x() - (bounds.min.x() + m)) || !clip(delta.x(), bounds.max.x() - m - start.x()) ||
          !clip(-delta.y(), start.y() - (bounds.min.y() + m)) || !clip(delta.y(), bounds.max.y() - m - start.y()))
        return out;
      const double f = from;
      from = f + u0 * (to - f), to = f + u1 * (to - f);
    }
    const double gap = to - from;
    const int samples = std::max(2, static_cast<int>(std::ceil(std::abs(gap) / options.across_spacing_mm)));
    const auto at = [&](double u) -> Vec2 { return (from + u * gap) * n + t * d; };
    struct Point {
      bool valid = false;
      double surface = 0, ea = kInf, eb = kInf;
    };
    const auto evaluate = [&](double u) {
      Point p;
      const Vec2 xy = at(u);
      const std::optional<double> z = design.height_at(xy);
      if (!z) return p;
      p.valid = true, p.surface = *z;
      p.ea = envelope_z(a, cutter, xy, options.sub_steps, scratch);
      for (const PassSweep* e : earlier) p.ea = std::min(p.ea, envelope_z(*e, cutter, xy, options.sub_steps, scratch));
      p.eb = envelope_z(b, cutter, xy, options.sub_steps, scratch);
      return p;
    };
    // The height left at a point (-inf where it is not judged or under neither tool).
    const auto record = [&](const Point& p, double u) {
      if (!p.valid || !judged(at(u))) return -kInf;
      const double env = std::min(p.ea, p.eb);
      // Under neither tool: a gap in a pass (stations off the part or on its edge), which no side step
      // closes: counted, not a ridge.
      if (!std::isfinite(env)) {
        ++out.uncut;
        return -kInf;
      }
      const double h = env - p.surface;
      if (h > out.ridge) out.ridge = h, out.where = at(u);
      return h;
    };
    std::vector<std::pair<double, double>> heights;  // (u, h) of the samples across
    Point previous;
    double previous_u = 0;
    for (int k = 0; k <= samples; ++k) {
      const double u = static_cast<double>(k) / samples;
      const Point p = evaluate(u);
      heights.emplace_back(u, record(p, u));
      const bool both = p.valid && previous.valid && std::isfinite(p.ea) && std::isfinite(p.eb) &&
                        std::isfinite(previous.ea) && std::isfinite(previous.eb);
      if (k > 0 && both && (previous.ea - previous.eb) * (p.ea - p.eb) < 0) {
        // A crest between the samples: bisect where the envelopes cross.
        double u0 = previous_u, u1 = u;
        const double sign0 = previous.ea - previous.eb;
        for (int it = 0; it < kMaxBisectionSteps && (u1 - u0) * std::abs(gap) > kCrestToleranceMm; ++it) {
          const double um = 0.5 * (u0 + u1);
          const Point mid = evaluate(um);
          if (!mid.valid || !std::isfinite(mid.ea) || !std::isfinite(mid.eb)) break;
          ((mid.ea - mid.eb) * sign0 > 0 ? u0 : u1) = um;
          record(mid, um);
        }
      }
      previous = p, previous_u = u;
    }
    // Between the samples the height can peak higher than at any of them, and sharply: under one pass
    // the envelope is the lowest of many poses, with a kink where the lowest changes (measured: 0.0098
    // at the samples, 0.0105 mm 0.2 mm from them, on the saddle). The two highest local maxima are
    // refined, the best of each and the points half as far on either side kept, to kPeakToleranceMm.
    if (options.target_mm > 0 && out.ridge > options.target_mm) return out;  // the section fails already
    std::vector<std::size_t> peaks;
    for (std::size_t k = 0; k < heights.size(); ++k) {
      const double h = heights[k].second;
      if (h == -kInf || (k > 0 && heights[k - 1].second > h) || (k + 1 < heights.size() && heights[k + 1].second >= h))
        continue;
      peaks.push_back(k);
    }
    std::sort(peaks.begin(), peaks.end(), [&](std::size_t i, std::size_t j) { return heights[i].second > heights[j].second; });
    if (peaks.size() > kPeaksRefinedAcross) peaks.resize(kPeaksRefinedAcross);
    const double du = 1.0 / samples;
    for (const std::size_t k : peaks) {
      double best = heights[k].second;
      climb_peak(heights[k].first, du / 2, kPeakToleranceMm / std::abs(gap), 0, 1, [&](double u) {
        const double h = record(evaluate(u), u);
        const bool higher = h > best;
        if (higher) best = h;
        return higher;
      });
    }
    return out;
  };
  const auto make_scratch = [] { return std::make_unique<std::vector<Sample>>(); };
  const int threads = std::max(1, options.threads);
  std::vector<SectionResult> results(sections.size());
  for_each_chunk(sections.size(), threads, {}, make_scratch,
                 [&](std::vector<Sample>& scratch, std::size_t begin, std::size_t end) {
                   for (std::size_t s = begin; s < end; ++s) results[s] = section_ridge(sections[s], scratch);
                 });

  // Between the sections the ridge can peak higher: each local maximum worth it is refined, the best of
  // it and the sections half as far on either side kept, until they are refine_spacing_mm apart.
  double coarse_max = -kInf;
  for (const SectionResult& r : results) coarse_max = std::max(coarse_max, r.ridge);
  std::vector<std::size_t> peaks;
  const bool decided = options.target_mm > 0 && coarse_max > options.target_mm;  // fails already
  const double worth = options.target_mm > 0 ? kRefineFraction * options.target_mm : kRefineFraction * coarse_max;
  if (options.refine_spacing_mm > 0 && sections.size() > 1 && !decided && std::isfinite(coarse_max))
    for (std::size_t s = 0; s < results.size(); ++s) {
      const double r = results[s].ridge;
      if (r < worth || r == -kInf) continue;
      if ((s > 0 && results[s - 1].ridge > r) || (s + 1 < results.size() && results[s + 1].ridge >= r)) continue;
      peaks.push_back(s);
    }
  std::vector<SectionResult> refined(peaks.size());
  const double spacing = sections.size() > 1 ? sections[1] - sections[0] : 0;
  for_each_chunk(peaks.size(), threads, {}, make_scratch,
                 [&](std::vector<Sample>& scratch, std::size_t begin, std::size_t end) {
                   for (std::size_t k = begin; k < end; ++k) {
                     SectionResult best = results[peaks[k]];
                     climb_peak(sections[peaks[k]], spacing / 2, options.refine_spacing_mm * (1 - 1e-9), t_lo, t_hi,
                                [&](double t) {
                                  const SectionResult r = section_ridge(t, scratch);
                                  const bool higher = r.ridge > best.ridge;
                                  if (higher) best = r;
                                  return higher;
                                });
                     refined[k] = best;
                   }
                 });
  report.refined_sections = static_cast<int>(peaks.size());
  double sum = 0;
  int counted = 0;
  for (const SectionResult& r : results) {
    report.uncut_points += r.uncut;
    if (r.ridge == -kInf) continue;
    ++report.sections;
    if (r.ridge > report.max_mm || report.sections == 1) report.max_mm = r.ridge, report.where = r.where;
    if (std::isfinite(r.ridge)) sum += r.ridge, ++counted;
  }
  report.mean_mm = counted > 0 ? sum / counted : 0;
  for (const SectionResult& r : refined)
    if (r.ridge > report.max_mm) report.max_mm = r.ridge, report.where = r.where;
  return report;
}

}  // namespace vcrf
