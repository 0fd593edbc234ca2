#include "vcrf/mesh_export.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "io/atomic_file.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

static_assert(std::numeric_limits<float>::is_iec559, "binary STL stores IEEE 754 float32");

/// @throw InputError if a triangle refers to a missing vertex or a coordinate is NaN or infinite.
void check_mesh(const TriangleMesh& mesh) {
  const auto n = static_cast<std::int64_t>(mesh.vertices.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError("mesh vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int index : mesh.triangles[t])
      if (index < 0 || index >= n)
        throw InputError("mesh triangle " + std::to_string(t) + " refers to vertex " + std::to_string(index) +
                         ", but the mesh has " + std::to_string(n) + " vertices");
}

/// Unit normal of the triangle (a, b, c), counter-clockwise: (b - a) x (c - a) / |...|; zero if the
/// triangle is degenerate (collinear or coincident vertices).
Vec3 facet_normal(const TriangleMesh& mesh, const std::array<int, 3>& t) {
  const Vec3& a = mesh.vertices[t[0]];
  const Vec3 n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
  const double length = n.norm();
  // Adding +0 turns -0 into 0, so that printed normals read "0", never "-0".
  return length > 0 && std::isfinite(length) ? Vec3(n / length + Vec3::Zero()) : Vec3(Vec3::Zero());
}

void append_u32_le(std::string& out, std::uint32_t x) {
  for (int byte = 0; byte < 4; ++byte) out.push_back(static_cast<char>((x >> (8 * byte)) & 0xff));
}

void append_f32_le(std::string& out, double x) { append_u32_le(out, std::bit_cast<std::uint32_t>(static_cast<float>(x))); }

void append_vec3_f32_le(std::string& out, const Vec3& p) {
  for (int k = 0; k < 3; ++k) append_f32_le(out, p[k]);
}

void append_formatted(std::string& out, const char* format, const Vec3& p) {
  char buf[128];
  const int n = std::snprintf(buf, sizeof buf, format, p.x(), p.y(), p.z());
  out.append(buf, static_cast<size_t>(n));
}

/// The solid's name as one word of printable characters.
std::string solid_name(const std::string& name) {
  if (name.empty()) return "vcrf";
  std::string out = name;
  for (char& c : out)
    if (static_cast<unsigned char>(c) <= ' ' || c == '\x7f') c = '_';
  return out;
}

std::string mesh_contents(const TriangleMesh& mesh, const std::filesystem::path& file, MeshFormat format) {
  switch (format) {
    case MeshFormat::StlBinary: return mesh_to_stl_binary(mesh);
    case MeshFormat::StlAscii: return mesh_to_stl_ascii(mesh, file.stem().string());
    case MeshFormat::Obj: return mesh_to_obj(mesh);
  }
  throw InputError("unknown mesh format");
}

}  // namespace

MeshFormat mesh_format_from_string(const std::string& name) {
  if (name == "stl") return MeshFormat::StlBinary;
  if (name == "stl-ascii") return MeshFormat::StlAscii;
  if (name == "obj") return MeshFormat::Obj;
  throw InputError("unknown mesh format '" + name + "' (known: stl, stl-ascii, obj)");
}

std::string mesh_to_stl_binary(const TriangleMesh& mesh) {
  check_mesh(mesh);
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max())
    throw InputError("binary STL holds at most 2^32 - 1 triangles, the mesh has " + std::to_string(mesh.triangles.size()));
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (mesh.vertices[v].cwiseAbs().maxCoeff() > kFloatMax)
      throw InputError("mesh vertex " + std::to_string(v) + " has a coordinate too large for a binary STL float32");

  // Header: 80 bytes of free text, which must not begin with "solid" (readers would take it for ASCII).
  std::string out = "binary STL written by vcrf, units mm";
  out.resize(80, ' ');
  out.reserve(84 + 50 * mesh.triangles.size());
  append_u32_le(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    append_vec3_f32_le(out, facet_normal(mesh, t));
    for (int index : t) append_vec3_f32_le(out, mesh.vertices[index]);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

std::string mesh_to_stl_ascii(const TriangleMesh& mesh, const std::string& name) {
  check_mesh(mesh);
  const std::string solid = solid_name(name);
  std::string out = "solid " + solid + "\n";
  for (const auto& t : mesh.triangles) {
    append_formatted(out, "  facet normal %.9g %.9g %.9g\n    outer loop\n", facet_normal(mesh, t));
    for (int index : t) append_formatted(out, "      vertex %.9g %.9g %.9g\n", mesh.vertices[index]);
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid " + solid + "\n";
  return out;
}

std::string mesh_to_obj(const TriangleMesh& mesh) {
  check_mesh(mesh);
  std::string out = "# written by vcrf: " + std::to_string(mesh.vertices.size()) + " vertices, " +
                    std::to_string(mesh.triangles.size()) + " triangles, units mm\n";
  for (const Vec3& p : mesh.vertices) append_formatted(out, "v %.12g %.12g %.12g\n", p);
  for (const auto& t : mesh.triangles)
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return out;
}

void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& file, MeshFormat format) {
  std::string contents;
  try {
    contents = mesh_contents(mesh, file, format);
  } catch (const InputError& e) {
    throw InputError("cannot write mesh '" + file.string() + "': " + e.what());
  }
  write_file_atomically(file, contents);
}

}  // namespace vcrf
