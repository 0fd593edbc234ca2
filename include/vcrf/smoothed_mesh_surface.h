// A mesh as the smooth surface it approximates: the planner's tilt then follows the part's curvature,
// not its facets (docs/meshes.md, "Exact or smooth"). Each vertex carries a quadric fitted to its
// 2-ring, z = z_v + g.d + d.H.d / 2 with d = (x, y) - (x_v, y_v); a point inside a triangle blends its
// three vertices' quadrics with the barycentric weights. The blend interpolates the vertices, lies
// within O(h^3) of a smooth surface the mesh samples, and has curvature within O(h) of it; it is C0
// across edges (slopes jump by O(h^2)) and a cubic inside each facet. Every planned position is
// finally moved along its axis to touch the mesh itself exactly (clearance_surface()).
#pragma once

#include <memory>

#include "vcrf/mesh_surface.h"
#include "vcrf/part_surface.h"

namespace vcrf {

class SmoothedMeshSurface final : public PartSurface {
 public:
  /// @throw InputError as MeshSurface does.
  SmoothedMeshSurface(TriangleMesh mesh, double spacing_mm);
  ~SmoothedMeshSurface() override;

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }
  [[nodiscard]] ParamDomain domain(int) const override { return exact_.domain(); }
  /// The blend of the quadrics of the triangle under (x, y); the mesh's own point where that triangle
  /// is vertical or has a vertex without a fit; z = -infinity off the mesh.
  [[nodiscard]] Vec3 point(const Vec2& xy) const;
  [[nodiscard]] Vec3 point(int, const Vec2& xy) const override { return point(xy); }
  /// The mesh's own height (the part itself, not its smooth model): where the part is.
  [[nodiscard]] std::optional<double> height_at(const Vec2& xy) const override { return exact_.height_at(xy); }
  /// The blend's derivatives, where point() uses it.
  [[nodiscard]] std::optional<LocalShape> local_shape(const Vec2& xy) const;
  [[nodiscard]] std::optional<LocalShape> local_shape(int, const Vec2& xy) const override { return local_shape(xy); }
  [[nodiscard]] const PartSurface* clearance_surface() const override { return &exact_; }

  [[nodiscard]] const MeshSurface& exact() const { return exact_; }

  /// The mesh's largest vertical distance from this model, mm, over ten points of every upper-envelope
  /// triangle (its centroid, edge midpoints and the points a third of the way along its edges; the
  /// model meets the mesh at the vertices). It bounds how far a smoothed plan's reported contact can
  /// stay off the tool (docs/meshes.md): `vcrf verify --contact-tolerance auto` accepts it.
  [[nodiscard]] double max_deviation_from_mesh() const;

 private:
  /// A vertex's fitted quadric: gradient (gx, gy) and Hessian (hxx, hxy, hyy) at the vertex.
  struct Quadric {
    double gx = 0, gy = 0, hxx = 0, hxy = 0, hyy = 0;
    bool fitted = false;
  };
  struct Blend;
  [[nodiscard]] std::optional<Blend> blend(const Vec2& xy) const;
  void fit_quadrics();

  MeshSurface exact_;
  std::vector<Quadric> quadrics_;  // per vertex of exact_.mesh()
  std::vector<bool> top_;          // per triangle: on the upper envelope
  SampleSet samples_;
  Box3 bounds_;
};

}  // namespace vcrf
