#include "vcrf/mesh_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <unordered_map>

#include "planner/local_search.h"
#include "rays/vertical_ray.h"
#include "surface/axial_touch_bound.h"
#include "surface/facet_turn_contact.h"
#include "surface/hull_support.h"
#include "surface/line_minimum.h"
#include "surface/mesh_height_grid.h"
#include "vcrf/error.h"
#include "iteration_limits.h"

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Meshes whose typical edge is at least this many sample spacings get their vertices as samples too.
constexpr double kVertexSamplesFromEdge = 0.5;
/// Polishing rounds at most, each reaching about one typical edge from the current best point.
constexpr int kMaxPolishRounds = 16;
/// A facet search ends once its moves gain less than this (in the cost's units, mm or radians): far
/// below any tolerance, it stops the crawl along the facet's edges that its walls would cause.
constexpr double kFacetSettle = 1e-11;

/// Largest sample grid, per direction: keeps a mistyped spacing from eating memory.
constexpr int kMaxSamplesPerDirection = 20001;

}  // namespace

struct MeshSurface::Tree {
  explicit Tree(const TriangleMesh& mesh) : grid(mesh) {}
  /// Answers point(), places the samples, and gives polishing the triangles near a point and the facet
  /// under it: exact, and far cheaper than a ray cast or a box query in an AABB tree.
  MeshHeightGrid grid;
};

MeshSurface::MeshSurface(TriangleMesh mesh, double spacing_mm) : mesh_(std::move(mesh)) {
  if (mesh_.triangles.empty()) throw InputError("the mesh has no triangles");
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("sample spacing must be a positive number of mm, got " + std::to_string(spacing_mm));
  tree_ = std::make_unique<Tree>(mesh_);
  const Box3 box = mesh_.bounds();

  const Vec2 lo = box.min.head<2>(), hi = box.max.head<2>();
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(spacing_mm));
  // Capped in floating point: a huge part over a tiny spacing must not overflow the int.
  const int nx = static_cast<int>(std::min<double>(kMaxSamplesPerDirection, std::ceil(size.x() / spacing_mm) + 1));
  const int ny = static_cast<int>(std::min<double>(kMaxSamplesPerDirection, std::ceil(size.y() / spacing_mm) + 1));
  const Vec2 cell(size.x() / (nx - 1), size.y() / (ny - 1));
  // Grid index of every node; -1 where the vertical line misses the mesh.
  std::vector<int> node(static_cast<size_t>(nx) * ny, -1);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Vec2 xy = (lo + Vec2(i * cell.x(), j * cell.y())).cwiseMin(hi);
      const auto hit = tree_->grid.top(xy.x(), xy.y());
      if (!hit) continue;
      node[static_cast<size_t>(i) * ny + j] = samples_.size();
      const auto& t = mesh_.triangles[hit->triangle];
      const Vec3 a = mesh_.vertices[t[0]], b = mesh_.vertices[t[1]], c = mesh_.vertices[t[2]];
      Vec3 n = (b - a).cross(c - a).normalized();
      if (n.z() < 0) n = -n;
      // Barycentric coordinates of the hit in its triangle, from areas in the triangle's plane.
      const Vec3 p = hit->p;
      const double area = (b - a).cross(c - a).dot(n);
      const Vec3 bary((c - b).cross(p - b).dot(n) / area, (a - c).cross(p - c).dot(n) / area,
                      (b - a).cross(p - a).dot(n) / area);
      samples_.points.push_back(p);
      samples_.normals.push_back(n);
      samples_.params.push_back(xy);
      samples_.source_triangles.push_back(hit->triangle);
      samples_.source_barycentric.push_back(bary.cwiseAbs());
      bounds_.extend(p);
    }
  }
  if (samples_.size() == 0) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "no sample of the mesh is visible from above: it spans %.3g x %.3g mm, and samples are %.3g mm "
                  "apart (use --scale if its units are not mm, or a finer --sample-spacing)",
                  hi.x() - lo.x(), hi.y() - lo.y(), spacing_mm);
    throw InputError(msg);
  }
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j + 1 < ny; ++j) {
      const int a = node[static_cast<size_t>(i) * ny + j], b = node[static_cast<size_t>(i + 1) * ny + j];
      const int c = node[static_cast<size_t>(i + 1) * ny + j + 1], d = node[static_cast<size_t>(i) * ny + j + 1];
      if (a >= 0 && b >= 0 && c >= 0) samples_.triangles.push_back({a, b, c});
      if (a >= 0 && c >= 0 && d >= 0) samples_.triangles.push_back({a, c, d});
    }
  samples_.spacing_mm = std::max(cell.x(), cell.y());
  // One cell step in (x, y) moves at most its diagonal horizontally; steep facets make it longer on the
  // surface, which only makes the refinement's stopping rule more careful than asked.
  domain_ = ParamDomain{lo, hi, cell, cell.norm()};
  std::vector<double> edges;
  for (size_t k = 0; k < mesh_.triangles.size(); k += std::max<size_t>(1, mesh_.triangles.size() / 4096)) {
    const auto& t = mesh_.triangles[k];
    edges.push_back((mesh_.vertices[t[0]] - mesh_.vertices[t[1]]).norm());
  }
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  typical_edge_mm_ = edges[edges.size() / 2];
  // Where facets are larger than the samples' spacing, optima on vertices and along creases fall
  // between grid samples: the vertices become samples too. Finer meshes are resolved by the grid.
  if (typical_edge_mm_ >= kVertexSamplesFromEdge * samples_.spacing_mm) add_vertex_samples();
}

