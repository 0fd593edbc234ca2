// The simulated machined surface (docs/simulation.md). Per call: the cut runs of each pass, poses
// sampled along them (tip and axis interpolated linearly between consecutive cut positions, the axis
// renormalised), an XY bucket grid of the samples' shadow boxes. Per grid point: the design height,
// the entry height of every sampled pose whose shadow covers the point (verify-independent geometry,
// simulate/tool_lower_sheet.h), then a golden-section search in the interpolation parameter around
// every sampled local minimum close to the lowest, so the envelope does not depend on the sampling.
#include "vcrf/simulate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "io/atomic_file.h"
#include "simulate/covered_region.h"
#include "simulate/design_height.h"
#include "simulate/tool_lower_sheet.h"
#include "vcrf/error.h"
#include "iteration_limits.h"

namespace vcrf {
namespace {

using simulate::Pose;

constexpr double kUnitAxisTolerance = 1e-6;
constexpr long long kMaxGridPoints = 50'000'000;
constexpr double kBucketMm = 2.0;         // side of the XY buckets of sampled poses
constexpr int kMaxSubSteps = 64;
/// Sampled local minima this close to the lowest sample are refined: the sampling error of the lowest
/// pose is far below it at any sensible step (its entry height varies by at most the distance moved).
constexpr double kRefineMarginMm = 0.25;
constexpr double kInvPhi = 0.6180339887498949;  // 1 / golden ratio
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

/// Consecutive cut positions of one pass, never across a lift.
struct CutRun {
  int pass = 0;
  std::vector<Vec3> tips, axes;
  [[nodiscard]] double last_parameter() const { return static_cast<double>(tips.size()) - 1; }
  /// Pose at parameter sigma in [0, n - 1]: between cut k and k + 1 at s = sigma - k, tip and axis
  /// linear in s, the axis renormalised.
  [[nodiscard]] Pose pose(double sigma, double ri) const {
    const int last = static_cast<int>(tips.size()) - 1;
    const int k = std::clamp(static_cast<int>(std::floor(sigma)), 0, std::max(0, last - 1));
    const double s = last == 0 ? 0.0 : std::clamp(sigma - k, 0.0, 1.0);
    const Vec3 tip = last == 0 ? tips[0] : ((1 - s) * tips[k] + s * tips[k + 1]).eval();
    Vec3 axis = last == 0 ? axes[0] : ((1 - s) * axes[k] + s * axes[k + 1]).eval();
    axis.normalize();
    const Vec3 c = tip + ri * axis;
    return {c.x(), c.y(), c.z(), axis.x(), axis.y(), axis.z()};
  }
};

std::vector<CutRun> cut_runs(const Toolpath& path) {
  std::vector<CutRun> runs;
  bool open = false;
  for (const ToolPosition& p : path.positions) {
    if (p.kind != PositionKind::Cut) {
      open = false;
      continue;
    }
    if (!p.tip.allFinite() || !p.axis.allFinite() || std::abs(p.axis.norm() - 1) > kUnitAxisTolerance)
      throw InputError("position pass " + std::to_string(p.pass) + " index " + std::to_string(p.index) +
                       ": tip and axis must be finite and the axis unit");
    if (!open || runs.back().pass != p.pass) runs.push_back(CutRun{p.pass, {}, {}});
    runs.back().tips.push_back(p.tip);
    runs.back().axes.push_back(p.axis);
    open = true;
  }
  for (const CutRun& run : runs)
    for (std::size_t k = 1; k < run.axes.size(); ++k)
      if (run.axes[k].dot(run.axes[k - 1]) <= -1 + 1e-12)
        throw InputError("pass " + std::to_string(run.pass) + ": consecutive axes are opposite, cannot interpolate");
  return runs;
}

struct SampledPose {
  Pose pose;
  double lowest = 0;  // lowest z of the whole solid
  int run = 0;
  double sigma = 0;
};

/// Sampled poses bucketed by their XY shadow boxes on the map's extent, each bucket sorted by the
/// poses' lowest z so that a point stops looking once the rest cannot be lower.
class PoseBuckets {
 public:
  PoseBuckets(std::vector<SampledPose> samples, const Cutter& cutter, const Box3& extent)
      : samples_(std::move(samples)), x0_(extent.min.x()), y0_(extent.min.y()) {
    nx_ = std::max(1, static_cast<int>(std::ceil((extent.max.x() - x0_) / kBucketMm)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((extent.max.y() - y0_) / kBucketMm)) + 1);
    buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (int k = 0; k < static_cast<int>(samples_.size()); ++k) {
      const Pose& p = samples_[k].pose;
      const simulate::ShadowBox box = simulate::shadow_box(cutter, p);
      const int i0 = cell(p.cx - box.half_x, x0_, nx_), i1 = cell(p.cx + box.half_x, x0_, nx_);
      const int j0 = cell(p.cy - box.half_y, y0_, ny_), j1 = cell(p.cy + box.half_y, y0_, ny_);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) buckets_[static_cast<std::size_t>(j) * nx_ + i].push_back(k);
    }
    for (auto& b : buckets_)
      std::sort(b.begin(), b.end(), [&](int a, int c) { return samples_[a].lowest < samples_[c].lowest; });
  }
  [[nodiscard]] const std::vector<int>& at(double x, double y) const {
    return buckets_[static_cast<std::size_t>(cell(y, y0_, ny_)) * nx_ + cell(x, x0_, nx_)];
  }
  [[nodiscard]] const SampledPose& sample(int k) const { return samples_[k]; }

