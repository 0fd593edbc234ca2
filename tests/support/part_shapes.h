// Test helpers for parts: a part of Bézier pieces (e.g. test::split_bezier's, support/nurbs_shapes.h,
// which are exactly the patch restricted to their parameter boxes, so the part is the same surface), a
// trimmed face, and a circular trimming loop.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/part.h"

namespace vcrf::test {

/// A part of these faces, untrimmed, labelled "sub-patch 1", "sub-patch 2", ...
inline Part part_of_patches(const std::vector<BezierPatch>& patches) {
  std::vector<PartFace> faces;
  for (std::size_t k = 0; k < patches.size(); ++k)
    faces.push_back(PartFace{std::make_shared<BezierPatch>(patches[k]), {}, "sub-patch " + std::to_string(k + 1)});
  return Part::of_faces("split", std::move(faces));
}

/// A part of one face with these trimming loops.
inline Part trimmed_part(const BezierPatch& patch, std::vector<ParamLoop> trim) {
  return Part::of_faces("trimmed", {PartFace{std::make_shared<BezierPatch>(patch), std::move(trim), "trimmed face"}});
}

/// A closed polygon of `n` vertices on the circle of `radius` about `centre`, in parameters.
inline ParamLoop circle_loop(const Vec2& centre, double radius, int n) {
  ParamLoop loop;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / n;
    loop.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return loop;
}

}  // namespace vcrf::test
