#include "sampling/shadow_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vcrf {

namespace {
/// Cells per sample, about: a shadow of radius r covers (2 r / cell + 1)^2 cells, and with two
/// sample spacings a cell a bucket holds about four samples on a grid-like sample set, so the cells
/// walked outside the disk cost little against the samples tested in it.
constexpr double kCellSpacings = 2.0;
/// The grid never has more cells than this many per sample (a few outlying samples with a tiny spacing
/// would otherwise make it huge).
constexpr double kMaxCellsPerSample = 4.0;
}  // namespace

ShadowIndex::ShadowIndex(const SampleSet& samples) {
  const int n = samples.size();
  if (n == 0) return;
  double x1 = -INFINITY, y1 = -INFINITY;
  x0_ = INFINITY, y0_ = INFINITY;
  for (const Vec3& p : samples.points) {
    x0_ = std::min(x0_, p.x()), y0_ = std::min(y0_, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const double w = x1 - x0_, h = y1 - y0_;
  double cell = kCellSpacings * samples.spacing_mm;
  const double min_cell = std::sqrt(w * h / (kMaxCellsPerSample * n));
  if (!(cell >= min_cell)) cell = min_cell;  // also where the spacing is 0 or not a number
  if (!(cell > 0)) cell = std::max({w, h, 1.0});  // every sample on one point or one line
  inv_cell_ = 1 / cell;
  nx_ = static_cast<int>(std::floor(w * inv_cell_)) + 1;
  ny_ = static_cast<int>(std::floor(h * inv_cell_)) + 1;
  std::vector<int> cell_of(n);
  row_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (int k = 0; k < n; ++k) {
    const Vec3& p = samples.points[k];
    const int i = std::min(nx_ - 1, static_cast<int>((p.x() - x0_) * inv_cell_));
    const int j = std::min(ny_ - 1, static_cast<int>((p.y() - y0_) * inv_cell_));
    cell_of[k] = j * nx_ + i;
    ++row_start_[cell_of[k] + 1];
  }
  for (std::size_t c = 1; c < row_start_.size(); ++c) row_start_[c] += row_start_[c - 1];
  std::vector<int> fill(row_start_.begin(), row_start_.end() - 1);
  ids_.resize(n), xs_.resize(n), ys_.resize(n), zs_.resize(n);
  for (int k = 0; k < n; ++k) {  // ascending k: each bucket ascending
    const int at = fill[cell_of[k]]++;
    ids_[at] = k, xs_[at] = samples.points[k].x(), ys_[at] = samples.points[k].y(), zs_[at] = samples.points[k].z();
  }
}

namespace {
/// Collects nothing beyond the indices.
struct NoCoordinates {
  void clear() {}
  void push(double, double, double) {}
};
/// Collects the coordinates too.
struct Coordinates {
  SampleCoordinates& c;
  void clear() { c.x.clear(), c.y.clear(), c.z.clear(); }
  void push(double x, double y, double z) { c.x.push_back(x), c.y.push_back(y), c.z.push_back(z); }
};
}  // namespace

template <class Collect>
void ShadowIndex::select(const Vec2& centre, double radius, std::vector<int>& out, Collect&& collect) const {
  out.clear();
  collect.clear();
  if (ids_.empty() || !(radius >= 0)) return;
  // The cells overlapping the disk's bounding square; in each cell row those are one contiguous run
  // of buckets, so one run of the coordinate arrays is tested against the disk.
  const auto clamp_cell = [](double t, int count) {
    return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count - 1)));
  };
  const double i0f = (centre.x() - radius - x0_) * inv_cell_, i1f = (centre.x() + radius - x0_) * inv_cell_;
  const double j0f = (centre.y() - radius - y0_) * inv_cell_, j1f = (centre.y() + radius - y0_) * inv_cell_;
  if (!(i1f >= 0 && j1f >= 0 && i0f < nx_ && j0f < ny_)) return;  // also a NaN centre
  const int i0 = clamp_cell(i0f, nx_), i1 = clamp_cell(i1f, nx_);
  const int j0 = clamp_cell(j0f, ny_), j1 = clamp_cell(j1f, ny_);
  const double r2 = radius * radius, cx = centre.x(), cy = centre.y();
  for (int j = j0; j <= j1; ++j) {
    const int begin = row_start_[j * nx_ + i0], end = row_start_[j * nx_ + i1 + 1];
    for (int k = begin; k < end; ++k) {
      const double dx = xs_[k] - cx, dy = ys_[k] - cy;
      if (dx * dx + dy * dy <= r2) {
        out.push_back(ids_[k]);
        collect.push(xs_[k], ys_[k], zs_[k]);
      }
    }
  }
}

void ShadowIndex::samples_within(const Vec2& centre, double radius, std::vector<int>& out) const {
  select(centre, radius, out, NoCoordinates{});
}

void ShadowIndex::samples_within(const Vec2& centre, double radius, std::vector<int>& out,
                                 SampleCoordinates& coordinates) const {
  select(centre, radius, out, Coordinates{coordinates});
}

std::size_t ShadowIndex::memory_bytes() const {
  return row_start_.capacity() * sizeof(int) + ids_.capacity() * sizeof(int) +
         (xs_.capacity() + ys_.capacity() + zs_.capacity()) * sizeof(double);
}

}  // namespace vcrf
