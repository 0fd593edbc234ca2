// The gouge verifier on a triangle mesh, exactly on its triangles. Per call: one CGAL AABB tree over
// the triangles (a primitive is a triangle index; its corners are read from the mesh, never copied).
// Per cut position: a branch and bound over the tree. Its boxes that meet the cube of half-side
// Ro + Ri around C are visited the most promising first, and a box or triangle is skipped as soon as
// its bound shows it cannot beat the deepest point found so far. Each triangle not skipped is sampled
// on a barycentric grid and its deepest few discrete local maxima are refined by a pattern search on
// the triangle, edges and corners included. The given contacts p1, p2 are measured against the mesh
// by the tree's exact point-triangle distance and against the tool surface. Nothing here uses the
// planner's rays, samples or mesh surface.
//
// The bounds. depth(X) = Ri - D(X) (verify/penetration.h), D the distance to the cutter's core set.
//  * Lipschitz: D is a distance to a set, so depth(X) <= depth(X0) + |X - X0|. Over a box with centre
//    M and half-diagonal r: max depth <= depth(M) + r; over a triangle with corners V_k and centroid
//    G: max depth <= depth(G) + max_k |V_k - G| (|X - G| is convex, so largest at a corner).
//  * Concavity: the major disk {rho <= Ro, h = 0} is convex and holds the major circle, so its distance
//    D_disk is convex and D_disk <= D for both cutters: depth <= f := Ri - D_disk, a concave function
//    with unit gradient g(X0) = -(X0 - Y) / |X0 - Y|, Y the disk point nearest X0. Hence
//    depth(X) <= f(X0) + g . (X - X0) for every X: over a triangle the largest at a corner, over a box
//    at the corner the signs of g pick. Near a tangent contact g is almost normal to the surface, so
//    this bound is much tighter than the Lipschitz one for small triangles. Each box and triangle
//    takes the smaller of the two.
//  * T sampled at X_ij = A + (i e1 + j e2) / n (i, j >= 0, i + j <= n), which cuts T into n^2 copies of
//    T / n with longest edge l = L / n:  max_T depth <= max_ij depth(X_ij) + l / sqrt(3),
//    since every point of a triangle lies within l / sqrt(3) of one of its corners (the circumradius
//    if no angle is obtuse, the largest angle being >= 60 degrees; at most l / 2 otherwise).
// Reach: the cutter solid lies within Ro + Ri of C, so only points within that distance can be inside
// it. The grid points within Ro + Ri + l / sqrt(3) of C are sampled, which leaves every point of T in
// reach within l / sqrt(3) of a sample; a triangle with no such sample is out of reach.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <boost/iterator/counting_iterator.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "verify/body_check.h"
#include "verify/depth_bound.h"
#include "verify/motion.h"
#include "verify/penetration.h"
#include "verify/report_building.h"
#include "vcrf/error.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kRefinedMaxima = 4;             // deepest discrete local maxima refined per triangle
constexpr double kFinalStepMm = 1e-9;         // pattern search stops below this step on the triangle
constexpr int kMaxSearchEvaluations = 20000;  // safety stop of one pattern search
constexpr int kMaxGridDivisions = 1 << 20;    // per triangle edge; beyond it the spacing grows
constexpr long long kMaxBoundPieces = 400000;  // pieces bounded per position before it gives up (undecided)
constexpr int kMaxPieceLevel = 40;             // subdivisions of a triangle (2^-40 of its edges)

// ---------------------------------------------------------------------------------------------- input
// The option and position rules are those of the Bézier verifier (verifier.cpp), word for word.

