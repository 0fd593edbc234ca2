// A part moved by a similarity: mesh vertices moved, faces wrapped so that S'(u, v) = M S(u, v) + t
// exactly (derivatives by the linear part), whatever their kind.
#include <array>
#include <cmath>
#include <memory>

#include "vcrf/error.h"
#include "vcrf/part.h"

namespace vcrf {
namespace {

class MovedFace final : public Face {
 public:
  MovedFace(std::shared_ptr<const Face> face, const Similarity& placement)
      : face_(std::move(face)), placement_(placement) {}

  [[nodiscard]] Vec2 param_lo() const override { return face_->param_lo(); }
  [[nodiscard]] Vec2 param_hi() const override { return face_->param_hi(); }
  [[nodiscard]] Vec3 point(const Vec2& uv) const override { return placement_.apply(face_->point(uv)); }
  [[nodiscard]] SurfaceJet jet(const Vec2& uv) const override {
    const SurfaceJet j = face_->jet(uv);
    const auto m = [&](const Vec3& v) { return placement_.linear(v); };
    return SurfaceJet{placement_.apply(j.p), m(j.su), m(j.sv), m(j.suu), m(j.suv), m(j.svv)};
  }
  [[nodiscard]] Vec2 speed_bound() const override { return placement_.scale * face_->speed_bound(); }
  [[nodiscard]] Vec2 iso_length_bound() const override { return placement_.scale * face_->iso_length_bound(); }
  [[nodiscard]] std::optional<Vec3> second_derivative_bound() const override {
    const std::optional<Vec3> inner = face_->second_derivative_bound();
    if (!inner) return std::nullopt;
    return Vec3(placement_.scale * *inner);  // a rotation keeps lengths, the scale multiplies them
  }
  [[nodiscard]] bool creased_within(const Vec2& lo, const Vec2& hi) const override {
    return face_->creased_within(lo, hi);  // the same parameters
  }
  [[nodiscard]] Box3 hull_box() const override {
    const Box3 inner = face_->hull_box();
    Box3 box;
    for (int k = 0; k < 8; ++k)
      box.extend(placement_.apply(Vec3(k & 1 ? inner.max.x() : inner.min.x(), k & 2 ? inner.max.y() : inner.min.y(),
                                       k & 4 ? inner.max.z() : inner.min.z())));
    return box;
  }
  [[nodiscard]] std::string_view kind() const override { return face_->kind(); }

 private:
  std::shared_ptr<const Face> face_;
  Similarity placement_;
};

}  // namespace

Vec3 Similarity::linear(const Vec3& v) const {
  const double c = std::cos(rotate_z_rad), s = std::sin(rotate_z_rad);
  return scale * Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

Part moved(const Part& part, const Similarity& placement) {
  if (!(placement.scale > 0) || !std::isfinite(placement.scale) || !std::isfinite(placement.rotate_z_rad) ||
      !placement.translation.allFinite())
    throw InputError("a placement needs a positive finite scale, a finite angle and a finite translation");
  Part out = [&] {
    if (const TriangleMesh* mesh = part.mesh()) {
      TriangleMesh m = *mesh;
      for (Vec3& v : m.vertices) v = placement.apply(v);
      return Part::of_mesh(part.name(), std::move(m));
    }
    std::vector<PartFace> faces = part.faces();
    for (PartFace& f : faces) f.surface = std::make_shared<MovedFace>(f.surface, placement);
    return Part::of_faces(part.name(), std::move(faces));
  }();
  out.set_built_in(part.built_in());
  for (const std::string& n : part.notes()) out.add_note(n);
  return out;
}

}  // namespace vcrf
