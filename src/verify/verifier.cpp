// The gouge verifier. Per call: one dense (u, v) sample grid of the whole patch, bucketed on x, y. Per
// cut position: the samples within reach of the tool give the depth of the surface inside the cutter
// (verify/penetration.h); the deepest few, far enough apart, are refined by a pattern search on the
// patch. The given contacts p1, p2 are measured against the surface (closest point by the same search)
// and against the tool surface. Nothing here uses the planner's rays or sample sets.
#include "vcrf/verifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "verify/motion.h"
#include "verify/penetration.h"
#include "verify/report_building.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRefinedMaxima = 4;               // deepest samples refined per position
constexpr int kMaximaSeparation = 2;            // in grid steps: refined samples lie further apart than this
constexpr double kDepthParamStep = 1e-9;        // final pattern-search step in (u, v), depth refinement
constexpr double kContactParamStep = 1e-12;     // same for the closest point to a contact
constexpr int kMaxSearchEvaluations = 20000;    // safety stop of one pattern search
constexpr long long kMaxSamples = 40'000'000;   // refuse sample grids larger than this
constexpr int kMaxBucketsPerSide = 2048;
constexpr int kListedFailures = 8;              // failing positions listed by the report
// The motion's poses, many more than the positions: fewer, shorter searches (a step of 1e-7 in (u, v)
// is far below a micrometre on any sensible patch; depth is flat at a maximum).
constexpr int kMotionRefinedMaxima = 2;
constexpr double kMotionParamStep = 1e-7;
constexpr double kShellSlackMm = 0.5;           // motion: samples re-sorted when the cutter moved this far

// ---------------------------------------------------------------------------------------------- input

// ------------------------------------------------------------------------------- patch evaluation

/// Bernstein basis B_0^n(t) .. B_n^n(t) into b[0..n], by de Casteljau's recurrence run in place from
/// the top: B_i^k = (1 - t) B_i^{k-1} + t B_{i-1}^{k-1}.
void bernstein_into(int n, double t, double* b) {
  b[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    b[k] = t * b[k - 1];
    for (int i = k - 1; i >= 1; --i) b[i] = (1 - t) * b[i] + t * b[i - 1];
    b[0] *= (1 - t);
  }
}

/// S(u, v) = sum_i B_i^m(u) sum_j B_j^n(v) P_ij without allocating: the basis goes into scratch
/// buffers owned by the evaluator (one evaluator per verify call, not shared between threads).
class PatchEvaluator {
 public:
  explicit PatchEvaluator(const BezierPatch& patch)
      : rows_(patch.degree_u() + 1), cols_(patch.degree_v() + 1), bu_(rows_), bv_(cols_) {
    net_.reserve(static_cast<size_t>(rows_) * cols_);
    for (int i = 0; i < rows_; ++i)
      for (int j = 0; j < cols_; ++j) net_.push_back(patch.control_point(i, j));
  }

  Vec3 point(double u, double v) {
    bernstein_into(rows_ - 1, u, bu_.data());
    bernstein_into(cols_ - 1, v, bv_.data());
    Vec3 s = Vec3::Zero();
    for (int i = 0; i < rows_; ++i) {
      Vec3 row = Vec3::Zero();
      for (int j = 0; j < cols_; ++j) row += bv_[j] * net_[i * cols_ + j];
      s += bu_[i] * row;
    }
    return s;
  }

 private:
  int rows_, cols_;
  std::vector<Vec3> net_;
  std::vector<double> bu_, bv_;
};

// --------------------------------------------------------------------------------------- sampling

/// Bound of |dS/du| over the patch: dS/du is a Bézier patch with net m (P_{i+1,j} - P_ij), so by the
/// convex hull property |S_u| <= m max |P_{i+1,j} - P_ij|. `along_u` false gives the v bound.
double derivative_bound(const BezierPatch& patch, bool along_u) {
  const int m = along_u ? patch.degree_u() : patch.degree_v();
  double largest = 0;
  for (int i = 0; i + (along_u ? 1 : 0) <= patch.degree_u(); ++i)
    for (int j = 0; j + (along_u ? 0 : 1) <= patch.degree_v(); ++j) {
      const Vec3& next = along_u ? patch.control_point(i + 1, j) : patch.control_point(i, j + 1);
      largest = std::max(largest, (next - patch.control_point(i, j)).norm());
    }
  return m * largest;
}

