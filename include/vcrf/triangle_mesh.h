// A triangle mesh as plain data: what importers produce, exporters write, and the mesh surface and
// the verifier read. Millimetres; triangles index into vertices, counter-clockwise seen from outside.
#pragma once

#include <array>
#include <vector>

#include "vcrf/geometry.h"

namespace vcrf {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  [[nodiscard]] Box3 bounds() const {
    Box3 box;
    for (const Vec3& v : vertices) box.extend(v);
    return box;
  }
};

}  // namespace vcrf