 private:
  [[nodiscard]] static int cell(double v, double lo, int count) {
    return std::clamp(static_cast<int>(std::floor((v - lo) / kBucketMm)), 0, count - 1);
  }
  std::vector<SampledPose> samples_;
  double x0_, y0_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> buckets_;
};

/// The envelope at one vertical line: lowest entry height and the run giving it.
struct Envelope {
  double z = simulate::kMiss;
  int run = -1;
};

class EnvelopeFinder {
 public:
  EnvelopeFinder(const std::vector<CutRun>& runs, const PoseBuckets& buckets, const Cutter& cutter,
                 const SimulateOptions& options)
      : runs_(runs), buckets_(buckets), cutter_(cutter), step_(1.0 / options.sub_steps),
        tolerance_(options.parameter_tolerance) {}

  Envelope at(double x, double y) {
    evaluated_.clear();
    double best = simulate::kMiss;
    for (int k : buckets_.at(x, y)) {
      const SampledPose& s = buckets_.sample(k);
      if (s.lowest >= best + kRefineMarginMm) break;
      const double z = simulate::entry_z(cutter_, s.pose, x, y);
      evaluated_.push_back({s.run, s.sigma, z});
      best = std::min(best, z);
    }
    Envelope env;
    if (!std::isfinite(best)) return env;
    // Sampled local minima in each run, in parameter order (samples not evaluated count as higher).
    std::sort(evaluated_.begin(), evaluated_.end(),
              [](const Eval& a, const Eval& b) { return a.run != b.run ? a.run < b.run : a.sigma < b.sigma; });
    for (std::size_t i = 0; i < evaluated_.size(); ++i) {
      const Eval& e = evaluated_[i];
      if (!(e.z <= best + kRefineMarginMm)) continue;
      const bool prev_lower = i > 0 && evaluated_[i - 1].run == e.run &&
                              std::abs(evaluated_[i - 1].sigma - (e.sigma - step_)) < 1e-9 && evaluated_[i - 1].z < e.z;
      const bool next_lower = i + 1 < evaluated_.size() && evaluated_[i + 1].run == e.run &&
                              std::abs(evaluated_[i + 1].sigma - (e.sigma + step_)) < 1e-9 && evaluated_[i + 1].z <= e.z;
      if (prev_lower || next_lower) continue;
      const double z = refine(x, y, runs_[e.run], e.sigma, e.z);
      if (z < env.z) env = {z, e.run};
    }
    return env;
  }

 private:
  struct Eval {
    int run;
    double sigma, z;
  };

  double entry(double x, double y, const CutRun& run, double sigma) const {
    return simulate::entry_z(cutter_, run.pose(sigma, cutter_.ri), x, y);
  }

  /// Golden-section search for the lowest entry height on [sigma - step, sigma + step].
  double refine(double x, double y, const CutRun& run, double sigma, double z_sigma) const {
    double a = std::max(0.0, sigma - step_), b = std::min(run.last_parameter(), sigma + step_);
    if (b <= a) return z_sigma;
    double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
    double fc = entry(x, y, run, c), fd = entry(x, y, run, d);
    double best = std::min({z_sigma, fc, fd});
    for (int it = 0; it < kMaxGoldenSectionSteps && b - a > tolerance_; ++it) {
      if (fc < fd) {
        b = d, d = c, fd = fc;
        c = b - kInvPhi * (b - a);
        fc = entry(x, y, run, c);
        best = std::min(best, fc);
      } else {
        a = c, c = d, fc = fd;
        d = a + kInvPhi * (b - a);
        fd = entry(x, y, run, d);
        best = std::min(best, fd);
      }
    }
    return best;
  }

