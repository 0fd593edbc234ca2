// Tessellating Bézier patches and writing the meshes: grid exactness, quadratic convergence, +z
// orientation, and STL/OBJ files that parse back to the same mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "vcrf/error.h"
#include "vcrf/mesh_export.h"
#include "vcrf/tessellate.h"

namespace vcrf {
namespace {

namespace fs = std::filesystem;

/// z = 5 + 0.5 x - 0.25 y over [0, 10] x [0, 20], as a degree 1 x 1 patch (x along u, y along v).
double plane_z(double x, double y) { return 5 + 0.5 * x - 0.25 * y; }
BezierPatch tilted_plane() {
  return BezierPatch({{Vec3(0, 0, plane_z(0, 0)), Vec3(0, 20, plane_z(0, 20))},
                      {Vec3(10, 0, plane_z(10, 0)), Vec3(10, 20, plane_z(10, 20))}});
}

/// The paper surface with u and v swapped: the same shape, but S_u x S_v points to -z.
BezierPatch transposed(const BezierPatch& p) {
  std::vector<std::vector<Vec3>> net(p.degree_v() + 1, std::vector<Vec3>(p.degree_u() + 1));
  for (int i = 0; i <= p.degree_u(); ++i)
    for (int j = 0; j <= p.degree_v(); ++j) net[j][i] = p.control_point(i, j);
  return BezierPatch(std::move(net));
}

Vec3 cross_of(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec3& a = m.vertices[t[0]];
  return (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
}

/// The parameter of vertex k of a tessellate(patch, cells_u, cells_v) mesh.
Vec2 grid_param(int k, int cells_u, int cells_v) {
  return Vec2(static_cast<double>(k / (cells_v + 1)) / cells_u, static_cast<double>(k % (cells_v + 1)) / cells_v);
}

/// Distance from q to the patch: Gauss-Newton on |S(u, v) - q|^2 from `uv`, clamped to the domain.
double distance_to_patch(const BezierPatch& s, const Vec3& q, Vec2 uv) {
  for (int iter = 0; iter < 30; ++iter) {
    const BezierPatch::Jet j = s.jet(uv.x(), uv.y());
    const Vec3 r = q - j.p;
    const double e = j.su.dot(j.su), f = j.su.dot(j.sv), g = j.sv.dot(j.sv), det = e * g - f * f;
    const double bu = j.su.dot(r), bv = j.sv.dot(r);
    const Vec2 step((g * bu - f * bv) / det, (e * bv - f * bu) / det);
    uv = (uv + step).cwiseMax(0.0).cwiseMin(1.0);
    if (step.norm() < 1e-15) break;
  }
  return (q - s.point(uv.x(), uv.y())).norm();
}

/// Largest distance from a triangle's centroid to the patch, for an N x N tessellation.
double max_centroid_deviation(const BezierPatch& patch, int n) {
  const TriangleMesh mesh = tessellate(patch, n, n);
  double worst = 0;
  for (const auto& t : mesh.triangles) {
    Vec3 centroid = Vec3::Zero();
    Vec2 uv = Vec2::Zero();
    for (int k : t) {
      centroid += mesh.vertices[k] / 3;
      uv += grid_param(k, n, n) / 3;
    }
    worst = std::max(worst, distance_to_patch(patch, centroid, uv));
  }
  return worst;
}

/// In a consistently oriented mesh no directed edge is used twice: neighbours cross their shared edge
/// in opposite directions. Returns the number of such shared edges.
int expect_consistent_orientation(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{t[k], t[(k + 1) % 3]}];
  int shared = 0;
  for (const auto& [edge, count] : uses) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    if (edge.first < edge.second && uses.count({edge.second, edge.first})) ++shared;
  }
  return shared;
}

// --- tiny readers for the three formats ------------------------------------------------------------

struct Facet {
  Vec3 normal;
  std::array<Vec3, 3> v;
};

std::uint32_t u32_le(const std::string& s, size_t at) {
  std::uint32_t x = 0;
  for (int b = 3; b >= 0; --b) x = (x << 8) | static_cast<unsigned char>(s[at + b]);
  return x;
}

float f32_le(const std::string& s, size_t at) {
  const std::uint32_t bits = u32_le(s, at);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::vector<Facet> parse_stl_binary(const std::string& s) {
  std::vector<Facet> facets(u32_le(s, 80));
  for (size_t k = 0; k < facets.size(); ++k) {
    const size_t at = 84 + 50 * k;
    auto vec = [&](int slot) { return Vec3(f32_le(s, at + 12 * slot), f32_le(s, at + 12 * slot + 4), f32_le(s, at + 12 * slot + 8)); };
    facets[k] = {vec(0), {vec(1), vec(2), vec(3)}};
    EXPECT_EQ(s[at + 48], '\0');
    EXPECT_EQ(s[at + 49], '\0');
  }
  return facets;
}

std::vector<Facet> parse_stl_ascii(const std::string& s, std::string& name) {
  std::istringstream in(s);
  std::string word;
  auto expect = [&](const char* w) {
    in >> word;
    EXPECT_EQ(word, w);
  };
  auto vec = [&] {
    Vec3 p;
    in >> p.x() >> p.y() >> p.z();
    return p;
  };
  expect("solid");
  in >> name;
  std::vector<Facet> facets;
  while (in >> word && word == "facet") {
    Facet f;
    expect("normal");
    f.normal = vec();
    expect("outer");
    expect("loop");
    for (Vec3& p : f.v) {
      expect("vertex");
      p = vec();
    }
    expect("endloop");
    expect("endfacet");
    facets.push_back(f);
  }
  EXPECT_EQ(word, "endsolid");
  in >> word;
  EXPECT_EQ(word, name);
  return facets;
}

TriangleMesh parse_obj(const std::string& s) {
  TriangleMesh mesh;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag == "v") {
      Vec3 p;
      fields >> p.x() >> p.y() >> p.z();
      mesh.vertices.push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> t;
      fields >> t[0] >> t[1] >> t[2];
      for (int& k : t) --k;
      mesh.triangles.push_back(t);
    } else {
      EXPECT_TRUE(tag.empty() || tag[0] == '#') << line;
    }
  }
  return mesh;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A fresh empty directory for one test, removed afterwards.
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& tag)
      : path(fs::temp_directory_path() / ("vcrf-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

// --- tessellation ----------------------------------------------------------------------------------

TEST(Tessellate, PlanarPatchGivesExactlyThePlaneGrid) {
  const TriangleMesh mesh = tessellate(tilted_plane(), 4, 5);
  ASSERT_EQ(mesh.vertices.size(), 5u * 6u);
  ASSERT_EQ(mesh.triangles.size(), 2u * 4u * 5u);
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 5; ++j) {
      const Vec3& p = mesh.vertices[i * 6 + j];
      EXPECT_NEAR(p.x(), 2.5 * i, 1e-12);
      EXPECT_NEAR(p.y(), 4.0 * j, 1e-12);
      EXPECT_NEAR(p.z(), plane_z(2.5 * i, 4.0 * j), 1e-12);
    }
  const Vec3 plane_normal = Vec3(-0.5, 0.25, 1).normalized();
  for (const auto& t : mesh.triangles) {
    const Vec3 n = cross_of(mesh, t);
    EXPECT_NEAR((n.normalized() - plane_normal).norm(), 0, 1e-12);
    EXPECT_NEAR(n.z() / 2, 2.5 * 4.0 / 2, 1e-9);  // each triangle covers half a cell seen from above
  }
  EXPECT_GT(expect_consistent_orientation(mesh), 0);
}

TEST(Tessellate, VerticesLieExactlyOnThePaperSurfaces) {
  for (std::string_view name : paper_surface_names()) {
    const BezierPatch patch = paper_surface(name);
    const TriangleMesh mesh = tessellate(patch, 20, 30);
    ASSERT_EQ(mesh.vertices.size(), 21u * 31u);
    ASSERT_EQ(mesh.triangles.size(), 2u * 20u * 30u);
    for (size_t k = 0; k < mesh.vertices.size(); ++k) {
      const Vec2 uv = grid_param(static_cast<int>(k), 20, 30);
      EXPECT_EQ((mesh.vertices[k] - patch.point(uv.x(), uv.y())).norm(), 0.0) << name << " vertex " << k;
    }
  }
}

TEST(Tessellate, CentroidDeviationShrinksQuadratically) {
  // Linear interpolation errs by O(h^2): halving the cells' size quarters the deviation. (The saddle's
  // ratios approach 4 from below: 3.39, 3.71, 3.86, 3.93 from 8 to 128 cells.)
  for (std::string_view name : paper_surface_names()) {
    const BezierPatch patch = paper_surface(name);
    const double d16 = max_centroid_deviation(patch, 16), d32 = max_centroid_deviation(patch, 32),
                 d64 = max_centroid_deviation(patch, 64);
    EXPECT_GT(d64, 0) << name;
    EXPECT_NEAR(d16 / d32, 4.0, 0.35) << name << ": " << d16 << " " << d32;
    EXPECT_NEAR(d32 / d64, 4.0, 0.2) << name << ": " << d32 << " " << d64;
  }
}

TEST(Tessellate, FacetsFacePlusZOnThePaperSurfaces) {
  for (std::string_view name : paper_surface_names()) {
    const BezierPatch patch = paper_surface(name);
    // The transposed net puts S_u x S_v on the -z side: the mesh must be turned over as a whole.
    for (const BezierPatch& p : {patch, transposed(patch)}) {
      const TriangleMesh mesh = tessellate(p, 30, 30);
      for (const auto& t : mesh.triangles) ASSERT_GT(cross_of(mesh, t).normalized().z(), 0) << name;
      EXPECT_GT(expect_consistent_orientation(mesh), 0);
    }
  }
}

TEST(Tessellate, SpacingBoundsEveryGridEdge) {
  for (std::string_view name : paper_surface_names()) {
    for (double spacing : {5.0, 1.7}) {
      const BezierPatch patch = paper_surface(name);
      const TriangleMesh mesh = tessellate_to_spacing(patch, spacing);
      // The first cell is (0, nv, nv + 1) and (0, nv + 1, 1), nv = cells_v + 1: diagonals join k and k + nv + 1.
      const int nv = *std::max_element(mesh.triangles[0].begin(), mesh.triangles[0].end()) - 1;
      double longest_grid_edge = 0, longest_diagonal = 0;
      for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
          const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
          double& longest = b - a == nv + 1 ? longest_diagonal : longest_grid_edge;
          longest = std::max(longest, (mesh.vertices[b] - mesh.vertices[a]).norm());
        }
      EXPECT_LE(longest_grid_edge, spacing) << name;
      EXPECT_GT(longest_grid_edge, 0.8 * spacing) << name << ": the bound should not be wasteful";
      EXPECT_LE(longest_diagonal, 1.5 * spacing) << name;
    }
  }
}