namespace {

/// A point of the mesh and its cost.
struct Found {
  Vec3 point;
  double value;
};

/// The lowest cost along the edge p-q, to `stop_mm`.
Found edge_lowest(const Vec3& p, const Vec3& q, const PointCost& cost, double stop_mm) {
  const double tol = stop_mm / std::max((q - p).norm(), stop_mm);
  const auto [u, v] = minimize_on_unit_interval([&](double w) { return cost(p + w * (q - p)); }, tol);
  return {p + u * (q - p), v};
}

/// Facets within this cosine of being parallel to the tool's axis, or of being perpendicular to it
/// (the direction across the axis then has no length: every point of the bottom circle touches at
/// once), are searched instead.
constexpr double kMinAxisCosine = 1e-6;
constexpr double kMinAcross = 1e-9;
/// Barycentric slack of the closed-form contact's inside test.
constexpr double kInsideSlack = 1e-12;

/// The closed form of an axial touch over a plane (docs/meshes.md, "Closed-form facets"): the tool
/// lowered along its axis first meets the plane of a b c at its support point in the direction -n (n
/// the facet's unit normal towards the tool), the point of the major circle farthest across the axis
/// along -n plus Ri along -n, moved along the axis onto the plane. Every other point of the plane is
/// then on or below the tool, so it is the plane's highest touch.
struct SupportContact {
  enum class Kind { Inside, Outside, NoClosedForm } kind;
  Vec3 point;
};
/// NoClosedForm where the facet is degenerate or nearly parallel or perpendicular to the axis.
SupportContact facet_support_contact(const Vec3& a, const Vec3& b, const Vec3& c, const AxialTouchShape& tool) {
  using Kind = SupportContact::Kind;
  Vec3 n = (b - a).cross(c - a);
  const double length = n.norm();
  if (!(length > 0)) return {Kind::NoClosedForm, a};
  n /= length;
  double along = n.dot(tool.axis);
  if (along < 0) n = -n, along = -along;
  if (!(along > kMinAxisCosine)) return {Kind::NoClosedForm, a};
  Vec3 support;
  if (!hull_support_point(tool.centre, tool.axis, tool.ro, tool.ri, n, kMinAcross, support)) return {Kind::NoClosedForm, a};
  const Vec3 s = support + (n.dot(a - support) / along) * tool.axis;
  const FacetCoordinates at = facet_coordinates(a, b, c, s);
  if (!(at.det > 0)) return {Kind::NoClosedForm, a};
  return {at.inside(kInsideSlack) ? Kind::Inside : Kind::Outside, s};
}

/// The touch height of s (vertical_ray.h) under the axial tool, relative to its centre.
double axial_touch(const AxialTouchShape& tool, const Vec3& s) {
  const Vec3 d = s - tool.centre;
  const double along = d.dot(tool.axis);
  return touch_height(Cutter{tool.kind, tool.ro, tool.ri}, (d - along * tool.axis).norm(), along);
}

/// The lowest cost inside the facet a, b, c: with a `shape` the closed form where it applies, else
/// searched in barycentric coordinates (s, t) with s, t >= 0, s + t <= 1, to `stop_mm`. Where the
/// closed form says no point inside is lower than the edges, the facet's lowest cost is on its edges,
/// which the callers search anyway; its first vertex stands in for it.
Found facet_lowest(const Vec3& a, const Vec3& b, const Vec3& c, const PointCost& cost, double stop_mm,
                   CostShape shape) {
  if (shape.axial) {
    const SupportContact contact = facet_support_contact(a, b, c, *shape.axial);
    if (contact.kind == SupportContact::Kind::Inside) return {contact.point, cost(contact.point)};
    if (contact.kind == SupportContact::Kind::Outside) return {a, cost(a)};
  }
  if (shape.turn) {
    const FacetTurnContact contact = facet_turn_contact(a, b, c, *shape.turn);
    if (contact.kind != FacetTurnContact::Kind::NoClosedForm) {
      Found found = contact.kind == FacetTurnContact::Kind::Inside ? Found{contact.point, cost(contact.point)} : Found{a, cost(a)};
      if (contact.reaches_excluded) {
        const RimLowest rim = lowest_on_excluded_rim(a, b, c, *shape.turn, cost, stop_mm / shape.turn->excluded_radius);
        if (rim.value < found.value) found = {rim.point, rim.value};
      }
      return found;
    }
  }
  LocalSearchOptions opt;
  opt.step = Vec2(0.25, 0.25);
  opt.stop_fraction = stop_mm / (4 * std::max((b - a).norm(), (c - a).norm()));
  opt.value_tolerance = kFacetSettle;
  const auto on_facet = [&](const Vec2& st) {
    return st.x() + st.y() > 1 ? std::numeric_limits<double>::infinity() : cost(a + st.x() * (b - a) + st.y() * (c - a));
  };
  const LocalSearchResult in = local_minimize(on_facet, Vec2(1.0 / 3, 1.0 / 3), opt);
  return {a + in.x.x() * (b - a) + in.x.y() * (c - a), in.value};
}

}  // namespace

