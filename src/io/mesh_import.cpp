#include "vcrf/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>

#include "io/byte_stream.h"
#include "io/file_reading.h"
#include "io/mesh_file_checks.h"
#include "io/reader_process.h"
#include "vcrf/error.h"
#include "vcrf/input_limits.h"

namespace vcrf {
namespace {

/// A triangle whose doubled area is below this (mm^2), relative to its longest edge squared, has no
/// direction: collinear or repeated vertices.
constexpr double kDegenerateRelativeArea = 1e-12;

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double doubled_area = (b - a).cross(c - a).norm();
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !(doubled_area > kDegenerateRelativeArea * longest2);
}

/// Joins vertices at exactly the same position. assimp's JoinIdenticalVertices compares normals too, so
/// an STL file, which repeats every vertex with its facet's normal, comes out as a soup of separate
/// triangles; here they become one connected mesh again. Returns the new index of every old vertex.
std::vector<int> join_coincident_vertices(std::vector<Vec3>& vertices) {
  struct Key {
    double x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      const std::hash<double> h;
      return h(k.x) ^ (h(k.y) * 0x9e3779b97f4a7c15ULL) ^ (h(k.z) * 0xc2b2ae3d27d4eb4fULL);
    }
  };
  std::unordered_map<Key, int, KeyHash> index;
  index.reserve(vertices.size());
  std::vector<int> remap(vertices.size());
  std::vector<Vec3> kept;
  kept.reserve(vertices.size());
  for (size_t k = 0; k < vertices.size(); ++k) {
    const Vec3& v = vertices[k];
    const auto [it, fresh] = index.try_emplace(Key{v.x(), v.y(), v.z()}, static_cast<int>(kept.size()));
    if (fresh) kept.push_back(v);
    remap[k] = it->second;
  }
  vertices = std::move(kept);
  return remap;
}

/// Counts edges by how many triangles use them.
void count_edges(ImportedMesh& out) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : out.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, n] : uses) {
    if (n == 1) ++out.boundary_edges;
    if (n > 2) ++out.non_manifold_edges;
  }
}

/// What assimp read: every mesh's vertices (scaled and checked) and triangles, indices into all of them.
struct AssimpTriangles {
  int meshes_in_file = 0;
  int non_triangles = 0;  ///< points and lines, not kept
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

AssimpTriangles read_with_assimp(const std::string& name, const MeshImportOptions& options) {
  Assimp::Importer importer;
  // Points and lines are sorted out of the triangles so that they can be refused by name. Identical
  // vertices are joined below by exact position (assimp's own joining compares normals too, and costs
  // several times the mesh in memory).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, 0);
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) throw InputError(name + ": not a mesh assimp can read: " + importer.GetErrorString());
  AssimpTriangles out;
  out.meshes_in_file = static_cast<int>(scene->mNumMeshes);
  if (options.mesh_index >= out.meshes_in_file)
    throw InputError(name + ": mesh index " + std::to_string(options.mesh_index) + " asked, the file has " +
                     std::to_string(out.meshes_in_file) + " mesh(es)");
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    if (options.mesh_index >= 0 && static_cast<int>(m) != options.mesh_index) continue;
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(out.vertices.size());
    if (mesh->mNumVertices > static_cast<unsigned>(std::numeric_limits<int>::max() - base))
      throw InputError(name + ": more vertices than vcrf can index (" + std::to_string(mesh->mNumVertices) + ")");
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Vec3 q = options.scale * Vec3(p.x, p.y, p.z);
      if (!q.allFinite())
        throw InputError(name + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) + " is not finite (NaN or infinity)");
      if (q.cwiseAbs().maxCoeff() > kMaxCoordinateMm)
        throw InputError(name + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                         " is too far out (after --scale): coordinates must lie within +-1e9 mm");
      out.vertices.push_back(q);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++out.non_triangles;
        continue;
      }
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw InputError(name + ": face " + std::to_string(f) + " of mesh " + std::to_string(m) + " names vertex " +
                           std::to_string(face.mIndices[k]) + ", the mesh has " + std::to_string(mesh->mNumVertices) +
                           " vertices");
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  return out;
}