TEST(Tessellate, RefusesBadResolutions) {
  const BezierPatch patch = paper_surface("convex");
  EXPECT_THROW((void)tessellate(patch, 0, 4), InputError);
  EXPECT_THROW((void)tessellate(patch, 4, -1), InputError);
  EXPECT_THROW((void)tessellate(patch, 10000, 2501), InputError);  // 50.02 million triangles
  EXPECT_THROW((void)tessellate(patch, 1 << 30, 1 << 30), InputError);
  for (double spacing : {0.0, -1.0, std::nan(""), HUGE_VAL, 1e-4, 1e-300})
    EXPECT_THROW((void)tessellate_to_spacing(patch, spacing), InputError) << spacing;
  EXPECT_EQ(tessellate(patch, 1, 1).triangles.size(), 2u);
}

// --- export ----------------------------------------------------------------------------------------

TEST(MeshExport, FormatNames) {
  EXPECT_EQ(mesh_format_from_string("stl"), MeshFormat::StlBinary);
  EXPECT_EQ(mesh_format_from_string("stl-ascii"), MeshFormat::StlAscii);
  EXPECT_EQ(mesh_format_from_string("obj"), MeshFormat::Obj);
  EXPECT_THROW((void)mesh_format_from_string("STL"), InputError);
  EXPECT_THROW((void)mesh_format_from_string("ply"), InputError);
}