void check_mesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty())
    throw InputError("verify: the mesh has no triangles (" + std::to_string(mesh.vertices.size()) + " vertices)");
  if (mesh.triangles.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw InputError("verify: the mesh has more triangles than the verifier can index (" +
                     std::to_string(mesh.triangles.size()) + ")");
  const long long count = static_cast<long long>(mesh.vertices.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError("verify: mesh vertex " + std::to_string(v) + " " + verify::describe(mesh.vertices[v]) +
                       " is not finite");
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (const int corner : mesh.triangles[t])
      if (corner < 0 || corner >= count)
        throw InputError("verify: mesh triangle " + std::to_string(t) + " refers to vertex " + std::to_string(corner) +
                         ", but the mesh has " + std::to_string(count) + " vertices");
}

void check_inputs(const Toolpath& path, const TriangleMesh& mesh, const Cutter& cutter, const VerifyOptions& options) {
  verify::check_inputs(path, cutter, options);
  check_mesh(mesh);
}

// ------------------------------------------------------------------------------------- triangles

/// A triangle as a corner and two edge vectors: X(s, t) = a + s e1 + t e2, s, t >= 0, s + t <= 1.
struct Triangle {
  Vec3 a, e1, e2;
  double longest_edge;

  [[nodiscard]] Vec3 at(const Vec2& st) const { return a + st.x() * e1 + st.y() * e2; }
  [[nodiscard]] Vec3 centroid() const { return a + (e1 + e2) / 3; }
};

Triangle triangle_of(const TriangleMesh& mesh, int id) {
  const std::array<int, 3>& t = mesh.triangles[id];
  const Vec3& a = mesh.vertices[t[0]];
  const Vec3 e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
  return Triangle{a, e1, e2, std::max({e1.norm(), e2.norm(), (e2 - e1).norm()})};
}

/// The nearest point of the parameter triangle s, t >= 0, s + t <= 1 to (s, t): clamp to the
/// quadrant, then if beyond the hypotenuse drop onto it and clamp along it.
Vec2 onto_parameter_triangle(Vec2 st) {
  st = st.cwiseMax(0.0);
  if (st.x() + st.y() > 1) {
    const double s = std::clamp((st.x() - st.y() + 1) / 2, 0.0, 1.0);
    st = Vec2(s, 1 - s);
  }
  return st;
}

// ------------------------------------------------------------------------------------- CGAL tree

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_3;

CgalPoint to_cgal(const Vec3& p) { return CgalPoint(p.x(), p.y(), p.z()); }

/// An AABB-tree primitive that is one triangle of the mesh, by index (the tree's
/// AABBPrimitiveWithSharedData concept: the mesh is the shared data, the triangle is built on demand).
class MeshTrianglePrimitive {
 public:
  using Id = int;
  using Datum = Kernel::Triangle_3;
  using Point = CgalPoint;
  using Shared_data = const TriangleMesh*;

  MeshTrianglePrimitive() = default;
  MeshTrianglePrimitive(boost::counting_iterator<int> it, const TriangleMesh*) : id_(*it) {}

  [[nodiscard]] Id id() const { return id_; }
  [[nodiscard]] Datum datum(Shared_data mesh) const {
    const std::array<int, 3>& t = mesh->triangles[id_];
    return Datum(to_cgal(mesh->vertices[t[0]]), to_cgal(mesh->vertices[t[1]]), to_cgal(mesh->vertices[t[2]]));
  }
  [[nodiscard]] Point reference_point(Shared_data mesh) const {
    return to_cgal(mesh->vertices[mesh->triangles[id_][0]]);
  }
  static Shared_data construct_shared_data(const TriangleMesh* mesh) { return mesh; }

 private:
  Id id_ = 0;
};

using MeshAabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, MeshTrianglePrimitive>>;

/// The triangles of a mesh in a CGAL AABB tree: a bounded traversal for the triangles near the tool,
/// exact point-triangle distances for the contacts. Memory: one index and about one box per triangle.
class MeshIndex {
 public:
  explicit MeshIndex(const TriangleMesh& mesh)
      : tree_(boost::counting_iterator<int>(0), boost::counting_iterator<int>(static_cast<int>(mesh.triangles.size())),
              &mesh),
        any_mesh_point_(mesh.vertices[mesh.triangles[0][0]]) {
    // Distance queries get a hint (a point of the mesh) from the caller, so the tree's own k-d tree
    // of reference points, as large as the mesh, is never built.
    tree_.do_not_accelerate_distance_queries();
    tree_.build();
  }

  /// Runs a CGAL traversal with priority (children visited by decreasing priority, each only if the
  /// traversal traits accept its box; the traversal CGAL's own bounded Hausdorff distance uses).
  template <class TraversalTraits>
  void traverse_by_priority(const Vec3& query, TraversalTraits& traits) const {
    tree_.traversal_with_priority(query, traits);
  }

  /// Exact distance from p to the mesh; `hint` must be a point of the mesh (the nearer p, the faster).
  [[nodiscard]] double distance(const Vec3& p, const Vec3& hint) const {
    return std::sqrt(CGAL::to_double(tree_.squared_distance(to_cgal(p), to_cgal(hint))));
  }
  [[nodiscard]] const Vec3& any_mesh_point() const { return any_mesh_point_; }

 private:
  MeshAabbTree tree_;
  Vec3 any_mesh_point_;
};

// --------------------------------------------------------------------------------- local search

struct TriangleSearchResult {
  Vec2 st;
  double value;
  bool abandoned = false;
};

/// Compass search maximising f on the parameter triangle: poll the 8 neighbours (+-h, 0), (0, +-h),
/// (+-h, -+h), (+-h, +-h), each projected onto the triangle; move to the best that improves f, else
/// halve h. The directions include those of the three edges (1, 0), (0, 1), (1, -1), so at an edge or
/// a corner the poll still follows every feasible direction and the search ends at a constrained
/// local maximum to within the step. Stops when h < final_step (or after kMaxSearchEvaluations), or
/// when give_up(current point) says after a halving that the search cannot pay off (then `abandoned`).
template <class F, class GiveUp>
TriangleSearchResult maximise_on_triangle(F&& f, Vec2 start, double step, double final_step, GiveUp&& give_up) {
  static constexpr std::array<std::array<int, 2>, 8> kDirections{
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}, {1, 1}, {-1, -1}}};
  TriangleSearchResult best{onto_parameter_triangle(start), 0, false};
  best.value = f(best.st);
  int evaluations = 1;
  while (step >= final_step && evaluations < kMaxSearchEvaluations) {
    TriangleSearchResult poll_best = best;
    for (const auto& d : kDirections) {
      const Vec2 st = onto_parameter_triangle(best.st + step * Vec2(d[0], d[1]));
      if (st == best.st) continue;  // projected back onto the current point
      const double value = f(st);
      ++evaluations;
      if (value > poll_best.value) poll_best = TriangleSearchResult{st, value, false};
    }
    if (poll_best.value > best.value) {
      best = poll_best;
    } else {
      step *= 0.5;
      if (give_up(best.st)) {
        best.abandoned = true;
        break;
      }
    }
  }
  return best;
}

