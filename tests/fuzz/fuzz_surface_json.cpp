// libFuzzer target: the text of a surface JSON file (Bézier, NURBS, multi-patch part), through
// part_from_json (what load_part reads) and parse_bezier_json. An accepted part must evaluate to finite
// points inside its faces' hull boxes and have finite bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "part/part_json.h"
#include "vcrf/error.h"
#include "vcrf/surface_io.h"

namespace {

void check_face(const vcrf::Face& face) {
  using vcrf::fuzz::require;
  const vcrf::Vec2 lo = face.param_lo(), hi = face.param_hi();
  require(lo.allFinite() && hi.allFinite() && (lo.array() < hi.array()).all(), "parameter rectangle");
  const vcrf::Box3 box = face.hull_box();
  require(vcrf::fuzz::finite(box.min) && vcrf::fuzz::finite(box.max), "finite hull box");
  const vcrf::Vec2 speed = face.speed_bound();
  require(speed.allFinite() && (speed.array() >= 0).all(), "finite speed bound");
  const vcrf::Vec3 slack = vcrf::Vec3::Constant(1e-6 * (1 + (box.max - box.min).norm()));
  for (int i = 0; i <= 2; ++i) {
    for (int j = 0; j <= 2; ++j) {
      const vcrf::Vec2 uv = lo + (hi - lo).cwiseProduct(vcrf::Vec2(i / 2.0, j / 2.0));
      const vcrf::SurfaceJet jet = face.jet(uv);
      require(vcrf::fuzz::finite(jet.p) && vcrf::fuzz::finite(jet.su) && vcrf::fuzz::finite(jet.sv),
              "finite jet");
      require(((jet.p - box.min).array() >= -slack.array()).all() &&
                  ((box.max - jet.p).array() >= -slack.array()).all(),
              "point inside the hull box");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vcrf::Part part = vcrf::part_from_json(text, "fuzz.json");
    for (const vcrf::PartFace& face : part.faces()) check_face(*face.surface);
    vcrf::fuzz::require(vcrf::fuzz::finite(part.bounds().min) && vcrf::fuzz::finite(part.bounds().max),
                        "finite part bounds");
  } catch (const vcrf::InputError&) {
  }
  try {
    check_face(vcrf::parse_bezier_json(text, "fuzz.json"));
  } catch (const vcrf::InputError&) {
  }
  return 0;
}
