#include "sampling/shadow_index.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>

namespace vcrf {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 to_cgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

struct ShadowIndex::Tree {
  std::vector<Triangle> triangles;
  AabbTree tree;
  double z_low = 0, z_high = 0;
};

ShadowIndex::ShadowIndex(const SampleSet& samples) : samples_(samples), tree_(std::make_unique<Tree>()) {
  tree_->triangles.reserve(samples.triangles.size());
  Box3 box;
  for (const Vec3& p : samples.points) box.extend(p);
  for (const auto& t : samples.triangles)
    tree_->triangles.emplace_back(to_cgal(samples.points[t[0]]), to_cgal(samples.points[t[1]]),
                                  to_cgal(samples.points[t[2]]));
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
  tree_->z_low = box.min.z() - 1;
  tree_->z_high = box.max.z() + 1;
}

ShadowIndex::~ShadowIndex() = default;

void ShadowIndex::samples_within(const Vec2& centre, double radius, std::vector<int>& out) const {
  out.clear();
  if (tree_->triangles.empty()) return;
  // The prism over the disk is bounded by the box over its square; cells touching the box hold every
  // sample in the disk (each sample is a corner of the cells around it).
  const Kernel::Iso_cuboid_3 box(centre.x() - radius, centre.y() - radius, tree_->z_low, centre.x() + radius,
                                 centre.y() + radius, tree_->z_high);
  std::vector<Primitive::Id> hits;
  tree_->tree.all_intersected_primitives(box, std::back_inserter(hits));
  const double r2 = radius * radius;
  for (const auto& id : hits) {
    const auto& tri = samples_.triangles[static_cast<size_t>(id - tree_->triangles.cbegin())];
    for (int v : tri) {
      const Vec3& p = samples_.points[v];
      if ((p.head<2>() - centre).squaredNorm() <= r2) out.push_back(v);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace vcrf