TEST(MeshExport, BinaryStlHasTheExactLayoutAndRoundTrips) {
  const TriangleMesh mesh = tessellate(paper_surface("saddle"), 7, 5);
  const std::string stl = mesh_to_stl_binary(mesh);
  ASSERT_EQ(stl.size(), 84 + 50 * mesh.triangles.size());
  EXPECT_NE(stl.substr(0, 5), "solid");
  const std::vector<Facet> facets = parse_stl_binary(stl);
  ASSERT_EQ(facets.size(), mesh.triangles.size());
  for (size_t k = 0; k < facets.size(); ++k) {
    const auto& t = mesh.triangles[k];
    for (int c = 0; c < 3; ++c)
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_EQ(facets[k].v[c][axis], static_cast<double>(static_cast<float>(mesh.vertices[t[c]][axis])));
    EXPECT_NEAR((facets[k].normal - cross_of(mesh, t).normalized()).norm(), 0, 1e-6);
    EXPECT_GT(facets[k].normal.z(), 0);
  }
}

TEST(MeshExport, AsciiStlParsesBackToTheSameFacets) {
  const TriangleMesh mesh = tessellate(paper_surface("concave"), 6, 9);
  std::string name;
  const std::vector<Facet> facets = parse_stl_ascii(mesh_to_stl_ascii(mesh, "concave part"), name);
  EXPECT_EQ(name, "concave_part");
  ASSERT_EQ(facets.size(), mesh.triangles.size());
  for (size_t k = 0; k < facets.size(); ++k) {
    const auto& t = mesh.triangles[k];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR((facets[k].v[c] - mesh.vertices[t[c]]).norm(), 0, 1e-6);
    EXPECT_NEAR((facets[k].normal - cross_of(mesh, t).normalized()).norm(), 0, 1e-8);
  }
}