SurfacePoint MeshSurface::polish(const SurfacePoint& at, const PointCost& cost, double stop_mm,
                                 CostShape shape) const {
  Vec3 best = at.p;
  double best_v = cost(best);
  std::vector<int> near;
  // A round's neighbourhood mostly overlaps the last one's, and every edge and facet search is a pure
  // function of its edge or facet: each is run once per call and remembered (per call, so that threads
  // share nothing), and its answer reused exactly as it was.
  // key: the edge's two vertices, lower first: an edge shared by two triangles is searched once, and
  // always from its lower vertex, so its answer does not depend on which triangle asked first.
  std::unordered_map<std::int64_t, Found> edge_found;
  std::unordered_map<int, Found> facet_found;          // key: triangle
  const auto facet_minimum = [&](int triangle, Vec3& point, double& value) {
    auto it = facet_found.find(triangle);
    if (it == facet_found.end()) {
      const auto& t = mesh_.triangles[triangle];
      it = facet_found.emplace(triangle, facet_lowest(mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]],
                                                      cost, stop_mm, shape)).first;
    }
    if (it->second.value < value) value = it->second.value, point = it->second.point;
  };
  const auto edge_minimum = [&](int triangle, int k) -> const Found& {
    const auto& t = mesh_.triangles[triangle];
    const int lo = std::min(t[k], t[(k + 1) % 3]), hi = std::max(t[k], t[(k + 1) % 3]);
    const std::int64_t key = std::int64_t{lo} * static_cast<std::int64_t>(mesh_.vertices.size()) + hi;
    auto it = edge_found.find(key);
    if (it == edge_found.end())
      it = edge_found.emplace(key, edge_lowest(mesh_.vertices[lo], mesh_.vertices[hi], cost, stop_mm)).first;
    return it->second;
  };
  for (int round = 0; round < kMaxPolishRounds; ++round) {
    const double r = typical_edge_mm_;
    tree_->grid.triangles_meeting(Box3{best - Vec3::Constant(r), best + Vec3::Constant(r)}, near);
    Vec3 round_best = best;
    double round_v = best_v;
    // Every vertex and the minimum along every edge near the best point (with an axial touch, but
    // the edges whose touch cannot rise above the best's: the cost is the negated touch plus a constant)...
    double round_touch = shape.axial ? axial_touch(*shape.axial, round_best) : 0;
    for (const auto& id : near) {
      for (int k = 0; k < 3; ++k) {
        if (shape.axial) {
          const auto& t = mesh_.triangles[id];
          if (edge_touch_bound(mesh_.vertices[t[k]], mesh_.vertices[t[(k + 1) % 3]], *shape.axial) <= round_touch) continue;
        }
        const Found& e = edge_minimum(id, k);
        if (e.value < round_v) {
          round_v = e.value, round_best = e.point;
          if (shape.axial) round_touch = axial_touch(*shape.axial, round_best);
        }
      }
    }
    // ... and inside the facet under it; once vertices and edges gain nothing, inside every facet near.
    if (const auto under = tree_->grid.top(round_best.x(), round_best.y())) facet_minimum(under->triangle, round_best, round_v);
    if (!(round_v < best_v)) {
      for (const auto& id : near) facet_minimum(id, round_best, round_v);
      if (!(round_v < best_v)) break;
    }
    const bool moved_far = (round_best - best).norm() > stop_mm;
    best = round_best, best_v = round_v;
    if (!moved_far) break;
  }
  SurfacePoint out = at;
  out.p = best;
  out.param = best.head<2>();
  return out;
}