// ------------------------------------------------------------------------------ triangle sampling

/// Divisions n of each edge so that the grid's small triangles have edges <= spacing.
int grid_divisions(double longest_edge, double spacing) {
  const double n = std::ceil(longest_edge / spacing);
  return n < 1 ? 1 : n > kMaxGridDivisions ? kMaxGridDivisions : static_cast<int>(n);
}

/// The depth at the grid points X_ij of one triangle that lie within a ball, row by row (row j holds
/// i_lo(j) .. i_hi(j)), so that a grid neighbour is found in constant time. Buffers are reused from
/// triangle to triangle.
class TriangleSamples {
 public:
  struct Start {
    double depth;
    int i, j;
  };
  struct Starts {
    std::array<Start, kRefinedMaxima> start{};  // deepest first
    int count = 0;
  };

  /// Samples `tri` at its n-grid within `radius` of `centre`. Row j, X = R_j + i d with R_j = a + j/n e2
  /// and d = e1 / n, meets the ball where a i^2 + 2 b i + c <= 0: a = |d|^2, b = d.(R_j - centre),
  /// c = |R_j - centre|^2 - radius^2.
  template <class Depth>
  void sample(const Triangle& tri, int n, const Vec3& centre, double radius, Depth&& depth_at) {
    n_ = n;
    rows_.clear();
    depths_.clear();
    const Vec3 d = tri.e1 / n;
    const double a = d.squaredNorm();
    for (int j = 0; j <= n; ++j) {
      const Vec3 w = tri.a + (static_cast<double>(j) / n) * tri.e2 - centre;
      const double b = d.dot(w), c = w.squaredNorm() - radius * radius;
      const Row row = row_in_ball(a, b, c, n - j);
      rows_.push_back(row);
      for (int i = row.i_lo; i <= row.i_hi; ++i) depths_.push_back(depth_at(parameter(i, j)));
    }
  }

