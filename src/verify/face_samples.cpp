#include "verify/face_samples.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "vcrf/error.h"

namespace vcrf::verify {
namespace {

constexpr long long kMaxSamples = 40'000'000;  // refuse sample sets larger than this
constexpr int kMaxBucketsPerSide = 2048;
constexpr double kEdgeSpacingFraction = 0.5;   // trimming edges sampled at this x the spacing

/// Grid steps along one parameter so that neighbouring samples are at most `spacing` apart on the
/// surface: the parameter range times the speed bound is the longest a grid line can be.
int grid_steps(double speed_bound, double range, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(speed_bound * range / spacing)));
}

/// The part of the segment a -> b inside the rectangle [lo, hi] (Liang-Barsky), as parameters
/// 0 <= s0 <= s1 <= 1 along it; none if it misses the rectangle.
std::optional<std::pair<double, double>> clip_to_rectangle(const Vec2& a, const Vec2& b, const Vec2& lo,
                                                           const Vec2& hi) {
  double s0 = 0, s1 = 1;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    const double p[2] = {-d[k], d[k]};
    const double q[2] = {a[k] - lo[k], hi[k] - a[k]};
    for (int side = 0; side < 2; ++side) {
      if (p[side] == 0) {
        if (q[side] < 0) return std::nullopt;  // parallel to this side and outside it
        continue;
      }
      const double r = q[side] / p[side];
      if (p[side] < 0)
        s0 = std::max(s0, r);
      else
        s1 = std::min(s1, r);
    }
  }
  if (s0 > s1) return std::nullopt;
  return std::make_pair(s0, s1);
}

/// PartFace::contains for the points of a grid, answered by lines: for one v, the u at which each
/// trimming edge crosses the line v = const (the very expression contains() compares with, so the
/// answers are the same bit for bit), sorted; a point (u, v) then lies inside iff an odd number of
/// crossings lie beyond u. O(log crossings) per grid point instead of O(trim vertices).
class TrimLines {
 public:
  /// Crossings of the lines v = v_b for b = 0 .. count - 1.
  TrimLines(const PartFace& face, const std::vector<double>& vs) : crossings_(vs.size()) {
    for (std::size_t b = 0; b < vs.size(); ++b) {
      const double y = vs[b];
      std::vector<double>& line = crossings_[b];
      for (const ParamLoop& loop : face.trim)
        for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
          const Vec2& p = loop[i];
          const Vec2& q = loop[j];
          if ((p.y() > y) != (q.y() > y)) line.push_back(p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
        }
      std::sort(line.begin(), line.end());
    }
  }
  /// Whether u is inside on line b (u within the parameter rectangle).
  [[nodiscard]] bool inside(std::size_t b, double u) const {
    const std::vector<double>& line = crossings_[b];
    const auto beyond = line.end() - std::upper_bound(line.begin(), line.end(), u);  // crossings with u < x
    return beyond % 2 == 1;
  }

 private:
  std::vector<std::vector<double>> crossings_;
};

}  // namespace

