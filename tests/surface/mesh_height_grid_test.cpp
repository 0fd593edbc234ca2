// The XY bucket grid behind MeshSurface::point against its oracle, a CGAL AABB-tree ray cast from
// above (what point() did before): random points, vertices, edges, off the mesh, several layers,
// overhangs and vertical triangles.
#include <gtest/gtest.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "support/grid_mesh.h"
#include "surface/mesh_height_grid.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/tessellate.h"

namespace vcrf {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

/// The oracle: the first hit of a downward vertical ray from above the mesh (the top of a vertical
/// triangle along the ray).
class RayCast {
 public:
  explicit RayCast(const TriangleMesh& m) {
    for (const auto& t : m.triangles) {
      const auto cg = [&](int v) { return Kernel::Point_3(m.vertices[v].x(), m.vertices[v].y(), m.vertices[v].z()); };
      triangles_.emplace_back(cg(t[0]), cg(t[1]), cg(t[2]));
    }
    tree_.insert(triangles_.cbegin(), triangles_.cend());
    tree_.build();
    z_start_ = m.bounds().max.z() + 1;
  }
  [[nodiscard]] std::optional<double> top(double x, double y) const {
    const Kernel::Ray_3 down(Kernel::Point_3(x, y, z_start_), Kernel::Direction_3(0, 0, -1));
    const auto hit = tree_.first_intersection(down);
    if (!hit) return std::nullopt;
    if (const auto* p = boost::get<Kernel::Point_3>(&hit->first)) return p->z();
    const auto& s = boost::get<Kernel::Segment_3>(hit->first);
    return std::max(s.source().z(), s.target().z());
  }

 private:
  std::vector<Triangle> triangles_;
  AabbTree tree_;
  double z_start_ = 0;
};

/// Grid and ray cast agree at (x, y): both miss, or both hit at the same height (to round-off), and the
/// grid's triangle holds the point it returns.
void expect_agree(const TriangleMesh& m, const MeshHeightGrid& grid, const RayCast& ray, double x, double y) {
  const auto got = grid.top(x, y);
  const auto want = ray.top(x, y);
  ASSERT_EQ(got.has_value(), want.has_value()) << "at " << x << ", " << y;
  if (!got) return;
  EXPECT_NEAR(got->p.x(), x, 1e-12 * (1 + std::abs(x)));
  EXPECT_NEAR(got->p.y(), y, 1e-12 * (1 + std::abs(y)));
  EXPECT_NEAR(got->p.z(), *want, 1e-9 * (1 + std::abs(*want))) << "at " << x << ", " << y;
  ASSERT_GE(got->triangle, 0);
  const auto& t = m.triangles[got->triangle];
  double zmin = INFINITY, zmax = -INFINITY;
  for (int v : t) zmin = std::min(zmin, m.vertices[v].z()), zmax = std::max(zmax, m.vertices[v].z());
  EXPECT_GE(got->p.z(), zmin - 1e-12 * (1 + std::abs(zmin)));
  EXPECT_LE(got->p.z(), zmax + 1e-12 * (1 + std::abs(zmax)));
}

void expect_agree_everywhere(const TriangleMesh& m, int random_points, unsigned seed) {
  const MeshHeightGrid grid(m);
  const RayCast ray(m);
  const Box3 box = m.bounds();
  const Vec3 margin = 0.1 * (box.max - box.min) + Vec3::Constant(1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int k = 0; k < random_points; ++k) {
    const Vec3 p = box.min - margin + (box.max - box.min + 2 * margin).cwiseProduct(Vec3(u01(rng), u01(rng), 0));
    expect_agree(m, grid, ray, p.x(), p.y());
  }
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3 &a = m.vertices[t[k]], &b = m.vertices[t[(k + 1) % 3]];
      expect_agree(m, grid, ray, a.x(), a.y());                              // on a vertex
      const Vec3 mid = 0.5 * (a + b), along = a + u01(rng) * (b - a);
      expect_agree(m, grid, ray, mid.x(), mid.y());                          // on an edge
      expect_agree(m, grid, ray, along.x(), along.y());
    }
}

using test::add_sheet;

TEST(MeshHeightGrid, AgreesWithTheRayCastOnAPaperSurfaceMesh) {
  expect_agree_everywhere(tessellate(paper_surface("saddle"), 30, 30), 20000, 1);
}