  [[nodiscard]] bool empty() const { return depths_.empty(); }
  [[nodiscard]] Vec2 parameter(int i, int j) const {
    return Vec2(static_cast<double>(i) / n_, static_cast<double>(j) / n_);
  }

  /// Up to kRefinedMaxima discrete local maxima (no sampled lattice neighbour deeper), deepest first.
  /// Each basin of the depth holds one, so the starts are spread over the basins, not crowded into the
  /// widest one.
  [[nodiscard]] Starts deepest_local_maxima() const {
    Starts best;
    for (int j = 0; j <= n_; ++j)
      for (int i = rows_[j].i_lo; i <= rows_[j].i_hi; ++i) {
        const double depth = depths_[rows_[j].first + i - rows_[j].i_lo];
        if (!is_local_maximum(i, j, depth)) continue;
        if (best.count == kRefinedMaxima && depth <= best.start[kRefinedMaxima - 1].depth) continue;
        int k = best.count < kRefinedMaxima ? best.count++ : kRefinedMaxima - 1;
        for (; k > 0 && best.start[k - 1].depth < depth; --k) best.start[k] = best.start[k - 1];
        best.start[k] = Start{depth, i, j};
      }
    return best;
  }

 private:
  struct Row {
    int first;       // index in depths_ of (i_lo, j)
    int i_lo, i_hi;  // sampled i of this row; empty if i_hi < i_lo
  };

  /// The i in [0, last] with a i^2 + 2 b i + c <= 0 (a == 0: the row is one point, all in or all out).
  [[nodiscard]] Row row_in_ball(double a, double b, double c, int last) const {
    const int first = static_cast<int>(depths_.size());
    const Row none{first, 0, -1};
    if (a == 0) return c <= 0 ? Row{first, 0, last} : none;
    const double disc = b * b - a * c;
    if (disc < 0) return none;
    const double root = std::sqrt(disc);
    const double lo = std::max(0.0, std::ceil((-b - root) / a));
    const double hi = std::min(static_cast<double>(last), std::floor((-b + root) / a));
    if (!(lo <= hi)) return none;
    return Row{first, static_cast<int>(lo), static_cast<int>(hi)};
  }

  /// The six lattice neighbours of (i, j): (i +- 1, j), (i, j +- 1), (i + 1, j - 1), (i - 1, j + 1).
  [[nodiscard]] bool is_local_maximum(int i, int j, double depth) const {
    static constexpr std::array<std::array<int, 2>, 6> kNeighbours{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, -1}, {-1, 1}}};
    for (const auto& nb : kNeighbours) {
      const int ni = i + nb[0], nj = j + nb[1];
      if (nj < 0 || nj > n_) continue;
      const Row& row = rows_[nj];
      if (ni < row.i_lo || ni > row.i_hi) continue;
      if (depths_[row.first + ni - row.i_lo] > depth) return false;
    }
    return true;
  }

  int n_ = 1;
  std::vector<Row> rows_;
  std::vector<double> depths_;
};

// ------------------------------------------------------------------------------ one position

/// The depth of a point inside the cutter at one tool position, and upper bounds of it over a box or a
/// triangle (see the bounds above).
class PositionDepth {
 public:
  PositionDepth(const Cutter& cutter, const Vec3& centre, const Vec3& axis)
      : cutter_(cutter), centre_(centre), axis_(axis) {}

