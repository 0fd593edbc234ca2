// The gouge verifier's samples of a part of faces, with a guaranteed spacing.
//
// Per face, a regular grid over its parameter rectangle [lo, hi]: steps_u = ceil(B_u (hi_u - lo_u) / h)
// with B_u >= |S_u| the face's proven speed bound (Face::speed_bound) and h the sample spacing, likewise
// in v. A point of an untrimmed face lies within half a cell in u and in v of a grid sample, so within
// B_u (hi_u - lo_u) / (2 steps_u) + B_v (hi_v - lo_v) / (2 steps_v) <= h of it.
//
// A trimmed face drops the grid samples outside its trim (they are not part of the surface) and adds
// samples along its trimming edges (each edge clipped to the rectangle, divided so that one piece is at
// most h_e = h / 2 long on the surface, by the same speed bounds). A point X = S(w) of the face whose
// nearest grid corner c is not of the face: the segment w -> c leaves the face at a point q of a
// trimming edge, |S(w) - S(q)| <= h as above, and q lies within h_e / 2 of an edge sample; so every point
// of a trimmed face lies within h + h_e / 2 = 1.25 h of a sample (FaceSamples::coverage_mm).
//
// All faces' samples go into one set of x, y buckets, so that the samples near a vertical line are found
// by visiting a few buckets whichever face they belong to.
#pragma once

#include <limits>
#include <vector>

#include "vcrf/geometry.h"
#include "vcrf/part.h"

namespace vcrf::verify {

struct FaceSample {
  Vec3 p;
  Vec2 t;    ///< parameter normalised to the face's rectangle: uv = lo + t (hi - lo), t in [0, 1]^2
  int face;  ///< index into Part::faces()
};

/// One face's grid.
struct FaceGrid {
  int steps_u = 1, steps_v = 1;
  Vec2 lo{0, 0}, hi{1, 1};
  bool trimmed = false;
  double highest_sample_z = -std::numeric_limits<double>::infinity();  ///< of this face's samples (kept ones only)
  int samples = 0;
  /// The grid step in t: (1 / steps_u, 1 / steps_v).
  [[nodiscard]] Vec2 t_step() const { return Vec2(1.0 / steps_u, 1.0 / steps_v); }
  /// uv of a normalised parameter, kept inside the rectangle against rounding.
  [[nodiscard]] Vec2 parameter(const Vec2& t) const {
    return (lo + t.cwiseProduct(hi - lo)).cwiseMax(lo).cwiseMin(hi);
  }
};

class FaceSamples {
 public:
  /// @throw InputError (naming the face) when the samples of all faces together would exceed the
  /// verifier's limit.
  FaceSamples(const Part& part, double spacing, double bucket_size);

  [[nodiscard]] const std::vector<FaceSample>& samples() const { return samples_; }
  [[nodiscard]] const FaceGrid& grid(int face) const { return grids_[face]; }
  [[nodiscard]] int faces() const { return static_cast<int>(grids_.size()); }
  /// Every point of the part lies within this distance of a sample (spacing, or 1.25 spacing when
  /// some face is trimmed; see the header comment).
  [[nodiscard]] double coverage_mm() const { return coverage_mm_; }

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
          const FaceSample& s = samples_[k];
          const double dx = s.p.x() - xy.x(), dy = s.p.y() - xy.y();
          if (dx * dx + dy * dy <= r2) visit(s);
        }
      }
  }

 private:
  void bucket(std::vector<FaceSample> all, double bucket_size);
  [[nodiscard]] int bucket_column(double x) const { return clamp_index((x - origin_.x()) / size_, columns_); }
  [[nodiscard]] int bucket_row(double y) const { return clamp_index((y - origin_.y()) / size_, rows_); }
  static int clamp_index(double f, int n) {
    if (!(f > 0)) return 0;
    if (f >= n) return n - 1;
    return static_cast<int>(f);
  }

  std::vector<FaceGrid> grids_;
  double coverage_mm_ = 0;
  Vec2 origin_{0, 0};
  double size_ = 1;
  int columns_ = 1, rows_ = 1;
  std::vector<int> start_;
  std::vector<FaceSample> samples_;
};

}  // namespace vcrf::verify