SurfacePoint MeshSurface::lowest_near(const SurfacePoint& at, const PointCost& cost, double radius_mm,
                                      double stop_mm, CostShape shape, double resolve_below) const {
  Vec3 best = at.p;
  double best_v = cost(best);
  const Vec3& c = at.p;
  std::vector<int> near;
  const Box3 box{c - Vec3::Constant(radius_mm), c + Vec3::Constant(radius_mm)};
  double best_touch = shape.axial ? axial_touch(*shape.axial, best) : 0;  // with an axial touch
  // With an axial touch the cost is the negated touch plus a constant: the touch at or below which
  // nothing needs telling apart (resolve_below's).
  const double constant = best_v + best_touch;
  const double touch_floor = shape.axial && resolve_below < kInf && std::isfinite(constant) ? constant - resolve_below : -kInf;
  if (shape.axial) {
    // Only the facets whose touch can rise above the start's and the floor: a neighbourhood of a fine
    // mesh holds thousands, of which a few near the contact can; whole blocks of the grid that cannot
    // are passed over.
    const double above = std::max(best_touch, touch_floor);
    tree_->grid.triangles_meeting_if(
        box,
        [&](const MeshHeightGrid::Block& b) {
          return cylinder_touch_bound(b.centre, b.normal, b.thickness, b.radius, *shape.axial) <= above;
        },
        [&](int id) {
          const auto& t = mesh_.triangles[static_cast<size_t>(id)];
          return !(facet_touch_bound(mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], *shape.axial, above) <= above);
        },
        near);
  } else {
    tree_->grid.triangles_meeting(box, near);
  }
  const auto keep = [&](const Found& f) {
    if (!(f.value < best_v)) return;
    best_v = f.value, best = f.point;
    if (shape.axial) best_touch = axial_touch(*shape.axial, best);
  };
  // With an axial touch every inside first (closed forms), so that the edges whose touch cannot rise
  // above the best's are skipped; then every edge of those triangles once (from its lower vertex, as
  // polish searches it), then, without one, every inside.
  const auto insides = [&] {
    for (const auto& id : near) {
      const auto& t = mesh_.triangles[static_cast<size_t>(id)];
      keep(facet_lowest(mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], cost, stop_mm, shape));
    }
  };
  if (shape.axial) insides();
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * near.size());
  for (const auto& id : near) {
    const auto& t = mesh_.triangles[static_cast<size_t>(id)];
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [lo, hi] : edges) {
    if (shape.axial && edge_touch_bound(mesh_.vertices[lo], mesh_.vertices[hi], *shape.axial) <= std::max(best_touch, touch_floor)) continue;
    keep(edge_lowest(mesh_.vertices[lo], mesh_.vertices[hi], cost, stop_mm));
  }
  if (!shape.axial) insides();
  SurfacePoint out = at;
  out.p = best;
  out.param = best.head<2>();
  return out;
}