/// Grid steps along one parameter so that neighbouring samples are at most `spacing` apart.
int grid_steps(double derivative_bound_mm, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(derivative_bound_mm / spacing)));
}

struct Sample {
  Vec3 p;
  int a, b;  // grid indices: u = a / steps_u, v = b / steps_v
};

/// Patch samples on a regular (u, v) grid, stored bucket by bucket on a regular x, y grid so that the
/// samples near a vertical line are found by visiting a few buckets.
class SampleGrid {
 public:
  SampleGrid(const BezierPatch& patch, double spacing, double bucket_size) {
    steps_u_ = grid_steps(derivative_bound(patch, true), spacing);
    steps_v_ = grid_steps(derivative_bound(patch, false), spacing);
    const long long count = static_cast<long long>(steps_u_ + 1) * (steps_v_ + 1);
    if (count > kMaxSamples)
      throw InputError("verify sample spacing " + std::to_string(spacing) + " mm needs " + std::to_string(count) +
                       " samples on this patch (limit " + std::to_string(kMaxSamples) + "); use a larger spacing");
    std::vector<Sample> grid = evaluate_grid(patch);
    bucket(std::move(grid), bucket_size);
  }

  [[nodiscard]] int steps_u() const { return steps_u_; }
  [[nodiscard]] int steps_v() const { return steps_v_; }
  [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
  [[nodiscard]] Vec2 parameter(const Sample& s) const {
    return Vec2(static_cast<double>(s.a) / steps_u_, static_cast<double>(s.b) / steps_v_);
  }
  [[nodiscard]] Vec2 parameter_step() const { return Vec2(1.0 / steps_u_, 1.0 / steps_v_); }
  [[nodiscard]] double highest_sample_z() const { return highest_sample_z_; }

  /// Calls visit(sample) for every sample whose horizontal distance to `xy` is at most `radius`.
  template <class Visit>
  void for_each_within(const Vec2& xy, double radius, Visit&& visit) const {
    const int x0 = bucket_column(xy.x() - radius), x1 = bucket_column(xy.x() + radius);
    const int y0 = bucket_row(xy.y() - radius), y1 = bucket_row(xy.y() + radius);
    const double r2 = radius * radius;
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const int cell = cy * columns_ + cx;
        for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
          const Sample& s = samples_[k];
          const double dx = s.p.x() - xy.x(), dy = s.p.y() - xy.y();
          if (dx * dx + dy * dy <= r2) visit(s);
        }
      }
  }

 private:
  /// S at every grid parameter, row by row: for fixed u the patch is a Bézier curve in v with control
  /// points Q_j = sum_i B_i^m(u) P_ij, evaluated with a basis table in v computed once.
  std::vector<Sample> evaluate_grid(const BezierPatch& patch) const {
    const int rows = patch.degree_u() + 1, cols = patch.degree_v() + 1;
    std::vector<double> basis_v(static_cast<size_t>(steps_v_ + 1) * cols);
    for (int b = 0; b <= steps_v_; ++b)
      bernstein_into(cols - 1, static_cast<double>(b) / steps_v_, &basis_v[static_cast<size_t>(b) * cols]);
    std::vector<double> basis_u(rows);
    std::vector<Vec3> curve(cols);
    std::vector<Sample> out;
    out.reserve(static_cast<size_t>(steps_u_ + 1) * (steps_v_ + 1));
    for (int a = 0; a <= steps_u_; ++a) {
      bernstein_into(rows - 1, static_cast<double>(a) / steps_u_, basis_u.data());
      for (int j = 0; j < cols; ++j) {
        curve[j] = Vec3::Zero();
        for (int i = 0; i < rows; ++i) curve[j] += basis_u[i] * patch.control_point(i, j);
      }
      for (int b = 0; b <= steps_v_; ++b) {
        const double* bv = &basis_v[static_cast<size_t>(b) * cols];
        Vec3 p = Vec3::Zero();
        for (int j = 0; j < cols; ++j) p += bv[j] * curve[j];
        out.push_back(Sample{p, a, b});
      }
    }
    return out;
  }

  /// Counting sort of the samples by bucket; start_[c] .. start_[c + 1] are bucket c's samples.
  void bucket(std::vector<Sample> grid, double bucket_size) {
    Box3 box;
    for (const Sample& s : grid) box.extend(s.p);
    highest_sample_z_ = box.max.z();
    origin_ = Vec2(box.min.x(), box.min.y());
    const double width = box.max.x() - box.min.x(), depth = box.max.y() - box.min.y();
    size_ = std::max({bucket_size, width / kMaxBucketsPerSide, depth / kMaxBucketsPerSide, 1e-9});
    columns_ = std::max(1, static_cast<int>(std::ceil(width / size_)));
    rows_ = std::max(1, static_cast<int>(std::ceil(depth / size_)));
    std::vector<int> cell_of(grid.size());
    start_.assign(static_cast<size_t>(columns_) * rows_ + 1, 0);
    for (size_t k = 0; k < grid.size(); ++k) {
      cell_of[k] = bucket_row(grid[k].p.y()) * columns_ + bucket_column(grid[k].p.x());
      ++start_[cell_of[k] + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    samples_.resize(grid.size());
    for (size_t k = 0; k < grid.size(); ++k) samples_[fill[cell_of[k]]++] = grid[k];
  }

  [[nodiscard]] int bucket_column(double x) const { return clamp_index((x - origin_.x()) / size_, columns_); }
  [[nodiscard]] int bucket_row(double y) const { return clamp_index((y - origin_.y()) / size_, rows_); }
  static int clamp_index(double f, int n) {
    if (!(f > 0)) return 0;
    if (f >= n) return n - 1;
    return static_cast<int>(f);
  }

  int steps_u_ = 1, steps_v_ = 1;
  double highest_sample_z_ = 0;
  Vec2 origin_{0, 0};
  double size_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<int> start_;
  std::vector<Sample> samples_;
};

// --------------------------------------------------------------------------------- local search

struct SearchResult {
  Vec2 uv;
  double value;
};

/// Compass search maximising f on [0, 1]^2: poll the 8 neighbours (+-hu, 0), (0, +-hv), (+-hu, +-hv),
/// clamped to the square; move to the best one that improves f, else halve (hu, hv). Stops when the
/// larger step is below `final_step` (or after kMaxSearchEvaluations evaluations). For a C^1 function the
/// 8 directions positively span the plane, so the search ends at a local maximum to within the step.
template <class F>
SearchResult maximise_on_unit_square(F&& f, Vec2 start, Vec2 step, double final_step) {
  static constexpr std::array<std::array<int, 2>, 8> kDirections{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  SearchResult best{start.cwiseMax(0.0).cwiseMin(1.0), 0};
  best.value = f(best.uv);
  int evaluations = 1;
  while (step.maxCoeff() >= final_step && evaluations < kMaxSearchEvaluations) {
    SearchResult poll_best = best;
    for (const auto& d : kDirections) {
      const Vec2 uv = (best.uv + Vec2(d[0] * step.x(), d[1] * step.y())).cwiseMax(0.0).cwiseMin(1.0);
      if (uv == best.uv) continue;  // clamped back onto the current point
      const double value = f(uv);
      ++evaluations;
      if (value > poll_best.value) poll_best = SearchResult{uv, value};
    }
    if (poll_best.value > best.value)
      best = poll_best;
    else
      step *= 0.5;
  }
  return best;
}

// ------------------------------------------------------------------------------ one position

struct DepthAtSample {
  double depth;
  int sample;  // index into SampleGrid::samples()
};

struct SearchStarts {
  std::array<int, kRefinedMaxima> sample{};  // indices into SampleGrid::samples()
  int count = 0;
};

/// Up to kRefinedMaxima samples, deepest first, each more than kMaximaSeparation grid steps (in u or
/// v) from those already chosen.
SearchStarts separated_deepest(const std::vector<DepthAtSample>& depths, const std::vector<Sample>& samples,
                               int at_most = kRefinedMaxima) {
  SearchStarts chosen;
  auto near_chosen = [&](const Sample& s) {
    for (int c = 0; c < chosen.count; ++c) {
      const Sample& o = samples[chosen.sample[c]];
      if (std::abs(o.a - s.a) <= kMaximaSeparation && std::abs(o.b - s.b) <= kMaximaSeparation) return true;
    }
    return false;
  };
  while (chosen.count < at_most) {
    const DepthAtSample* best = nullptr;
    for (const DepthAtSample& d : depths)
      if ((best == nullptr || d.depth > best->depth) && !near_chosen(samples[d.sample])) best = &d;
    if (best == nullptr) break;
    chosen.sample[chosen.count++] = best->sample;
  }
  return chosen;
}

/// Checks cut positions against one patch and cutter; owns the per-call buffers.
class PositionVerifier {
 public:
  PositionVerifier(const BezierPatch& patch, const Cutter& cutter, const VerifyOptions& options)
      : cutter_(cutter),
        options_(options),
        grid_(patch, options.sample_spacing_mm, verify::cutter_reach(cutter) / 2),
        evaluator_(patch) {
    depths_.reserve(4096);
  }

  [[nodiscard]] const SampleGrid& grid() const { return grid_; }

  PositionCheck check(const ToolPosition& pos, int position) {
    PositionCheck out;
    out.position = position;
    out.pass = pos.pass;
    out.index = pos.index;
    const Vec3 centre = pos.tip + cutter_.ri * pos.axis;
    const verify::PoseDepth deepest = find_deepest_point(centre, pos.axis);
    out.max_penetration_mm = deepest.depth;
    out.worst_point = deepest.point;
    if (pos.p1) measure_contact(*pos.p1, centre, pos.axis, out.p1_surface_mm, out.p1_tool_mm);
    if (pos.p2) measure_contact(*pos.p2, centre, pos.axis, out.p2_surface_mm, out.p2_tool_mm);
    verify::settle_verdict(pos, options_, out);
    return out;
  }

  /// The deepest surface point inside the cutter at a pose of the motion: the same search as for a
  /// position, over the samples that can matter (MotionShell).
  verify::PoseDepth depth_of_pose(const Vec3& tip, const Vec3& axis) {
    const Vec3 centre = tip + cutter_.ri * axis;
    const double reach = verify::cutter_reach(cutter_);
    const std::vector<Sample>& samples = grid_.samples();
    double moved = shell_.movement_from_base(tip, axis, verify::core_radius(cutter_));
    if (!(moved <= kShellSlackMm)) {
      rebuild_shell(tip, axis, centre);
      moved = 0;
    }
    // A sample's depth grew by at most `moved` since the shell was built; those that cannot come within
    // the sample spacing of the deepest so far are not measured (nor could they start a search that
    // ends deeper: every surface point lies within the spacing of a sample, depth is 1-Lipschitz).
    depths_.clear();
    double deepest = -kInf;
    const double margin = options_.sample_spacing_mm;
    for (const DepthAtSample& old : shell_.samples) {
      if (old.depth + moved < deepest - margin) break;
      const Sample& sm = samples[old.sample];
      const double dx = sm.p.x() - centre.x(), dy = sm.p.y() - centre.y();
      if (dx * dx + dy * dy > reach * reach) continue;
      const double depth = verify::penetration_depth(cutter_, centre, axis, sm.p);
      deepest = std::max(deepest, depth);
      depths_.push_back(DepthAtSample{depth, old.sample});
    }
    return refine_deepest(centre, axis, kMotionRefinedMaxima, kMotionParamStep);
  }

 private:
  /// The samples within reach + kShellSlackMm of a base pose that could become the deepest or start a
  /// search while no cutter point moves more than kShellSlackMm from it, deepest first. A pose that
  /// moved by m: depths change by at most m, and the deepest by at least -m, so a sample more than
  /// 2 slack + spacing below the base's deepest can never count.
  struct MotionShell {
    bool valid = false;
    Vec3 tip{0, 0, 0}, axis{0, 0, 1};
    std::vector<DepthAtSample> samples;
    [[nodiscard]] double movement_from_base(const Vec3& t, const Vec3& a, double core_radius) const {
      if (!valid) return kInf;
      return (t - tip).norm() + core_radius * std::atan2(axis.cross(a).norm(), axis.dot(a));
    }
  };

  void rebuild_shell(const Vec3& tip, const Vec3& axis, const Vec3& centre) {
    shell_.valid = true;
    shell_.tip = tip;
    shell_.axis = axis;
    shell_.samples.clear();
    const std::vector<Sample>& samples = grid_.samples();
    double deepest = -kInf;
    grid_.for_each_within(Vec2(centre.x(), centre.y()), verify::cutter_reach(cutter_) + kShellSlackMm,
                          [&](const Sample& s) {
                            const double depth = verify::penetration_depth(cutter_, centre, axis, s.p);
                            deepest = std::max(deepest, depth);
                            shell_.samples.push_back(DepthAtSample{depth, static_cast<int>(&s - samples.data())});
                          });
    const double keep = deepest - 2 * kShellSlackMm - options_.sample_spacing_mm;
    std::erase_if(shell_.samples, [&](const DepthAtSample& d) { return d.depth < keep; });
    std::sort(shell_.samples.begin(), shell_.samples.end(),
              [](const DepthAtSample& a, const DepthAtSample& b) { return a.depth > b.depth; });
  }

  /// Depth of the samples within reach (every point of the cutter lies within Ro + Ri of C, so within
  /// that horizontal distance), then a pattern search from the deepest few.
  verify::PoseDepth find_deepest_point(const Vec3& centre, const Vec3& axis) {
    depths_.clear();
    const std::vector<Sample>& samples = grid_.samples();
    grid_.for_each_within(Vec2(centre.x(), centre.y()), verify::cutter_reach(cutter_), [&](const Sample& s) {
      depths_.push_back(DepthAtSample{verify::penetration_depth(cutter_, centre, axis, s.p),
                                      static_cast<int>(&s - samples.data())});
    });
    return refine_deepest(centre, axis, kRefinedMaxima, kDepthParamStep);
  }

  /// A pattern search on the patch to `final_step` from the deepest few (`starts`) samples of depths_.
  verify::PoseDepth refine_deepest(const Vec3& centre, const Vec3& axis, int starts_at_most, double final_step) {
    verify::PoseDepth out;
    const std::vector<Sample>& samples = grid_.samples();
    if (depths_.empty()) return out;  // no surface in reach: the depth stays -infinity
    auto depth_at = [&](const Vec2& uv) {
      return verify::penetration_depth(cutter_, centre, axis, evaluator_.point(uv.x(), uv.y()));
    };
    const SearchStarts starts = separated_deepest(depths_, samples, starts_at_most);
    for (int c = 0; c < starts.count; ++c) {
      const Vec2 start = grid_.parameter(samples[starts.sample[c]]);
      const SearchResult r = maximise_on_unit_square(depth_at, start, grid_.parameter_step(), final_step);
      if (r.value > out.depth) out = verify::PoseDepth{r.value, evaluator_.point(r.uv.x(), r.uv.y())};
    }
    return out;
  }

  void measure_contact(const Vec3& p, const Vec3& centre, const Vec3& axis, double& to_surface, double& to_tool) {
    to_surface = distance_to_surface(p);
    to_tool = verify::distance_to_tool_surface(cutter_, centre, axis, p);
  }

  /// min |S(u, v) - p|: pattern search on -|S - p|^2 from the nearest sample (looked for within reach
  /// horizontally, else among all samples).
  double distance_to_surface(const Vec3& p) {
    const Sample* nearest = nullptr;
    double nearest_d2 = kInf;
    auto consider = [&](const Sample& s) {
      const double d2 = (s.p - p).squaredNorm();
      if (d2 < nearest_d2) {
        nearest_d2 = d2;
        nearest = &s;
      }
    };
    grid_.for_each_within(Vec2(p.x(), p.y()), verify::cutter_reach(cutter_), consider);
    if (nearest == nullptr)
      for (const Sample& s : grid_.samples()) consider(s);
    auto closeness = [&](const Vec2& uv) { return -(evaluator_.point(uv.x(), uv.y()) - p).squaredNorm(); };
    const SearchResult r =
        maximise_on_unit_square(closeness, grid_.parameter(*nearest), grid_.parameter_step(), kContactParamStep);
    return std::sqrt(-r.value);
  }

  const Cutter& cutter_;
  const VerifyOptions& options_;
  SampleGrid grid_;
  PatchEvaluator evaluator_;
  std::vector<DepthAtSample> depths_;  // reused for every position
  MotionShell shell_;                  // for the poses of the motion
};

/// No point of the patch is higher than this: it lies in the convex hull of its control net, and every
/// point is within the sample spacing of a sample (half a grid cell in u and in v from one, each
/// worth at most half the spacing: the grid steps are bounded through the net, SampleGrid).
double part_top_z(const BezierPatch& patch, const SampleGrid& grid, double spacing) {
  double net_top = -kInf;
  for (int i = 0; i <= patch.degree_u(); ++i)
    for (int j = 0; j <= patch.degree_v(); ++j) net_top = std::max(net_top, patch.control_point(i, j).z());
  return std::min(net_top, grid.highest_sample_z() + spacing);
}

// ----------------------------------------------------------------------------------- the report

const PositionCheck* find_check(const VerifyReport& report, int position) {
  for (const PositionCheck& c : report.checks)
    if (c.position == position) return &c;
  return nullptr;
}

std::string name_position(const VerifyReport& report, int position) {
  const PositionCheck* c = find_check(report, position);
  if (c == nullptr) return "none";
  return "position " + std::to_string(position) + " (pass " + std::to_string(c->pass) + ", index " +
         std::to_string(c->index) + ")";
}

std::string mm(double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, std::abs(x) < 1e-3 && x != 0 ? "%.3g mm" : "%.6f mm", x);
  return buf;
}

std::string contact_errors_of(const PositionCheck& c) {
  std::string s;
  if (c.has_p1) s += "p1 to surface " + mm(c.p1_surface_mm) + ", to tool " + mm(c.p1_tool_mm);
  if (c.has_p1 && c.has_p2) s += "; ";
  if (c.has_p2) s += "p2 to surface " + mm(c.p2_surface_mm) + ", to tool " + mm(c.p2_tool_mm);
  return s;
}

void list_failures(std::ostringstream& out, const VerifyReport& report, bool gouges) {
  const int total = gouges ? report.gouging : report.contacts_off;
  if (total == 0) return;
  out << (gouges ? "  first gouging positions:" : "  first positions with a contact off:") << "\n";
  int listed = 0;
  for (const PositionCheck& c : report.checks) {
    if (!(gouges ? c.gouge : c.contact_off)) continue;
    if (listed++ == kListedFailures) break;
    out << "    " << name_position(report, c.position) << ": ";
    if (gouges)
      out << "depth " << mm(c.max_penetration_mm) << " at " << verify::describe(c.worst_point) << "\n";
    else
      out << contact_errors_of(c) << "\n";
  }
  if (total > kListedFailures) out << "    ... and " << total - kListedFailures << " more\n";
}

/// 1520 -> "1,520".
std::string with_thousands(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return n < 0 ? "-" + out : out;
}

/// "pass 3 index 17 and index 18 (rows 120 and 121)", or "pass 3 index 40 and pass 4 index 0 (...)".
std::string name_move(const MoveCheck& m) {
  std::string s = "pass " + std::to_string(m.from_pass) + " index " + std::to_string(m.from_index) + " and ";
  if (m.to_pass != m.from_pass) s += "pass " + std::to_string(m.to_pass) + " ";
  return s + "index " + std::to_string(m.to_index) + " (rows " + std::to_string(m.from) + " and " +
         std::to_string(m.to) + ")";
}

std::string depth_along(const MoveCheck& m) {
  char s_text[32];
  std::snprintf(s_text, sizeof s_text, "%.4g", m.s);
  return mm(m.max_penetration_mm) + " between " + name_move(m) + " at s = " + s_text + ", at " +
         verify::describe(m.worst_point);
}

void describe_motion(std::ostringstream& out, const VerifyReport& report) {
  if (!report.motion_checked) {
    out << "  motion: not checked (positions only)\n";
    return;
  }
  out << "  motion: " << with_thousands(report.moves_checked) << " moves checked, "
      << with_thousands(report.moves_gouging) << " gouge; worst ";
  if (report.worst_move < 0)
    out << "none (no surface in reach of any move)\n";
  else
    out << depth_along(report.moves[report.worst_move]) << "\n";
  out << "    (" << with_thousands(report.motion_poses) << " poses measured, sub-steps moving the cutter at most "
      << mm(report.largest_sub_step_mm) << ")\n";
  if (report.moves_gouging == 0) return;
  out << "  first gouging moves:\n";
  int listed = 0;
  for (const MoveCheck& m : report.moves) {
    if (!m.gouge) continue;
    if (listed++ == kListedFailures) break;
    out << "    depth " << depth_along(m) << "\n";
  }
  if (report.moves_gouging > kListedFailures)
    out << "    ... and " << report.moves_gouging - kListedFailures << " more\n";
}

}  // namespace