  [[nodiscard]] double depth(const Vec3& x) const { return verify::penetration_depth(cutter_, centre_, axis_, x); }

  [[nodiscard]] double bound_over_box(const Vec3& lo, const Vec3& hi) const {
    const Vec3 mid = (lo + hi) / 2, half = (hi - lo) / 2;
    const double lipschitz = depth(mid) + half.norm();
    const Tangent t = disk_tangent(mid);
    return std::min(lipschitz, t.value + t.gradient.cwiseAbs().dot(half));
  }

  /// Both bounds taken at the point x0 (any point; the centroid bounds a whole triangle best).
  [[nodiscard]] double bound_over_triangle(const Triangle& tri, const Vec3& x0) const {
    const Vec3 to_a = tri.a - x0, to_b = to_a + tri.e1, to_c = to_a + tri.e2;
    const double lipschitz = depth(x0) + std::max({to_a.norm(), to_b.norm(), to_c.norm()});
    const Tangent t = disk_tangent(x0);
    return std::min(lipschitz, t.value + std::max({t.gradient.dot(to_a), t.gradient.dot(to_b), t.gradient.dot(to_c)}));
  }

 private:
  struct Tangent {
    double value;   // f(X0) = Ri - D_disk(X0)
    Vec3 gradient;  // of f at X0; zero on the disk itself, where f = Ri is its maximum
  };

  /// Y = C + radial part of X - C, pulled in to length Ro if longer; f = Ri - |X - Y|.
  [[nodiscard]] Tangent disk_tangent(const Vec3& x) const {
    const Vec3 d = x - centre_;
    const Vec3 radial = d - d.dot(axis_) * axis_;
    const double rho = radial.norm();
    const Vec3 y = centre_ + (rho > cutter_.ro ? (cutter_.ro / rho) * radial : radial);
    const Vec3 away = x - y;
    const double distance = away.norm();
    if (distance == 0) return Tangent{cutter_.ri, Vec3::Zero()};
    return Tangent{cutter_.ri - distance, -away / distance};
  }

  const Cutter& cutter_;
  Vec3 centre_, axis_;
};

/// A piece of a triangle in the exhaustive search: its corners, its depth bound, its subdivisions.
struct Piece {
  Vec3 v[3];
  double bound;
  int level;
};

struct Deepest {
  double depth = -kInf;  // -inf until a triangle in reach is sampled
  Vec3 point{0, 0, 0};
};

bool boxes_overlap(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
  return a.xmin() <= b.xmax() && b.xmin() <= a.xmax() && a.ymin() <= b.ymax() && b.ymin() <= a.ymax() &&
         a.zmin() <= b.zmax() && b.zmin() <= a.zmax();
}

/// Traversal traits for MeshIndex::traverse_by_priority (CGAL's traits concept for a traversal with
/// priority): a box of the tree is entered if it meets the reach cube and its depth bound beats the
/// deepest point so far, the box with the larger bound first; every triangle reached is handed to
/// `consider(id)`, which applies the triangle's own bounds.
template <class ConsiderTriangle>
class BoundedTraversal {
 public:
  using Priority = double;

  /// `discarded` (if given) gets the largest bound of a box left out for its bound.
  BoundedTraversal(const Cutter& cutter, const Vec3& centre, const PositionDepth& tool, const Deepest& deepest,
                   ConsiderTriangle& consider, double* discarded = nullptr)
      : tool_(tool), deepest_(deepest), consider_(consider), discarded_(discarded) {
    const double reach = verify::cutter_reach(cutter);
    reach_box_ = CGAL::Bbox_3(centre.x() - reach, centre.y() - reach, centre.z() - reach, centre.x() + reach,
                              centre.y() + reach, centre.z() + reach);
  }

  [[nodiscard]] bool go_further() const { return true; }

