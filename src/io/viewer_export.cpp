#include "vcrf/viewer_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"

namespace vcrf {
namespace {

constexpr int kGlyphAround = 24;  // torus glyph: steps round the axis
constexpr int kGlyphInsert = 12;  // and round the insert

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", std::isfinite(v) ? v : 0.0);  // viewers choke on nan
  return buf;
}

std::string point_line(const Vec3& p) { return num(p.x()) + " " + num(p.y()) + " " + num(p.z()) + "\n"; }

/// Unit vectors u, w completing the unit t to a right-handed frame.
void frame(const Vec3& t, Vec3& u, Vec3& w) {
  const Vec3 seed = std::abs(t.z()) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
  u = t.cross(seed).normalized();
  w = t.cross(u);
}

}  // namespace

std::string to_vtk(const ViewerData& d, const std::string& title) {
  std::string s = "# vtk DataFile Version 3.0\n" + title + "\nASCII\nDATASET POLYDATA\n";
  s += "POINTS " + std::to_string(d.points.size()) + " double\n";
  for (const Vec3& p : d.points) s += point_line(p);
  if (!d.vertices.empty()) {
    s += "VERTICES " + std::to_string(d.vertices.size()) + " " + std::to_string(2 * d.vertices.size()) + "\n";
    for (int v : d.vertices) s += "1 " + std::to_string(v) + "\n";
  }
  if (!d.lines.empty()) {
    s += "LINES " + std::to_string(d.lines.size()) + " " + std::to_string(3 * d.lines.size()) + "\n";
    for (const auto& l : d.lines) s += "2 " + std::to_string(l[0]) + " " + std::to_string(l[1]) + "\n";
  }
  if (!d.triangles.empty()) {
    s += "POLYGONS " + std::to_string(d.triangles.size()) + " " + std::to_string(4 * d.triangles.size()) + "\n";
    for (const auto& t : d.triangles)
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  if (!d.point_scalars.empty() || !d.colours.empty()) {
    s += "POINT_DATA " + std::to_string(d.points.size()) + "\n";
    for (const auto& sc : d.point_scalars) {
      s += "SCALARS " + sc.name + " double 1\nLOOKUP_TABLE default\n";
      for (double v : sc.values) s += num(v) + "\n";
    }
    if (!d.colours.empty()) {
      s += "COLOR_SCALARS colour 3\n";
      for (const auto& c : d.colours) s += num(c[0] / 255.0) + " " + num(c[1] / 255.0) + " " + num(c[2] / 255.0) + "\n";
    }
  }
  if (!d.cell_scalars.empty()) {
    s += "CELL_DATA " + std::to_string(d.vertices.size() + d.lines.size() + d.triangles.size()) + "\n";
    for (const auto& sc : d.cell_scalars) {
      s += "SCALARS " + sc.name + " double 1\nLOOKUP_TABLE default\n";
      for (double v : sc.values) s += num(v) + "\n";
    }
  }
  return s;
}

std::string to_ply(const ViewerData& d) {
  std::string s = "ply\nformat ascii 1.0\ncomment written by vcrf\n";
  s += "element vertex " + std::to_string(d.points.size()) + "\nproperty double x\nproperty double y\nproperty double z\n";
  for (const auto& sc : d.point_scalars) s += "property float " + sc.name + "\n";
  if (!d.colours.empty()) s += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!d.triangles.empty()) s += "element face " + std::to_string(d.triangles.size()) + "\nproperty list uchar int vertex_indices\n";
  if (!d.lines.empty()) s += "element edge " + std::to_string(d.lines.size()) + "\nproperty int vertex1\nproperty int vertex2\n";
  s += "end_header\n";
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    std::string line = num(d.points[i].x()) + " " + num(d.points[i].y()) + " " + num(d.points[i].z());
    for (const auto& sc : d.point_scalars) line += " " + num(sc.values[i]);
    if (!d.colours.empty())
      for (unsigned char c : d.colours[i]) line += " " + std::to_string(static_cast<int>(c));
    s += line + "\n";
  }
  for (const auto& t : d.triangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  for (const auto& l : d.lines) s += std::to_string(l[0]) + " " + std::to_string(l[1]) + "\n";
  return s;
}

ViewerData surface_view(const TriangleMesh& mesh) {
  ViewerData d;
  d.points = mesh.vertices;
  d.triangles = mesh.triangles;
  return d;
}

ViewerData axes_view(const Toolpath& path, double length_mm) {
  ViewerData d;
  ViewerData::Scalar pass{"pass", {}}, index{"index", {}}, lift{"lift", {}};
  for (const ToolPosition& p : path.positions) {
    const int a = static_cast<int>(d.points.size());
    d.points.push_back(p.tip);
    d.points.push_back(p.tip + length_mm * p.axis);
    d.lines.push_back({a, a + 1});
    pass.values.push_back(p.pass);
    index.values.push_back(p.index);
    lift.values.push_back(p.kind == PositionKind::Cut ? 0 : 1);
  }
  d.cell_scalars = {pass, index, lift};
  return d;
}