void MeshSurface::add_vertex_samples() {
  // The mesh's vertices are samples too, joined by the mesh's own triangles: on a mesh the optima sit
  // on vertices and along creases, which grid samples straddle. A vertex no triangle uses is not on
  // the part (a file's leftover, or the inside of a hole cut by deleting faces): no sample.
  std::vector<Vec3> normal_sum(mesh_.vertices.size(), Vec3::Zero());
  std::vector<int> incident(mesh_.vertices.size(), -1);
  for (size_t k = 0; k < mesh_.triangles.size(); ++k) {
    const auto& t = mesh_.triangles[k];
    Vec3 n = (mesh_.vertices[t[1]] - mesh_.vertices[t[0]]).cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]]);
    if (n.z() < 0) n = -n;
    for (int v : t) normal_sum[v] += n, incident[v] = static_cast<int>(k);
  }
  std::vector<int> sample_of(mesh_.vertices.size(), -1);
  for (size_t v = 0; v < mesh_.vertices.size(); ++v) {
    if (incident[v] < 0) continue;
    const int corner = static_cast<int>(std::find(mesh_.triangles[incident[v]].begin(), mesh_.triangles[incident[v]].end(), v) -
                                        mesh_.triangles[incident[v]].begin());
    sample_of[v] = samples_.size();
    samples_.points.push_back(mesh_.vertices[v]);
    samples_.normals.push_back(normal_sum[v].norm() > 0 ? Vec3(normal_sum[v].normalized()) : Vec3(0, 0, 1));
    samples_.params.push_back(mesh_.vertices[v].head<2>());
    samples_.source_triangles.push_back(incident[v]);
    samples_.source_barycentric.push_back(Vec3::Unit(corner));
  }
  for (const auto& t : mesh_.triangles) samples_.triangles.push_back({sample_of[t[0]], sample_of[t[1]], sample_of[t[2]]});
}

MeshSurface::~MeshSurface() = default;

int MeshSurface::triangle_under(const Vec2& xy) const {
  const auto hit = tree_->grid.top(xy.x(), xy.y());
  return hit ? hit->triangle : -1;
}

Vec3 MeshSurface::point(const Vec2& xy) const {
  const auto hit = tree_->grid.top(xy.x(), xy.y());
  if (!hit) return {xy.x(), xy.y(), -std::numeric_limits<double>::infinity()};
  return hit->p;
}

std::optional<double> MeshSurface::height_at(const Vec2& xy) const {
  const auto hit = tree_->grid.top(xy.x(), xy.y());
  if (!hit) return std::nullopt;
  return hit->p.z();
}

}  // namespace vcrf