  template <class Node>
  [[nodiscard]] std::pair<bool, Priority> do_intersect_with_priority(const Vec3&, const Node& node) const {
    const CGAL::Bbox_3& box = node.bbox();
    if (!boxes_overlap(box, reach_box_)) return {false, -kInf};
    const Vec3 lo(box.xmin(), box.ymin(), box.zmin()), hi(box.xmax(), box.ymax(), box.zmax());
    const double bound = tool_.bound_over_box(lo, hi);
    if (bound <= deepest_.depth && discarded_) *discarded_ = std::max(*discarded_, bound);
    return {bound > deepest_.depth, bound};
  }

  /// Whether the box meets the reach cube, without the depth bound: CGAL calls this for a node of two
  /// triangles (which `consider` bounds one by one) and, in debug builds, to check that a parent holds
  /// its accepted children, which the depth bound, not monotone down the tree, need not satisfy.
  template <class Node>
  [[nodiscard]] bool do_intersect(const Vec3&, const Node& node) const {
    return boxes_overlap(node.bbox(), reach_box_);
  }

  void intersection(const Vec3&, const MeshTrianglePrimitive& primitive) { consider_(primitive.id(), reach_box_); }

 private:
  const PositionDepth& tool_;
  const Deepest& deepest_;
  ConsiderTriangle& consider_;
  double* discarded_;
  CGAL::Bbox_3 reach_box_;
};

/// Checks cut positions against one mesh and cutter; owns the per-call tree and buffers.
class PositionVerifier {
 public:
  PositionVerifier(const TriangleMesh& mesh, const Cutter& cutter, const VerifyOptions& options)
      : mesh_(mesh), cutter_(cutter), options_(options), index_(mesh) {}

  PositionCheck check(const ToolPosition& pos, int position) {
    PositionCheck out;
    out.position = position;
    out.pass = pos.pass;
    out.index = pos.index;
    const Vec3 centre = pos.tip + cutter_.ri * pos.axis;
    Deepest deepest = find_deepest_point(centre, pos.axis);
    bound_deepest(centre, pos.axis, deepest, out);
    out.max_penetration_mm = deepest.depth;
    out.worst_point = deepest.point;
    const Vec3& hint = deepest.depth > -kInf ? deepest.point : index_.any_mesh_point();
    if (pos.p1) measure_contact(*pos.p1, centre, pos.axis, hint, out.p1_surface_mm, out.p1_tool_mm);
    if (pos.p2) measure_contact(*pos.p2, centre, pos.axis, hint, out.p2_surface_mm, out.p2_tool_mm);
    verify::settle_verdict(pos, options_, out);
    return out;
  }

  /// The deepest mesh point inside the cutter at a pose of the motion (the same search as for a
  /// position).
  verify::PoseDepth depth_of_pose(const Vec3& tip, const Vec3& axis) {
    const Deepest deepest = find_deepest_point(tip + cutter_.ri * axis, axis);
    return verify::PoseDepth{deepest.depth, deepest.point, -1};
  }

 private:
  /// Branch and bound over the tree: every triangle meeting the reach cube whose bounds could still
  /// beat the deepest point found so far is searched.
  Deepest find_deepest_point(const Vec3& centre, const Vec3& axis) {
    Deepest deepest;
    const PositionDepth tool(cutter_, centre, axis);
    auto consider = [&](int id, const CGAL::Bbox_3& reach_box) {
      const Triangle tri = triangle_of(mesh_, id);
      if (boxes_overlap(bbox_of(tri), reach_box) && tool.bound_over_triangle(tri, tri.centroid()) > deepest.depth)
        search_triangle(tri, tool, centre, deepest);
    };
    BoundedTraversal<decltype(consider)> traversal(cutter_, centre, tool, deepest, consider);
    index_.traverse_by_priority(centre, traversal);
    return deepest;
  }

  static CGAL::Bbox_3 bbox_of(const Triangle& tri) {
    const Vec3 b = tri.a + tri.e1, c = tri.a + tri.e2;
    const Vec3 lo = tri.a.cwiseMin(b).cwiseMin(c), hi = tri.a.cwiseMax(b).cwiseMax(c);
    return CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  }