TEST(MeshHeightGrid, OnAPlaneWithExactCoordinatesEveryVertexAndEdgePointIsHit) {
  // Integer vertices and half-integer edge points are exact in floating point: a query on a shared
  // edge or vertex must find the plane, never fall through a crack between two triangles.
  TriangleMesh m;
  add_sheet(m, [](double x, double y) { return 0.25 * x - 0.5 * y + 3; }, 0, 16, 0, 16, 16);
  const MeshHeightGrid grid(m);
  for (int i = 0; i <= 32; ++i)
    for (int j = 0; j <= 32; ++j) {
      const double x = 0.5 * i, y = 0.5 * j;
      const auto hit = grid.top(x, y);
      ASSERT_TRUE(hit.has_value()) << x << ", " << y;
      EXPECT_NEAR(hit->p.z(), 0.25 * x - 0.5 * y + 3, 1e-14);
    }
  EXPECT_FALSE(grid.top(-1e-12, 3).has_value());
  EXPECT_FALSE(grid.top(3, 16 + 1e-12).has_value());
  EXPECT_FALSE(grid.top(NAN, 3).has_value());
}

TEST(MeshHeightGrid, TheHighestOfSeveralLayersWins) {
  // Three sheets over overlapping squares (a low wide one, a wavy middle one, a small high tilted one),
  // and a closed box's top and bottom faces: the answer is always the highest layer over the point.
  TriangleMesh m;
  add_sheet(m, [](double, double) { return 0.0; }, -20, 20, -20, 20, 9);
  add_sheet(m, [](double x, double y) { return 5 + std::sin(x) * std::cos(y); }, -10, 15, -12, 8, 13);
  add_sheet(m, [](double x, double y) { return 8 + 0.3 * x + 0.1 * y; }, 0, 6, -3, 3, 4);
  add_sheet(m, [](double, double) { return 3.0; }, -18, -12, -18, -12, 3);
  add_sheet(m, [](double, double) { return 4.0; }, -18, -12, -18, -12, 2);
  expect_agree_everywhere(m, 20000, 2);
  const MeshHeightGrid grid(m);
  EXPECT_NEAR(grid.top(3, 0)->p.z(), 8.9, 1e-12);
  EXPECT_NEAR(grid.top(-15, -15)->p.z(), 4, 1e-12);
  EXPECT_NEAR(grid.top(-19, 19)->p.z(), 0, 1e-12);
}

TEST(MeshHeightGrid, AnOverhangAndVerticalWallsGiveTheirTop) {
  // A ledge sticking out over a lower floor, joined to it by a vertical wall, and a free-standing vertical
  // triangle: over the wall's foot the wall's top is the answer; under the ledge the ledge is.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0},       // floor
                {4, 0, 6}, {12, 0, 5}, {12, 10, 5}, {4, 10, 6},       // ledge, over the floor's right part
                {4, 0, 0}, {4, 10, 0},                                // the wall's foot, on the floor
                {2, 2, 1}, {2, 8, 1}, {2, 5, 9}};                     // a vertical triangle in x = 2
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {8, 9, 7}, {8, 7, 4}, {10, 11, 12}};
  expect_agree_everywhere(m, 20000, 3);
  const MeshHeightGrid grid(m);
  EXPECT_NEAR(grid.top(8, 5)->p.z(), 5.5, 1e-12);   // the ledge over the floor
  EXPECT_NEAR(grid.top(4, 5)->p.z(), 6, 1e-12);     // the wall's top edge
  EXPECT_NEAR(grid.top(2, 5)->p.z(), 9, 1e-12);     // the vertical triangle's apex
  EXPECT_NEAR(grid.top(2, 3)->p.z(), 1 + 8.0 / 3, 1e-12);
  EXPECT_NEAR(grid.top(1, 5)->p.z(), 0, 1e-12);     // the floor
  EXPECT_FALSE(grid.top(11, 11).has_value());       // beyond the floor, past the ledge's end
}

TEST(MeshHeightGrid, LongThinTrianglesKeepTheGridSmall) {
  // A fan of 2000 slivers from one corner across the whole square overlaps every bucket of a fine grid;
  // the grid coarsens so that its entries stay a bounded multiple of the triangles.
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, 0);
  const int n = 2000;
  for (int k = 0; k <= n; ++k) {
    const double a = 0.5 * std::numbers::pi * k / n;
    m.vertices.emplace_back(100 * std::cos(a), 100 * std::sin(a), std::sin(3 * a));
  }
  for (int k = 0; k < n; ++k) m.triangles.push_back({0, k + 1, k + 2});
  const MeshHeightGrid grid(m);
  EXPECT_LE(grid.entries_per_triangle(), 16);
  expect_agree_everywhere(m, 5000, 4);
}