  const std::vector<CutRun>& runs_;
  const PoseBuckets& buckets_;
  const Cutter& cutter_;
  double step_, tolerance_;
  std::vector<Eval> evaluated_;
};


HeightMap empty_map(const Box3& bounds, double step) {
  HeightMap map;
  map.step = step;
  const long long i0 = static_cast<long long>(std::ceil(bounds.min.x() / step - 1e-9));
  const long long i1 = static_cast<long long>(std::floor(bounds.max.x() / step + 1e-9));
  const long long j0 = static_cast<long long>(std::ceil(bounds.min.y() / step - 1e-9));
  const long long j1 = static_cast<long long>(std::floor(bounds.max.y() / step + 1e-9));
  const long long nx = std::max(0LL, i1 - i0 + 1), ny = std::max(0LL, j1 - j0 + 1);
  if (nx * ny > kMaxGridPoints)
    throw InputError("simulation grid of " + std::to_string(step) + " mm needs " + std::to_string(nx * ny) +
                     " points (limit " + std::to_string(kMaxGridPoints) + "); use a larger --grid");
  map.x0 = static_cast<double>(i0) * step, map.y0 = static_cast<double>(j0) * step;
  map.nx = static_cast<int>(nx), map.ny = static_cast<int>(ny);
  const std::size_t n = static_cast<std::size_t>(nx * ny);
  map.surface_z.assign(n, kNone);
  map.envelope_z.assign(n, kNone);
  map.pass.assign(n, -1);
  map.covered.assign(n, 0);
  return map;
}

SimulationReport run_simulation(const Toolpath& path, simulate::DesignHeight& design, const Cutter& cutter,
                                const SimulateOptions& options, const SimulateProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  cutter.validate();
  options.validate();
  const std::vector<CutRun> runs = cut_runs(path);
  SimulationReport report;
  report.map = empty_map(design.bounds(), options.grid_mm);
  HeightMap& map = report.map;

  std::vector<SampledPose> samples;
  std::vector<int> pass_numbers;
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    const CutRun& run = runs[r];
    pass_numbers.push_back(run.pass);
    report.segments += static_cast<int>(run.tips.size()) - 1;
    const int count = static_cast<int>(run.tips.size() - 1) * options.sub_steps + 1;
    for (int k = 0; k < count; ++k) {
      const double sigma = static_cast<double>(k) / options.sub_steps;
      const Pose pose = run.pose(sigma, cutter.ri);
      samples.push_back({pose, simulate::lowest_z(cutter, pose), r, sigma});
    }
  }
  std::sort(pass_numbers.begin(), pass_numbers.end());
  report.passes = static_cast<int>(std::unique(pass_numbers.begin(), pass_numbers.end()) - pass_numbers.begin());
  report.poses_sampled = static_cast<int>(samples.size());
  Box3 extent = design.bounds();
  const PoseBuckets buckets(std::move(samples), cutter, extent);
  const simulate::CoveredRegion region(path);
  EnvelopeFinder finder(runs, buckets, cutter, options);

  report.edge_margin_mm = options.edge_margin_mm < 0 ? cutter.ro + cutter.ri : options.edge_margin_mm;
  const double m = report.edge_margin_mm;
  auto interior = [&](double x, double y) {
    return x >= extent.min.x() + m && x <= extent.max.x() - m && y >= extent.min.y() + m && y <= extent.max.y() - m;
  };
  report.grid_points = map.nx * map.ny;
  for (int j = 0; j < map.ny; ++j) {
    for (int i = 0; i < map.nx; ++i) {
      const std::size_t k = map.at(i, j);
      const double x = map.x(i), y = map.y(j);
      map.surface_z[k] = design.height(x, y);
      if (std::isnan(map.surface_z[k])) continue;
      ++report.surface_points;
      map.covered[k] = region.contains(x, y) ? 1 : 0;
      report.covered_points += map.covered[k];
      const Envelope env = runs.empty() ? Envelope{} : finder.at(x, y);
      if (!std::isfinite(env.z)) continue;
      ++report.swept_points;
      map.envelope_z[k] = env.z;
      map.pass[k] = runs[env.run].pass;
      const double h = map.height(k);
      if (-h > report.gouge.mm) report.gouge = {-h, Vec2(x, y), map.pass[k]};
      if (map.covered[k] && h > report.scallop.mm) report.scallop = {h, Vec2(x, y), map.pass[k]};
      if (!interior(x, y)) continue;
      if (-h > report.interior_gouge.mm) report.interior_gouge = {-h, Vec2(x, y), map.pass[k]};
      if (map.covered[k] && h > report.interior_scallop.mm) report.interior_scallop = {h, Vec2(x, y), map.pass[k]};
    }
    if (progress) progress(static_cast<std::size_t>(j + 1), static_cast<std::size_t>(map.ny));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

std::string number(double v, const char* format = "%.12g") {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string where(const MapExtreme& e) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "at x %.3f y %.3f (pass %d)", e.xy.x(), e.xy.y(), e.pass);
  return buf;
}

std::string describe_scallop(const MapExtreme& e) {
  if (!e.found()) return "none (no grid point of the machined region is under the tool)";
  return number(e.mm, "%.6f") + " mm " + where(e);
}

std::string describe_gouge(const MapExtreme& e) {
  if (!e.found()) return "none (no grid point is under the tool)";
  if (e.mm > 0) return number(e.mm, "%.6f") + " mm " + where(e);
  return "none: the swept tool stays at least " + number(-e.mm, "%.3g") + " mm above the surface";
}

}  // namespace

