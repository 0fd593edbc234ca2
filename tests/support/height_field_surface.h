// A second model of the PartSurface contract for tests: an analytic height field z = f(x, y) over a
// rectangle, with exact derivatives, so that closed-form answers (planes, spheres, cylinders) can be
// compared against the planner.
#pragma once

#include <functional>

#include "vcrf/part_surface.h"

namespace vcrf::test {

struct HeightField {
  std::function<double(double, double)> f;
  std::function<Vec2(double, double)> grad;
  std::function<Eigen::Matrix2d(double, double)> hess;
};

class HeightFieldSurface final : public PartSurface {
 public:
  HeightFieldSurface(HeightField h, Vec2 lo, Vec2 hi, double spacing) : h_(std::move(h)), lo_(lo), hi_(hi) {
    nx_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / spacing)) + 1;
    ny_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / spacing)) + 1;
    samples_.spacing_mm = spacing;
    for (int i = 0; i < nx_; ++i)
      for (int j = 0; j < ny_; ++j) {
        const Vec2 uv(double(i) / (nx_ - 1), double(j) / (ny_ - 1));
        const Vec3 p = at(uv);
        samples_.points.push_back(p);
        samples_.params.push_back(uv);
        const Vec2 g = h_.grad(p.x(), p.y());
        samples_.normals.push_back(Vec3(-g.x(), -g.y(), 1).normalized());
        bounds_.extend(p);
      }
    for (int i = 0; i + 1 < nx_; ++i)
      for (int j = 0; j + 1 < ny_; ++j) {
        const int a = i * ny_ + j, b = (i + 1) * ny_ + j;
        samples_.triangles.push_back({a, b, b + 1});
        samples_.triangles.push_back({a, b + 1, a + 1});
      }
  }

  [[nodiscard]] Vec3 at(const Vec2& uv) const {
    const Vec2 xy = lo_ + (hi_ - lo_).cwiseProduct(uv);
    return {xy.x(), xy.y(), h_.f(xy.x(), xy.y())};
  }

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }

  [[nodiscard]] ParamDomain domain(int) const override {
    const Vec2 cell(1.0 / (nx_ - 1), 1.0 / (ny_ - 1));
    // One cell moves at most its diagonal in x, y times the steepest slope factor; the bound need not be tight.
    return {Vec2(0, 0), Vec2(1, 1), cell, samples_.spacing_mm * 2};
  }
  [[nodiscard]] Vec3 point(int, const Vec2& uv) const override { return at(uv); }
  [[nodiscard]] std::optional<double> height_at(const Vec2& xy) const override {
    if (xy.x() < lo_.x() || xy.x() > hi_.x() || xy.y() < lo_.y() || xy.y() > hi_.y()) return std::nullopt;
    return h_.f(xy.x(), xy.y());
  }

  [[nodiscard]] std::optional<LocalShape> local_shape(int, const Vec2& uv) const override {
    const Vec3 p = at(uv);
    const Vec2 g = h_.grad(p.x(), p.y());
    const Eigen::Matrix2d H = h_.hess(p.x(), p.y());
    // Parametrised by (x, y) directly: S_x = (1, 0, f_x), S_y = (0, 1, f_y), S_xx = (0, 0, f_xx), ...
    return LocalShape{Vec3(-g.x(), -g.y(), 1).normalized(), Vec3(1, 0, g.x()), Vec3(0, 1, g.y()),
                      Vec3(0, 0, H(0, 0)), Vec3(0, 0, H(0, 1)), Vec3(0, 0, H(1, 1))};
  }

 private:
  HeightField h_;
  Vec2 lo_, hi_;
  int nx_ = 0, ny_ = 0;
  SampleSet samples_;
  Box3 bounds_;
};

/// z = c + m x (a plane rising along x).
inline HeightField plane(double m, double c) {
  return {[=](double x, double) { return c + m * x; }, [=](double, double) { return Vec2(m, 0); },
          [](double, double) { return Eigen::Matrix2d::Zero().eval(); }};
}

/// Upper (convex, s = +1) or lower (concave bowl, s = -1) half of the sphere of radius r about (cx, cy, cz).
inline HeightField sphere(Vec3 c, double r, double s) {
  return {[=](double x, double y) { return c.z() + s * std::sqrt(r * r - (x - c.x()) * (x - c.x()) - (y - c.y()) * (y - c.y())); },
          [=](double x, double y) {
            const double w = std::sqrt(r * r - (x - c.x()) * (x - c.x()) - (y - c.y()) * (y - c.y()));
            return Vec2(-s * (x - c.x()) / w, -s * (y - c.y()) / w);
          },
          [=](double x, double y) {
            const double dx = x - c.x(), dy = y - c.y();
            const double w2 = r * r - dx * dx - dy * dy, w = std::sqrt(w2), w3 = w2 * w;
            Eigen::Matrix2d H;
            H << -s * (1 / w + dx * dx / w3), -s * dx * dy / w3, -s * dx * dy / w3, -s * (1 / w + dy * dy / w3);
            return H;
          }};
}

/// Upper (s = +1) or lower (trough, s = -1) half of the cylinder of radius r along x through (y = cy, z = cz).
inline HeightField cylinder_along_x(double cy, double cz, double r, double s) {
  return {[=](double, double y) { return cz + s * std::sqrt(r * r - (y - cy) * (y - cy)); },
          [=](double, double y) { return Vec2(0, -s * (y - cy) / std::sqrt(r * r - (y - cy) * (y - cy))); },
          [=](double, double y) {
            const double w2 = r * r - (y - cy) * (y - cy);
            Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
            H(1, 1) = -s * r * r / (w2 * std::sqrt(w2));
            return H;
          }};
}

}  // namespace vcrf::test