// The triangles meeting a box (what polishing examines) against CGAL's exact triangle-box test, on a
// paper-surface mesh, a mesh of layers with vertical walls, and boxes that reach off the mesh.
TEST(MeshHeightGrid, TheTrianglesMeetingABoxAreThoseCgalFindsExactly) {
  const TriangleMesh paper = tessellate(paper_surface("saddle"), 40, 40);
  const TriangleMesh walls = test::grid_mesh([](double x, double y) { return std::floor(x / 7) * 3 + 0.1 * y; }, 0, 50, 0, 40, 25);
  for (const TriangleMesh* m : {&paper, &walls}) {
    const MeshHeightGrid grid(*m);
    const Box3 bounds = m->bounds();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> t(-0.1, 1.1), size(0.05, 6);
    std::vector<int> got;
    int non_empty = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Vec3 c(bounds.min.x() + t(rng) * (bounds.max.x() - bounds.min.x()),
                   bounds.min.y() + t(rng) * (bounds.max.y() - bounds.min.y()),
                   bounds.min.z() + t(rng) * (bounds.max.z() - bounds.min.z()));
      const Vec3 h(size(rng), size(rng), size(rng));
      grid.triangles_meeting(Box3{c - h, c + h}, got);
      std::vector<int> want;
      const Kernel::Iso_cuboid_3 box(c.x() - h.x(), c.y() - h.y(), c.z() - h.z(), c.x() + h.x(), c.y() + h.y(), c.z() + h.z());
      for (size_t k = 0; k < m->triangles.size(); ++k) {
        const auto cg = [&](int v) { return Kernel::Point_3(m->vertices[v].x(), m->vertices[v].y(), m->vertices[v].z()); };
        const auto& tr = m->triangles[k];
        if (CGAL::do_intersect(Triangle(cg(tr[0]), cg(tr[1]), cg(tr[2])), box)) want.push_back(static_cast<int>(k));
      }
      ASSERT_EQ(got, want) << "box centre " << c.transpose() << " half " << h.transpose();
      non_empty += !want.empty();
    }
    EXPECT_GT(non_empty, 50);
  }
}

// A block passed over takes its triangles with it, so each block's cylinder must hold every triangle
// listed in its buckets: a point of a triangle keeps its block when blocks are passed over unless their
// cylinder holds the point, and the triangle is then found (fails with the cylinders made narrower).
TEST(MeshHeightGrid, EveryTriangleOfABlockLiesInItsCylinder) {
  const TriangleMesh paper = tessellate(paper_surface("saddle"), 60, 60);
  const TriangleMesh walls = test::grid_mesh([](double x, double y) { return std::floor(x / 7) * 3 + 0.1 * y; }, 0, 50, 0, 40, 40);
  for (const TriangleMesh* m : {&paper, &walls}) {
    const MeshHeightGrid grid(*m);
    std::mt19937 rng(17);
    std::uniform_int_distribution<size_t> pick(0, m->triangles.size() - 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<int> got;
    for (int trial = 0; trial < 2000; ++trial) {
      const size_t k = pick(rng);
      const auto& t = m->triangles[k];
      double s = u(rng), w = u(rng);
      if (s + w > 1) s = 1 - s, w = 1 - w;
      const Vec3 p = m->vertices[t[0]] + s * (m->vertices[t[1]] - m->vertices[t[0]]) + w * (m->vertices[t[2]] - m->vertices[t[0]]);
      const auto holds_p = [&](const MeshHeightGrid::Block& b) {
        const Vec3 d = p - b.centre;
        const double h = d.dot(b.normal);
        return std::abs(h) <= b.thickness && (d - h * b.normal).norm() <= b.radius;
      };
      grid.triangles_meeting_if(Box3{p - Vec3::Constant(1e-9), p + Vec3::Constant(1e-9)},
                                [&](const MeshHeightGrid::Block& b) { return !holds_p(b); }, [](int) { return true; }, got);
      ASSERT_TRUE(std::find(got.begin(), got.end(), static_cast<int>(k)) != got.end())
          << "triangle " << k << " at " << p.transpose();
    }
  }
}

// The grid's memory a triangle, beyond the mesh (issue 13: well under 100 B): at most 16 entries of
// 4 bytes and a bucket start for every two triangles by construction; on a regular mesh a triangle's
// box overlaps 2 to 4 buckets.
TEST(MeshHeightGrid, ItsMemoryATriangleIsBounded) {
  const TriangleMesh mesh = tessellate(paper_surface("convex"), 300, 300);
  const MeshHeightGrid grid(mesh);
  const double per_triangle = double(grid.memory_bytes()) / double(mesh.triangles.size());
  RecordProperty("bytes_per_triangle", std::to_string(per_triangle));
  EXPECT_LE(per_triangle, 4 * 16 + 4 / 2.0 + 1);
  EXPECT_LE(per_triangle, 24) << "a regular mesh: 2 to 4 entries a triangle";
  EXPECT_GE(per_triangle, 4);
}

}  // namespace
}  // namespace vcrf