std::string to_bytes(const AssimpTriangles& read) {
  ByteWriter out;
  out.put(read.meshes_in_file);
  out.put(read.non_triangles);
  out.put(read.vertices);
  out.put(read.triangles);
  return out.take();
}

AssimpTriangles assimp_triangles_of(const std::string& bytes) {
  ByteReader in(bytes);
  AssimpTriangles read;
  read.meshes_in_file = in.get<int>();
  read.non_triangles = in.get<int>();
  read.vertices = in.get<std::vector<Vec3>>();
  read.triangles = in.get<std::vector<std::array<int, 3>>>();
  if (!in.at_end()) throw std::runtime_error("the mesh reader's answer has bytes left over");
  return read;
}

}  // namespace

bool is_mesh_file(const std::filesystem::path& file) {
  const std::string ext = lower_extension(file);
  if (ext.empty() || ext == ".json") return false;
  Assimp::Importer importer;
  return importer.IsExtensionSupported(ext);
}

ImportedMesh import_mesh(const std::filesystem::path& file, const MeshImportOptions& options) {
  const std::string name = file.string();
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw InputError("mesh scale must be a positive number, got " + std::to_string(options.scale));
  {
    require_readable(file, "mesh file");
    std::ifstream probe(file, std::ios::binary);
    if (!probe) throw InputError("cannot read mesh file '" + name + "'");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw InputError(name + ": the file is empty");
  }
  check_mesh_file_structure(file);  // before assimp, which trusts a file's counts and indices
  // assimp runs in a child process: a file it crashes on is refused, and vcrf goes on.
  AssimpTriangles read = assimp_triangles_of(
      read_in_child_process("assimp reading " + name, options.time_limit_s, [&] { return to_bytes(read_with_assimp(name, options)); }));
  // Checked again here: a library that corrupted memory without crashing could still have answered.
  for (const Vec3& q : read.vertices)
    if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kMaxCoordinateMm)
      throw InputError(name + ": a vertex is not finite or too far out (checked again after assimp)");
  for (const auto& t : read.triangles)
    for (const int k : t)
      if (k < 0 || static_cast<std::size_t>(k) >= read.vertices.size())
        throw InputError(name + ": assimp's answer names a vertex the mesh does not have");
  ImportedMesh out;
  out.meshes_in_file = read.meshes_in_file;
  out.mesh.vertices = std::move(read.vertices);
  const std::vector<int> remap = join_coincident_vertices(out.mesh.vertices);
  for (const auto& r : read.triangles) {
    const std::array<int, 3> t{remap[r[0]], remap[r[1]], remap[r[2]]};
    const auto& v = out.mesh.vertices;
    if (degenerate(v[t[0]], v[t[1]], v[t[2]])) {
      ++out.degenerate_triangles_dropped;
      continue;
    }
    out.mesh.triangles.push_back(t);
  }
  if (out.mesh.triangles.empty()) {
    if (out.degenerate_triangles_dropped > 0)
      throw InputError(name + ": every triangle is degenerate (zero area): nothing to machine");
    throw InputError(name + ": the file holds no triangles" +
                     (read.non_triangles > 0 ? " (only points or lines)" : std::string()));
  }
  count_edges(out);
  if (read.non_triangles > 0)
    out.warnings.push_back(std::to_string(read.non_triangles) + " points or lines ignored");
  if (out.degenerate_triangles_dropped > 0)
    out.warnings.push_back(std::to_string(out.degenerate_triangles_dropped) + " degenerate (zero-area) triangles dropped");
  if (out.boundary_edges > 0)
    out.warnings.push_back("the mesh is open (" + std::to_string(out.boundary_edges) +
                           " boundary edges): expected for a single surface patch, which is machined from above");
  if (out.non_manifold_edges > 0)
    out.warnings.push_back("the mesh is not manifold (" + std::to_string(out.non_manifold_edges) +
                           " edges shared by three triangles or more)");
  return out;
}

}  // namespace vcrf