  /// The exhaustive search (docs/verifier.md, "Exhaustive search", on meshes): the tree is walked
  /// again, now leaving out only the boxes and triangles whose bound is at most the threshold (the
  /// deepest found plus the slack; while the deepest is within the tolerance and that would reach past
  /// it, the tolerance), and every triangle left is cut into four by its edges' midpoints, again and
  /// again, until each piece's bound (the Lipschitz and tangent-plane bounds of the tree, and the
  /// second-order one of a flat piece: verify/depth_bound.h) is at most the threshold. Centroids of
  /// the pieces in reach improve `best`. Records the bound proved (of every point within reach) and
  /// the pieces bounded in `out`.
  void bound_deepest(const Vec3& centre, const Vec3& axis, Deepest& best, PositionCheck& out) {
    const double slack = verify::depth_bound_slack(options_);
    const double tolerance = options_.tolerance_mm;
    const double reach = verify::cutter_reach(cutter_);
    const PositionDepth tool(cutter_, centre, axis);
    // The threshold comes from the deepest point within reach; while there is none, from the deepest
    // evaluated at all (shallower than 0: beyond reach), so that a position with nothing in reach is
    // settled at once. Pieces wholly beyond reach are left out (their points are not the position's).
    double top = best.depth;
    const auto threshold = [&] {
      const double level = best.depth > -kInf ? best.depth : top;
      return level <= tolerance && level + slack > tolerance ? tolerance : level + slack;
    };
    const auto beyond_reach = [&](const Piece& piece, const Vec3& g) {
      double radius = 0;
      for (const Vec3& v : piece.v) radius = std::max(radius, (v - g).norm());
      return (g - centre).norm() - radius > reach;
    };
    Deepest bar{threshold(), best.point};  // what the traversal prunes against
    double proved = best.depth;            // the largest bound of anything left out
    long long bounded = 0;
    const auto bound_piece = [&](const Piece& piece, const Vec3& g) {
      const Triangle tri{piece.v[0], piece.v[1] - piece.v[0], piece.v[2] - piece.v[0], 0};
      double bound = tool.bound_over_triangle(tri, g);
      if (bound > threshold())
        bound = std::min(bound, verify::second_order_bound_over_triangle(
                                    cutter_, verify::core_point(cutter_, centre, axis, g), g, piece.v));
      return bound;
    };
    // Evaluates a piece at its centroid (the deepest found may improve) and stacks it with its bound;
    // a piece wholly beyond reach is left out.
    const auto stack_piece = [&](Piece piece) {
      const Vec3 g = (piece.v[0] + piece.v[1] + piece.v[2]) / 3;
      if (beyond_reach(piece, g)) return;
      const double depth = tool.depth(g);
      top = std::max(top, depth);
      if (depth > best.depth && (g - centre).norm() <= reach) best = Deepest{depth, g};
      piece.bound = bound_piece(piece, g);
      ++bounded;
      pieces_.push_back(piece);
    };
    auto consider = [&](int id, const CGAL::Bbox_3& reach_box) {
      const Triangle tri = triangle_of(mesh_, id);
      if (!boxes_overlap(bbox_of(tri), reach_box)) return;  // no point within reach: depth < 0 there
      pieces_.clear();
      stack_piece(Piece{{tri.a, tri.a + tri.e1, tri.a + tri.e2}, 0, 0});
      while (!pieces_.empty()) {
        const Piece piece = pieces_.back();
        pieces_.pop_back();
        if (piece.bound <= threshold()) {
          proved = std::max(proved, piece.bound);
          continue;
        }
        if (bounded >= kMaxBoundPieces || piece.level >= kMaxPieceLevel) {
          proved = std::max(proved, piece.bound);  // given up: the bound stays as it is
          continue;
        }
        const Vec3 &a = piece.v[0], &b = piece.v[1], &c = piece.v[2];
        const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
        const int level = piece.level + 1;
        stack_piece(Piece{{a, ab, ca}, 0, level});
        stack_piece(Piece{{ab, b, bc}, 0, level});
        stack_piece(Piece{{ca, bc, c}, 0, level});
        stack_piece(Piece{{bc, ca, ab}, 0, level});
      }
      bar.depth = threshold();
    };
    double discarded = -kInf;
    BoundedTraversal<decltype(consider)> traversal(cutter_, centre, tool, bar, consider, &discarded);
    index_.traverse_by_priority(centre, traversal);
    proved = std::max(proved, discarded);
    out.depth_bound_mm = best.depth > -kInf ? std::max(proved, best.depth) : proved;
    out.bound_cells = bounded;
  }