ViewerData contacts_view(const Toolpath& path) {
  ViewerData d;
  ViewerData::Scalar which{"which", {}}, status{"status", {}}, pass{"pass", {}}, index{"index", {}};
  auto add = [&](const ToolPosition& p, const Vec3& c, int w) {
    d.vertices.push_back(static_cast<int>(d.points.size()));
    d.points.push_back(c);
    which.values.push_back(w);
    status.values.push_back(static_cast<double>(static_cast<int>(p.status)));
    pass.values.push_back(p.pass);
    index.values.push_back(p.index);
  };
  for (const ToolPosition& p : path.positions) {
    if (p.kind != PositionKind::Cut) continue;
    if (p.p1) add(p, *p.p1, 1);
    if (p.p2) add(p, *p.p2, 2);
  }
  d.point_scalars = {which, status, pass, index};
  return d;
}

ViewerData tool_glyphs_view(const Toolpath& path, const Cutter& cutter, int every) {
  ViewerData d;
  ViewerData::Scalar pass{"pass", {}};
  int cut = 0;
  for (const ToolPosition& p : path.positions) {
    if (p.kind != PositionKind::Cut || every <= 0 || cut++ % every != 0) continue;
    Vec3 u, w;
    frame(p.axis, u, w);
    const Vec3 c = p.tip + cutter.ri * p.axis;
    const int base = static_cast<int>(d.points.size());
    for (int i = 0; i < kGlyphAround; ++i) {
      const double phi = 2 * M_PI * i / kGlyphAround;
      const Vec3 radial = std::cos(phi) * u + std::sin(phi) * w;
      for (int j = 0; j < kGlyphInsert; ++j) {
        const double mu = 2 * M_PI * j / kGlyphInsert;
        d.points.push_back(c + (cutter.ro + cutter.ri * std::cos(mu)) * radial + cutter.ri * std::sin(mu) * p.axis);
        pass.values.push_back(p.pass);
      }
    }
    auto at = [&](int i, int j) { return base + (i % kGlyphAround) * kGlyphInsert + (j % kGlyphInsert); };
    for (int i = 0; i < kGlyphAround; ++i)
      for (int j = 0; j < kGlyphInsert; ++j) {
        d.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        d.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  d.point_scalars = {pass};
  return d;
}

namespace {

/// log10(1 + h / 0.001 mm): linear within a micrometre of zero, a decade per step beyond.
double symlog(double h_mm) { return std::log10(1 + h_mm / 1e-3); }

}  // namespace

ViewerData height_map_view(const HeightMap& map) {
  ViewerData d;
  ViewerData::Scalar height{"height_mm", {}}, covered{"covered", {}}, pass{"pass", {}};
  std::vector<int> id(map.surface_z.size(), -1);
  // The colour scale: the largest scallop in the machined region and the deepest gouge anywhere swept
  // (the figures vcrf verify --simulate reports); where no point is in the machined region (a part the
  // passes do not span, a rotated pass pattern), the heights of every swept point.
  double top = 0, bottom = 0;
  bool any_covered = false;
  for (std::size_t k = 0; k < map.surface_z.size(); ++k)
    if (std::isfinite(map.height(k)) && map.covered[k]) any_covered = true, top = std::max(top, map.height(k));
  for (std::size_t k = 0; k < map.surface_z.size(); ++k)
    if (std::isfinite(map.height(k))) {
      bottom = std::min(bottom, map.height(k));
      if (!any_covered) top = std::max(top, map.height(k));
    }
  for (int j = 0; j < map.ny; ++j)
    for (int i = 0; i < map.nx; ++i) {
      const std::size_t k = map.at(i, j);
      if (!std::isfinite(map.height(k))) continue;
      id[k] = static_cast<int>(d.points.size());
      d.points.emplace_back(map.x(i), map.y(j), map.surface_z[k]);
      const double h = map.height(k);
      height.values.push_back(h);
      covered.values.push_back(map.covered[k]);
      pass.values.push_back(map.pass[k]);
      // White at 0, towards red for material left, towards blue for gouges (each to its own extreme),
      // on the symmetric log scale of vcrf plot's height map: a 10 mm lift at a pass's end does not
      // wash out the 0.5 mm ridges (nor they the 2 um chord marks). Material outside the machined
      // region (not a scallop) is grey, darker for more.
      const double r = h >= 0 ? (top > 0 ? std::min(1.0, symlog(h) / symlog(top)) : 0.0) : 0.0;
      const double b = h < 0 ? (bottom < 0 ? std::min(1.0, symlog(-h) / symlog(-bottom)) : 0.0) : 0.0;
      auto byte = [](double v) { return static_cast<unsigned char>(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
      if (any_covered && !map.covered[k] && h >= 0) {
        const unsigned char grey = byte(0.85 - 0.45 * r);
        d.colours.push_back({grey, grey, grey});
      } else {
        d.colours.push_back({byte(1 - b), byte(1 - r - b), byte(1 - r)});
      }
    }
  for (int j = 0; j + 1 < map.ny; ++j)
    for (int i = 0; i + 1 < map.nx; ++i) {
      const int a = id[map.at(i, j)], b = id[map.at(i + 1, j)], c = id[map.at(i + 1, j + 1)], e = id[map.at(i, j + 1)];
      if (a < 0 || b < 0 || c < 0 || e < 0) continue;
      d.triangles.push_back({a, b, c});
      d.triangles.push_back({a, c, e});
    }
  d.point_scalars = {height, covered, pass};
  return d;
}

void write_viewer_files(const ViewerData& data, const std::filesystem::path& dir, const std::string& name) {
  write_file_atomically(dir / (name + ".vtk"), to_vtk(data, "vcrf " + name));
  write_file_atomically(dir / (name + ".ply"), to_ply(data));
}

}  // namespace vcrf
