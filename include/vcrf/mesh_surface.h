// A triangle mesh as a part surface: the mesh's upper envelope seen from +z, a height field over its
// XY bounds. The domain parameter is (x, y); a point is the highest hit of the vertical line there
// (a uniform XY bucket grid of the triangles with exact tests, behind a pimpl; docs/meshes.md,
// "Performance"). Samples lie on a regular XY grid, each on the mesh, with the
// triangle it lies on and its barycentric coordinates, and at the mesh's vertices; refinement moves on
// the triangles themselves,
// across facets, edges and vertices, so results converge to the exact contact with the mesh.
#pragma once

#include <memory>

#include "vcrf/part_surface.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

class MeshSurface final : public PartSurface {
 public:
  /// @throw InputError for an empty mesh or a spacing that is not a positive finite number.
  MeshSurface(TriangleMesh mesh, double spacing_mm);
  ~MeshSurface() override;

  [[nodiscard]] const SampleSet& samples() const override { return samples_; }
  [[nodiscard]] Box3 bounds() const override { return bounds_; }
  /// One face, parametrised by (x, y).
  [[nodiscard]] ParamDomain domain(int) const override { return domain_; }
  [[nodiscard]] ParamDomain domain() const { return domain_; }
  /// The highest point of the mesh above (x, y); z = -infinity where there is none (a hole, or off
  /// the mesh), which every planner cost treats as no surface. Thread-safe; its cost depends on the
  /// number of triangles in one bucket of the grid, not on the size of the mesh.
  [[nodiscard]] Vec3 point(const Vec2& xy) const;
  [[nodiscard]] Vec3 point(int, const Vec2& xy) const override { return point(xy); }
  /// point(xy)'s height where there is one.
  [[nodiscard]] std::optional<double> height_at(const Vec2& xy) const override;
  /// Meshes are not smooth: the planner takes P's limit from the rays.
  [[nodiscard]] std::optional<LocalShape> local_shape(int, const Vec2&) const override { return std::nullopt; }

  /// Descends over the triangles near `at`: every vertex, the minimum along every edge and inside every
  /// facet within about one edge length, moving to the best and repeating until nothing improves. Each
  /// edge and facet is searched at most once per call (its answer is kept for later rounds).
  /// With a `shape`, a facet's inside is taken in closed form where one applies (the axial touch's
  /// support point, the circular ray's first touch of the facet's plane).
  [[nodiscard]] SurfacePoint polish(const SurfacePoint& at, const PointCost& cost, double stop_mm,
                                    CostShape shape = {}) const override;

  /// Every vertex, the minimum along every edge and inside every facet within radius_mm of `at`; with
  /// an axial touch, only the facets and edges whose touch's bound (surface/axial_touch_bound.h) rises
  /// above the best found and above resolve_below's.
  [[nodiscard]] SurfacePoint lowest_near(const SurfacePoint& at, const PointCost& cost, double radius_mm,
                                         double stop_mm, CostShape shape = {},
                                         double resolve_below = std::numeric_limits<double>::infinity()) const override;

  [[nodiscard]] const TriangleMesh& mesh() const { return mesh_; }
  /// The triangle point(xy) lies on (the highest above (x, y)); -1 where there is none.
  [[nodiscard]] int triangle_under(const Vec2& xy) const;

 private:
  struct Tree;
  void add_vertex_samples();
  TriangleMesh mesh_;
  std::unique_ptr<Tree> tree_;
  SampleSet samples_;
  Box3 bounds_;
  ParamDomain domain_;
  double typical_edge_mm_ = 0;  // median edge length: the reach of one polishing round
};

}  // namespace vcrf