FaceSamples::FaceSamples(const Part& part, double spacing, double bucket_size) {
  const std::vector<PartFace>& faces = part.faces();
  grids_.resize(faces.size());
  // Sizes first, so that a spacing far too fine is refused before anything is evaluated.
  long long total = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& surface = *faces[f].surface;
    FaceGrid& g = grids_[f];
    g.lo = surface.param_lo();
    g.hi = surface.param_hi();
    const Vec2 speed = surface.speed_bound();
    g.steps_u = grid_steps(speed.x(), g.hi.x() - g.lo.x(), spacing);
    g.steps_v = grid_steps(speed.y(), g.hi.y() - g.lo.y(), spacing);
    g.trimmed = !faces[f].trim.empty();
    total += static_cast<long long>(g.steps_u + 1) * (g.steps_v + 1);
    if (total > kMaxSamples)
      throw InputError("verify sample spacing " + std::to_string(spacing) + " mm needs more than " +
                       std::to_string(kMaxSamples) + " samples (reached at " + faces[f].label +
                       "); use a larger spacing");
  }
  coverage_mm_ = spacing;
  std::vector<FaceSample> all;
  all.reserve(static_cast<std::size_t>(total));
  const double edge_spacing = kEdgeSpacingFraction * spacing;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const PartFace& face = faces[f];
    FaceGrid& g = grids_[f];
    const int id = static_cast<int>(f);
    auto add = [&](const Vec2& t, const Vec2& uv) {
      all.push_back(FaceSample{face.surface->point(uv), t, id});
      g.highest_sample_z = std::max(g.highest_sample_z, all.back().p.z());
      ++g.samples;
    };
    std::vector<double> vs(g.steps_v + 1);
    for (int b = 0; b <= g.steps_v; ++b) vs[b] = g.parameter(Vec2(0, static_cast<double>(b) / g.steps_v)).y();
    const TrimLines lines(face, g.trimmed ? vs : std::vector<double>{});  // no lines for an untrimmed face
    for (int a = 0; a <= g.steps_u; ++a)
      for (int b = 0; b <= g.steps_v; ++b) {
        const Vec2 t(static_cast<double>(a) / g.steps_u, static_cast<double>(b) / g.steps_v);
        const Vec2 uv = g.parameter(t);
        if (g.trimmed && !lines.inside(b, uv.x())) continue;
        add(t, uv);
      }
    if (!g.trimmed) continue;
    coverage_mm_ = spacing + edge_spacing / 2;
    const Vec2 speed = face.surface->speed_bound(), range = g.hi - g.lo;
    for (const ParamLoop& loop : face.trim)
      for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
        const Vec2 &from = loop[j], &to = loop[i];
        const auto piece = clip_to_rectangle(from, to, g.lo, g.hi);
        if (!piece) continue;
        const Vec2 a = from + piece->first * (to - from), b = from + piece->second * (to - from);
        const double length = speed.x() * std::abs(b.x() - a.x()) + speed.y() * std::abs(b.y() - a.y());
        const int n = std::max(1, static_cast<int>(std::ceil(length / edge_spacing)));
        if (total + n + 1 > kMaxSamples)
          throw InputError("verify sample spacing " + std::to_string(spacing) + " mm needs more than " +
                           std::to_string(kMaxSamples) + " samples along the trim of " + face.label +
                           "; use a larger spacing");
        total += n + 1;
        for (int k = 0; k <= n; ++k) {
          const Vec2 uv = (a + (b - a) * (static_cast<double>(k) / n)).cwiseMax(g.lo).cwiseMin(g.hi);
          add((uv - g.lo).cwiseQuotient(range), uv);
        }
      }
  }
  bucket(std::move(all), bucket_size);
}

/// Counting sort of the samples by bucket; start_[c] .. start_[c + 1] are bucket c's samples.
void FaceSamples::bucket(std::vector<FaceSample> all, double bucket_size) {
  Box3 box;
  for (const FaceSample& s : all) box.extend(s.p);
  if (all.empty()) box.extend(Vec3::Zero());
  origin_ = Vec2(box.min.x(), box.min.y());
  const double width = box.max.x() - box.min.x(), depth = box.max.y() - box.min.y();
  size_ = std::max({bucket_size, width / kMaxBucketsPerSide, depth / kMaxBucketsPerSide, 1e-9});
  columns_ = std::max(1, static_cast<int>(std::ceil(width / size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(depth / size_)));
  std::vector<int> cell_of(all.size());
  start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (std::size_t k = 0; k < all.size(); ++k) {
    cell_of[k] = bucket_row(all[k].p.y()) * columns_ + bucket_column(all[k].p.x());
    ++start_[cell_of[k] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  samples_.resize(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) samples_[fill[cell_of[k]]++] = all[k];
}

}  // namespace vcrf::verify