VerifyReport verify_toolpath(const Toolpath& path, const BezierPatch& patch, const Cutter& cutter,
                             const VerifyOptions& options) {
  verify::check_inputs(path, cutter, options);
  PositionVerifier verifier(patch, cutter, options);
  VerifyReport report;
  report.grid_u = verifier.grid().steps_u() + 1;
  report.grid_v = verifier.grid().steps_v() + 1;
  verify::check_toolpath(
      path, cutter, options, part_top_z(patch, verifier.grid(), options.sample_spacing_mm),
      [&](const ToolPosition& pos, int i) { return verifier.check(pos, i); },
      [&](const Vec3& tip, const Vec3& axis) { return verifier.depth_of_pose(tip, axis); }, report);
  return report;
}

std::string format_verify_report(const VerifyReport& report, const VerifyOptions& options) {
  std::ostringstream out;
  out << "gouge verification: " << (report.passed ? "PASSED" : "FAILED") << "  (tolerance "
      << mm(options.tolerance_mm) << ", sample spacing " << mm(options.sample_spacing_mm)
      << (report.grid_v == 0 ? ", mesh of " + std::to_string(report.grid_u) + " triangles"
                             : ", grid " + std::to_string(report.grid_u) + " x " + std::to_string(report.grid_v))
      << ")\n";
  if (report.nothing_to_check)
    out << "  nothing to check: the toolpath has no cut row (" << report.positions
        << " rows, all lifts or links): not passed\n";
  out << "  positions " << report.positions << " (cut " << report.cut_positions << ", lift "
      << report.positions - report.cut_positions << "), checked " << report.checked << " with surface in reach, "
      << report.with_p1 << " with p1, " << report.with_p2 << " with p2\n";
  out << "  gouging positions: " << report.gouging << "; deepest penetration ";
  if (report.worst_gouge_position < 0)
    out << "none (no surface in reach of any cut position)\n";
  else
    out << mm(report.worst_gouge_mm) << " at " << name_position(report, report.worst_gouge_position) << ", point "
        << verify::describe(report.worst_gouge_point) << "\n";
  out << "  contacts off: " << report.contacts_off << "; worst contact error ";
  if (report.worst_contact_position < 0)
    out << "none (no contacts given)\n";
  else
    out << mm(report.worst_contact_error_mm) << " at " << name_position(report, report.worst_contact_position)
        << "\n";
  describe_motion(out, report);
  list_failures(out, report, true);
  list_failures(out, report, false);
  return out.str();
}

}  // namespace vcrf