TEST(MeshExport, ObjParsesBackToTheSameMesh) {
  const TriangleMesh mesh = tessellate(paper_surface("convex"), 9, 4);
  const TriangleMesh back = parse_obj(mesh_to_obj(mesh));
  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  ASSERT_EQ(back.triangles, mesh.triangles);
  for (size_t k = 0; k < mesh.vertices.size(); ++k)
    EXPECT_NEAR((back.vertices[k] - mesh.vertices[k]).norm(), 0, 1e-9);
}

TEST(MeshExport, DegenerateFacetGetsAZeroNormal) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)};
  mesh.triangles = {{0, 1, 2}};
  std::string name;
  EXPECT_EQ(parse_stl_ascii(mesh_to_stl_ascii(mesh, ""), name)[0].normal, Vec3::Zero());
  EXPECT_EQ(name, "vcrf");
  EXPECT_EQ(parse_stl_binary(mesh_to_stl_binary(mesh))[0].normal, Vec3::Zero());
}

TEST(MeshExport, InvalidMeshesAreRefused) {
  TriangleMesh bad_index;
  bad_index.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  bad_index.triangles = {{0, 1, 3}};
  TriangleMesh not_finite = bad_index;
  not_finite.triangles = {{0, 1, 2}};
  not_finite.vertices[1].z() = std::nan("");
  TriangleMesh too_big_for_float = not_finite;
  too_big_for_float.vertices[1].z() = 1e300;
  for (const TriangleMesh& m : {bad_index, not_finite}) {
    EXPECT_THROW((void)mesh_to_stl_binary(m), InputError);
    EXPECT_THROW((void)mesh_to_stl_ascii(m, "x"), InputError);
    EXPECT_THROW((void)mesh_to_obj(m), InputError);
  }
  EXPECT_THROW((void)mesh_to_stl_binary(too_big_for_float), InputError);
}

TEST(MeshExport, WriteMeshWritesTheFormatAndLeavesNoFileOnFailure) {
  const ScratchDir dir("mesh-export");
  const TriangleMesh mesh = tessellate(paper_surface("convex"), 3, 3);
  write_mesh(mesh, dir.path / "ok.stl", MeshFormat::StlBinary);
  write_mesh(mesh, dir.path / "ok.obj", MeshFormat::Obj);
  write_mesh(mesh, dir.path / "ok-ascii.stl", MeshFormat::StlAscii);
  EXPECT_EQ(read_all(dir.path / "ok.stl"), mesh_to_stl_binary(mesh));
  EXPECT_EQ(read_all(dir.path / "ok.obj"), mesh_to_obj(mesh));
  EXPECT_EQ(read_all(dir.path / "ok-ascii.stl"), mesh_to_stl_ascii(mesh, "ok-ascii"));

  std::ofstream(dir.path / "plain-file") << "not a directory\n";
  const fs::path unwritable = dir.path / "plain-file" / "mesh.stl";
  try {
    write_mesh(mesh, unwritable, MeshFormat::StlBinary);
    ADD_FAILURE() << "no error writing into a plain file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.stl"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_mesh(mesh, "/no/such/directory/mesh.obj", MeshFormat::Obj), InputError);
  EXPECT_FALSE(fs::exists("/no/such/directory/mesh.obj"));

  TriangleMesh bad = mesh;
  bad.triangles.push_back({0, 1, 1000});
  try {
    write_mesh(bad, dir.path / "bad.obj", MeshFormat::Obj);
    ADD_FAILURE() << "no error writing an invalid mesh";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos) << e.what();
  }
  // Only the files written whole: no partial output, no temporary file left behind.
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"ok-ascii.stl", "ok.obj", "ok.stl", "plain-file"}));
}

}  // namespace
}  // namespace vcrf
