// The one sample abstraction: points with normals and where they came from. Every surface source
// (evaluated parametric patches now, triangle meshes next) becomes a SampleSet that the planner fires
// rays from.
#pragma once

#include <array>
#include <vector>

#include "vcrf/geometry.h"

namespace vcrf {

struct SampleSet {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;  ///< unit, on the side the tool comes from (z >= 0)
  std::vector<Vec2> params;   ///< each sample's domain parameter: (u, v) on a patch, (x, y) on a mesh
  /// Each sample's face, for a surface of several faces; empty when every sample is on face 0.
  std::vector<int> faces;
  /// Where each mesh sample lies: its triangle and barycentric coordinates (empty for patches).
  std::vector<int> source_triangles;
  std::vector<Vec3> source_barycentric;
  /// Triangles over the samples (indices into points): the cells of a patch grid, two per cell.
  /// The shadow index is built over them, so a sample set of a mesh can use the mesh's own faces.
  std::vector<std::array<int, 3>> triangles;
  double spacing_mm = 0;  ///< typical distance between neighbouring samples

  [[nodiscard]] int size() const { return static_cast<int>(points.size()); }
  [[nodiscard]] int face_of(int k) const { return faces.empty() ? 0 : faces[k]; }
};

}  // namespace vcrf