  /// Samples the part of `tri` in reach, then refines its deepest local maxima that could still beat
  /// `deepest` (a sample's neighbourhood is at most `cover` deeper than the sample). A search that
  /// finds, from where it stands, that no point of the triangle can beat `deepest` ends the triangle.
  void search_triangle(const Triangle& tri, const PositionDepth& tool, const Vec3& centre, Deepest& deepest) {
    const int n = grid_divisions(tri.longest_edge, options_.sample_spacing_mm);
    const double cover = tri.longest_edge / n / std::sqrt(3.0);
    auto depth_at = [&](const Vec2& st) { return tool.depth(tri.at(st)); };
    auto hopeless = [&](const Vec2& st) { return tool.bound_over_triangle(tri, tri.at(st)) <= deepest.depth; };
    samples_.sample(tri, n, centre, verify::cutter_reach(cutter_) + cover, depth_at);
    if (samples_.empty()) return;  // out of reach
    const TriangleSamples::Starts starts = samples_.deepest_local_maxima();
    const double final_step = kFinalStepMm / std::max(tri.longest_edge, kFinalStepMm);
    for (int k = 0; k < starts.count; ++k) {
      const TriangleSamples::Start& start = starts.start[k];
      if (start.depth + cover <= deepest.depth) break;
      const TriangleSearchResult r =
          maximise_on_triangle(depth_at, samples_.parameter(start.i, start.j), 1.0 / n, final_step, hopeless);
      if (r.abandoned) return;
      if (r.value > deepest.depth) deepest = Deepest{r.value, tri.at(r.st)};
    }
  }

  void measure_contact(const Vec3& p, const Vec3& centre, const Vec3& axis, const Vec3& hint, double& to_surface,
                       double& to_tool) const {
    to_surface = index_.distance(p, hint);
    to_tool = verify::distance_to_tool_surface(cutter_, centre, axis, p);
  }

  const TriangleMesh& mesh_;
  const Cutter& cutter_;
  const VerifyOptions& options_;
  MeshIndex index_;
  TriangleSamples samples_;  // reused for every triangle
  std::vector<Piece> pieces_;  // the exhaustive search's stack, reused for every triangle
};

/// The highest z of any triangle's corner: no point of the mesh is higher.
double highest_vertex_z(const TriangleMesh& mesh) {
  double top = -kInf;
  for (const std::array<int, 3>& t : mesh.triangles)
    for (const int corner : t) top = std::max(top, mesh.vertices[corner].z());
  return top;
}

}  // namespace

VerifyReport verify_toolpath(const Toolpath& path, const TriangleMesh& mesh, const Cutter& cutter,
                             const VerifyOptions& options) {
  check_inputs(path, mesh, cutter, options);
  options.body.validate(cutter);
  PositionVerifier verifier(mesh, cutter, options);
  VerifyReport report;
  report.grid_u = static_cast<int>(mesh.triangles.size());
  report.grid_v = 0;
  report.second_order_bound = true;  // every position searched exhaustively (bound_deepest)
  verify::check_toolpath(
      path, cutter, options, highest_vertex_z(mesh),
      [&](const ToolPosition& pos, int i) { return verifier.check(pos, i); },
      [&](const Vec3& tip, const Vec3& axis) { return verifier.depth_of_pose(tip, axis); }, report);
  verify::check_tool_body(path, cutter, options,
                          verify::BodyPoints(verify::mesh_body_points(mesh, options.sample_spacing_mm),
                                             options.sample_spacing_mm),
                          report);
  return report;
}

}  // namespace vcrf
