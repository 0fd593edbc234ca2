#include "vcrf/tessellate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <array>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "vcrf/error.h"

namespace vcrf {
namespace {

/// Bisection steps that place a trim crossing on a grid edge: 2^-60 of the edge, below rounding.
constexpr int kCrossingBisections = 60;
/// A cut triangle whose area is below this x its longest edge squared is dropped (it has none).
constexpr double kDegenerateRatio = 1e-9;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// z component of (b - a) x (c - a): twice the signed area of the triangle seen from +z.
double projected_area2(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

void check_cells(int cells_u, int cells_v) {
  if (cells_u < 1 || cells_v < 1)
    throw InputError("tessellation needs at least 1 cell in each direction, got " + std::to_string(cells_u) + " x " +
                     std::to_string(cells_v));
}

/// The fewest cells along u and v that keep every grid edge at most `spacing_mm` long: an edge of
/// parameter length (hi - lo) / cells is at most speed_bound (hi - lo) / cells on the surface.
std::pair<double, double> cells_for_spacing(const Face& face, double spacing_mm) {
  const Vec2 speed = face.speed_bound(), range = face.param_hi() - face.param_lo();
  return {std::max(1.0, std::ceil(speed.x() * range.x() / spacing_mm)),
          std::max(1.0, std::ceil(speed.y() * range.y() / spacing_mm))};
}

/// Appends one face's tessellation to `mesh` (see tessellate.h for what is kept of a trimmed face).
class FaceTessellator {
 public:
  FaceTessellator(const PartFace& face, int cells_u, int cells_v, TriangleMesh& mesh)
      : face_(face), cells_u_(cells_u), cells_v_(cells_v), nv_(cells_v + 1), mesh_(mesh), first_(mesh.triangles.size()) {
    const Vec2 lo = face.surface->param_lo(), hi = face.surface->param_hi();
    const bool trimmed = !face.trim.empty();
    grid_uv_.reserve(static_cast<std::size_t>(cells_u + 1) * nv_);
    for (int i = 0; i <= cells_u; ++i)
      for (int j = 0; j <= cells_v; ++j)
        grid_uv_.push_back(Vec2(i == cells_u ? hi.x() : lo.x() + (hi.x() - lo.x()) * i / cells_u,
                                j == cells_v ? hi.y() : lo.y() + (hi.y() - lo.y()) * j / cells_v));  // the far edges exactly
    inside_.assign(grid_uv_.size(), 1);
    if (trimmed)
      for (std::size_t k = 0; k < grid_uv_.size(); ++k) inside_[k] = face.contains(grid_uv_[k]) ? 1 : 0;
    vertex_of_.assign(grid_uv_.size(), -1);
    // An untrimmed face keeps every grid vertex, in grid order (vertex i (cells_v + 1) + j of its own
    // block); a trimmed one only those that triangles use.
    if (!trimmed)
      for (std::size_t k = 0; k < grid_uv_.size(); ++k) vertex(static_cast<int>(k));
  }

  void run() {
    // Parametric order: a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1). Then
    // (b - a) x (c - a) ~ S_u x S_v du dv for both triangles (a, b, c) and (a, c, d).
    for (int i = 0; i < cells_u_; ++i)
      for (int j = 0; j < cells_v_; ++j) {
        const int a = i * nv_ + j, b = (i + 1) * nv_ + j, c = b + 1, d = a + 1;
        triangle({a, b, c});
        triangle({a, c, d});
      }
    // One orientation for the whole face (so neighbours agree), turned to face +z.
    double area2 = 0;  // twice the projected area of the face's triangles in parametric order
    for (std::size_t t = first_; t < mesh_.triangles.size(); ++t) {
      const auto& tri = mesh_.triangles[t];
      area2 += projected_area2(mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
    }
    if (area2 < 0)
      for (std::size_t t = first_; t < mesh_.triangles.size(); ++t) std::swap(mesh_.triangles[t][1], mesh_.triangles[t][2]);
  }

 private:
  /// The mesh vertex of grid point k, made on first use.
  int vertex(int k) {
    if (vertex_of_[k] < 0) {
      vertex_of_[k] = static_cast<int>(mesh_.vertices.size());
      mesh_.vertices.push_back(face_.surface->point(grid_uv_[k]));
    }
    return vertex_of_[k];
  }

  /// The mesh vertex where the trim crosses the grid edge from grid point `in` (inside) to `out`:
  /// bisection on PartFace::contains, keeping the inside end; shared by the two triangles of the edge.
  int crossing(int in, int out) {
    const long long key = static_cast<long long>(in) * static_cast<long long>(grid_uv_.size()) + out;
    const auto found = crossings_.find(key);
    if (found != crossings_.end()) return found->second;
    Vec2 lo = grid_uv_[in], hi = grid_uv_[out];
    for (int it = 0; it < kCrossingBisections; ++it) {
      const Vec2 mid = (lo + hi) / 2;
      if (mid == lo || mid == hi) break;
      (face_.contains(mid) ? lo : hi) = mid;
    }
    const int v = static_cast<int>(mesh_.vertices.size());
    mesh_.vertices.push_back(face_.surface->point(lo));
    crossings_.emplace(key, v);
    return v;
  }

  /// Adds grid triangle t (grid point indices, parametric order), clipped to the trim: kept whole with
  /// all three corners inside, dropped with none, else cut along the edges' trim crossings into a
  /// triangle or a quadrilateral (two triangles).
  void triangle(const std::array<int, 3>& t) {
    const int inside = inside_[t[0]] + inside_[t[1]] + inside_[t[2]];
    if (inside == 0) return;
    if (inside == 3) {
      mesh_.triangles.push_back({vertex(t[0]), vertex(t[1]), vertex(t[2])});
      return;
    }
    std::array<int, 4> polygon{};
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int p = t[k], q = t[(k + 1) % 3];
      if (inside_[p]) polygon[n++] = vertex(p);
      if (inside_[p] != inside_[q]) polygon[n++] = inside_[p] ? crossing(p, q) : crossing(q, p);
    }
    for (int k = 1; k + 1 < n; ++k)
      if (!degenerate(polygon[0], polygon[k], polygon[k + 1]))
        mesh_.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }

  /// A cut piece without area: a crossing on (or next to) a corner, where the trim passes through a
  /// grid point. Its neighbours cover the same place.
  [[nodiscard]] bool degenerate(int a, int b, int c) const {
    const Vec3 &pa = mesh_.vertices[a], &pb = mesh_.vertices[b], &pc = mesh_.vertices[c];
    const double longest2 = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
    return !((pb - pa).cross(pc - pa).norm() > kDegenerateRatio * longest2);
  }

  const PartFace& face_;
  int cells_u_, cells_v_, nv_;
  TriangleMesh& mesh_;
  std::size_t first_;  // the face's first triangle in mesh_
  std::vector<Vec2> grid_uv_;
  std::vector<char> inside_;
  std::vector<int> vertex_of_;
  std::unordered_map<long long, int> crossings_;
};

/// Throws if the triangles made so far plus `more` exceed the limit.
void check_size(double so_far, double more, const std::string& what) {
  if (!(so_far + more <= static_cast<double>(kMaxTessellationTriangles)))
    throw InputError("tessellation " + what + " would need more than " + std::to_string(kMaxTessellationTriangles) +
                     " triangles");
}

PartFace face_of(const BezierPatch& patch) {
  return PartFace{std::shared_ptr<const Face>(&patch, [](const Face*) {}), {}, "patch"};
}

}  // namespace

TriangleMesh tessellate(const Part& part, double spacing_mm) {
  if (const TriangleMesh* mesh = part.mesh()) return *mesh;
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("tessellation spacing must be a positive number of mm, got " + number(spacing_mm));
  std::vector<std::pair<double, double>> cells;
  double triangles = 0;
  for (const PartFace& face : part.faces()) {
    cells.push_back(cells_for_spacing(*face.surface, spacing_mm));
    const double more = 2 * cells.back().first * cells.back().second;
    check_size(triangles, more, "spacing " + number(spacing_mm) + " mm (" + face.label + ")");
    triangles += more;
  }
  TriangleMesh mesh;
  for (std::size_t f = 0; f < cells.size(); ++f)
    FaceTessellator(part.faces()[f], static_cast<int>(cells[f].first), static_cast<int>(cells[f].second), mesh).run();
  return mesh;
}

TriangleMesh tessellate(const Part& part, int cells_u, int cells_v) {
  if (const TriangleMesh* mesh = part.mesh()) return *mesh;
  check_cells(cells_u, cells_v);
  const double per_face = 2.0 * cells_u * cells_v;
  check_size(0, per_face * static_cast<double>(part.faces().size()),
             std::to_string(cells_u) + " x " + std::to_string(cells_v) + " cells a face");
  TriangleMesh mesh;
  for (const PartFace& face : part.faces()) FaceTessellator(face, cells_u, cells_v, mesh).run();
  return mesh;
}

TriangleMesh tessellate(const BezierPatch& patch, int cells_u, int cells_v) {
  check_cells(cells_u, cells_v);
  const std::int64_t triangles = 2 * static_cast<std::int64_t>(cells_u) * cells_v;
  if (triangles > kMaxTessellationTriangles)
    throw InputError("tessellation " + std::to_string(cells_u) + " x " + std::to_string(cells_v) + " cells would make " +
                     std::to_string(triangles) + " triangles, more than the limit of " +
                     std::to_string(kMaxTessellationTriangles));
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(cells_u + 1) * (cells_v + 1));
  mesh.triangles.reserve(static_cast<std::size_t>(triangles));
  const PartFace face = face_of(patch);
  FaceTessellator(face, cells_u, cells_v, mesh).run();
  return mesh;
}

TriangleMesh tessellate_to_spacing(const BezierPatch& patch, double spacing_mm) {
  if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
    throw InputError("tessellation spacing must be a positive number of mm, got " + number(spacing_mm));
  const auto [want_u, want_v] = cells_for_spacing(patch, spacing_mm);
  check_size(0, 2 * want_u * want_v, "spacing " + number(spacing_mm) + " mm");
  return tessellate(patch, static_cast<int>(want_u), static_cast<int>(want_v));
}

}  // namespace vcrf
