// Faces given in closed form for tests of the planner's final check and of the verifier's exhaustive
// search: every value, derivative and bound is exact (the bounds proved by hand below), so that brute
// force and the verifier can be compared on surfaces no control net reaches.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "vcrf/face.h"
#include "vcrf/part.h"

namespace vcrf::test {

/// A bump h exp(-|xy - c|^2 / (2 sigma^2)) on the plane z = 0.
struct Bump {
  Vec2 centre;
  double height, sigma;
};

/// z = sum of bumps over the rectangle [lo, hi] of (x, y), parametrised by (x, y).
/// Bounds: a Gaussian's slope is at most h / sigma e^{-1/2} < h / sigma, its second derivatives at
/// most h / sigma^2 (f_xx = h (x^2 / sigma^2 - 1) / sigma^2 e^..., |.| <= h / sigma^2; f_xy = h x y /
/// sigma^4 e^..., |.| <= h / (e sigma^2)).
class BumpField final : public Face {
 public:
  /// `speed`: the speed bound to give when it is larger than the proved one (so that the samples'
  /// grid, which follows it, does not move with the bumps).
  BumpField(Vec2 lo, Vec2 hi, std::vector<Bump> bumps, double speed = 0)
      : lo_(lo), hi_(hi), bumps_(std::move(bumps)), speed_(speed) {}
  [[nodiscard]] Vec2 param_lo() const override { return lo_; }
  [[nodiscard]] Vec2 param_hi() const override { return hi_; }
  [[nodiscard]] Vec3 point(const Vec2& uv) const override { return jet(uv).p; }
  [[nodiscard]] SurfaceJet jet(const Vec2& uv) const override {
    double z = 0, zx = 0, zy = 0, zxx = 0, zxy = 0, zyy = 0;
    for (const Bump& b : bumps_) {
      const Vec2 d = uv - b.centre;
      const double s2 = b.sigma * b.sigma, g = b.height * std::exp(-d.squaredNorm() / (2 * s2));
      z += g;
      zx -= g * d.x() / s2, zy -= g * d.y() / s2;
      zxx += g * (d.x() * d.x() / s2 - 1) / s2;
      zyy += g * (d.y() * d.y() / s2 - 1) / s2;
      zxy += g * d.x() * d.y() / (s2 * s2);
    }
    return SurfaceJet{Vec3(uv.x(), uv.y(), z), Vec3(1, 0, zx), Vec3(0, 1, zy), Vec3(0, 0, zxx), Vec3(0, 0, zxy),
                      Vec3(0, 0, zyy)};
  }
  [[nodiscard]] Vec2 speed_bound() const override {
    double slope = 0;
    for (const Bump& b : bumps_) slope += b.height / b.sigma;
    const double s = std::max(speed_, std::sqrt(1 + slope * slope));
    return Vec2(s, s);
  }
  [[nodiscard]] std::optional<Vec3> second_derivative_bound() const override {
    double c = 0;
    for (const Bump& b : bumps_) c += b.height / (b.sigma * b.sigma);
    return Vec3(c, c, c);
  }
  [[nodiscard]] Box3 hull_box() const override {
    double top = 0;
    for (const Bump& b : bumps_) top += b.height;
    Box3 box;
    box.extend(Vec3(lo_.x(), lo_.y(), 0));
    box.extend(Vec3(hi_.x(), hi_.y(), top));
    return box;
  }
  [[nodiscard]] std::string_view kind() const override { return "bumps"; }

 private:
  Vec2 lo_, hi_;
  std::vector<Bump> bumps_;
  double speed_;
};

/// The lower half of a cylinder of radius r whose axis runs along x through (y, z) = axis_yz, with a
/// ripple a cos(wx x) cos(wt t) added to z; parameters (x, t), t the angle from the bottom:
///   S(x, t) = (x, axis_y + r sin t, axis_z - r cos t + a cos(wx x) cos(wt t)).
/// Bounds: |S_x| <= sqrt(1 + (a wx)^2), |S_t| <= r + a wt, |S_xx| <= a wx^2, |S_xt| <= a wx wt,
/// |S_tt| <= r + a wt^2.
class RippledTrough final : public Face {
 public:
  RippledTrough(double x0, double x1, double t0, double t1, Vec2 axis_yz, double r, double a, double wx, double wt)
      : lo_(x0, t0), hi_(x1, t1), axis_(axis_yz), r_(r), a_(a), wx_(wx), wt_(wt) {}
  [[nodiscard]] Vec2 param_lo() const override { return lo_; }
  [[nodiscard]] Vec2 param_hi() const override { return hi_; }
  [[nodiscard]] Vec3 point(const Vec2& uv) const override { return jet(uv).p; }
  [[nodiscard]] SurfaceJet jet(const Vec2& uv) const override {
    const double x = uv.x(), t = uv.y();
    const double cx = std::cos(wx_ * x), sx = std::sin(wx_ * x), ct = std::cos(wt_ * t), st = std::sin(wt_ * t);
    const double s = std::sin(t), c = std::cos(t);
    SurfaceJet j;
    j.p = Vec3(x, axis_.x() + r_ * s, axis_.y() - r_ * c + a_ * cx * ct);
    j.su = Vec3(1, 0, -a_ * wx_ * sx * ct);
    j.sv = Vec3(0, r_ * c, r_ * s - a_ * wt_ * cx * st);
    j.suu = Vec3(0, 0, -a_ * wx_ * wx_ * cx * ct);
    j.suv = Vec3(0, 0, a_ * wx_ * wt_ * sx * st);
    j.svv = Vec3(0, -r_ * s, r_ * c - a_ * wt_ * wt_ * cx * ct);
    return j;
  }
  [[nodiscard]] Vec2 speed_bound() const override {
    return Vec2(std::sqrt(1 + a_ * a_ * wx_ * wx_), r_ + std::abs(a_) * wt_);
  }
  [[nodiscard]] std::optional<Vec3> second_derivative_bound() const override {
    const double a = std::abs(a_);
    return Vec3(a * wx_ * wx_, a * wx_ * wt_, r_ + a * wt_ * wt_);
  }
  [[nodiscard]] Box3 hull_box() const override {
    Box3 box;
    const double a = std::abs(a_);
    box.extend(Vec3(lo_.x(), axis_.x() - r_, axis_.y() - r_ - a));
    box.extend(Vec3(hi_.x(), axis_.x() + r_, axis_.y() + a));
    return box;
  }
  [[nodiscard]] std::string_view kind() const override { return "trough"; }

 private:
  Vec2 lo_, hi_, axis_;
  double r_, a_, wx_, wt_;
};

/// A part of this one face.
inline Part part_of_face(std::shared_ptr<const Face> face, const std::string& label = "face") {
  return Part::of_faces(label, {PartFace{std::move(face), {}, label}});
}

}  // namespace vcrf::test