SimulationReport simulate_machining(const Toolpath& path, const Part& part, const Cutter& cutter,
                                    const SimulateOptions& options, const SimulateProgress& progress) {
  if (const TriangleMesh* mesh = part.mesh()) {
    simulate::MeshHeight design(*mesh);
    return run_simulation(path, design, cutter, options, progress);
  }
  simulate::FacesHeight design(part);
  return run_simulation(path, design, cutter, options, progress);
}

SimulationReport simulate_machining(const Toolpath& path, const BezierPatch& patch, const Cutter& cutter,
                                    const SimulateOptions& options, const SimulateProgress& progress) {
  // A part holding the patch without owning it, for this call.
  const Part part =
      Part::of_faces("patch", {PartFace{std::shared_ptr<const Face>(&patch, [](const Face*) {}), {}, "patch"}});
  return simulate_machining(path, part, cutter, options, progress);
}

SimulationReport simulate_machining(const Toolpath& path, const TriangleMesh& mesh, const Cutter& cutter,
                                    const SimulateOptions& options, const SimulateProgress& progress) {
  simulate::MeshHeight design(mesh);
  return run_simulation(path, design, cutter, options, progress);
}

std::string format_simulation_report(const SimulationReport& r, const SimulateOptions& options) {
  std::ostringstream out;
  out << "simulated surface: grid " << number(options.grid_mm, "%g") << " mm, " << r.map.nx << " x " << r.map.ny
      << " points (" << r.surface_points << " on the surface, " << r.swept_points << " under the tool, "
      << r.covered_points << " in the machined region)\n";
  out << "  sweep: " << r.passes << " passes, " << r.segments << " steps between cut positions, "
      << options.sub_steps << " sub-steps each, refined to " << number(options.parameter_tolerance, "%g")
      << " of a step\n";
  out << "  largest scallop  " << describe_scallop(r.scallop) << "\n";
  out << "  largest gouge    " << describe_gouge(r.gouge) << "\n";
  out << "  at least " << number(r.edge_margin_mm, "%g") << " mm inside the part's XY bounds:\n";
  out << "  largest scallop  " << describe_scallop(r.interior_scallop) << "\n";
  out << "  largest gouge    " << describe_gouge(r.interior_gouge) << "\n";
  out << "  time             " << number(r.seconds, "%.2f") << " s\n";
  return out.str();
}

std::string height_map_to_csv(const HeightMap& map) {
  std::string csv = "x,y,surface_z,envelope_z,height,covered,pass\n";
  for (int j = 0; j < map.ny; ++j)
    for (int i = 0; i < map.nx; ++i) {
      const std::size_t k = map.at(i, j);
      if (std::isnan(map.surface_z[k])) continue;
      csv += number(map.x(i)) + "," + number(map.y(j)) + "," + number(map.surface_z[k]) + "," +
             number(map.envelope_z[k]) + "," + number(map.height(k)) + "," + (map.covered[k] ? "1" : "0") + "," +
             std::to_string(map.pass[k]) + "\n";
    }
  return csv;
}

void write_height_map_csv(const HeightMap& map, const std::filesystem::path& file) {
  write_file_atomically(file, height_map_to_csv(map));
}

void SimulateOptions::validate() const {
  const SimulateOptions& o = *this;
  if (!(o.grid_mm > 0) || !std::isfinite(o.grid_mm))
    throw InputError("simulation grid must be a positive number of mm, got " + std::to_string(o.grid_mm));
  if (o.sub_steps < 1 || o.sub_steps > kMaxSubSteps)
    throw InputError("simulation sub-steps must be 1 to " + std::to_string(kMaxSubSteps) + ", got " +
                     std::to_string(o.sub_steps));
  if (!(o.parameter_tolerance > 0) || !(o.parameter_tolerance < 1))
    throw InputError("simulation parameter tolerance must lie in (0, 1)");
}

}  // namespace vcrf
