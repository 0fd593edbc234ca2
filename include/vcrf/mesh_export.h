// Writing triangle meshes as STL (binary or ASCII) and Wavefront OBJ.
#pragma once

#include <filesystem>
#include <string>

#include "vcrf/triangle_mesh.h"

namespace vcrf {

enum class MeshFormat { StlBinary, StlAscii, Obj };

/// Parses a format name: "stl" (binary STL), "stl-ascii" or "obj". @throw InputError otherwise.
[[nodiscard]] MeshFormat mesh_format_from_string(const std::string& name);

/// Binary STL: an 80-byte header, the facet count as uint32, then per facet 12 float32 (the unit
/// normal, then the three vertices) and a uint16 attribute count of 0; all little-endian.
/// Coordinates are rounded to float32 (about 1e-5 mm at 100 mm).
/// @throw InputError if the mesh is invalid (an index out of range, a non-finite coordinate), a
/// coordinate does not fit a float32, or it has more than 2^32 - 1 triangles.
[[nodiscard]] std::string mesh_to_stl_binary(const TriangleMesh& mesh);

/// ASCII STL, "solid NAME" ... "endsolid NAME", numbers with 9 significant digits (%.9g). Whitespace
/// and control characters in `name` become '_'; an empty name becomes "vcrf".
/// @throw InputError if the mesh is invalid.
[[nodiscard]] std::string mesh_to_stl_ascii(const TriangleMesh& mesh, const std::string& name);

/// Wavefront OBJ: one "v x y z" line per vertex (%.12g), then one "f a b c" line per triangle with
/// 1-based vertex numbers. Shared vertices stay shared, unlike STL.
/// @throw InputError if the mesh is invalid.
[[nodiscard]] std::string mesh_to_obj(const TriangleMesh& mesh);

/// Writes the mesh atomically (a temporary file beside `file`, renamed over it once complete), so a
/// failure never leaves a partial file. The ASCII STL solid is named after the file's stem.
/// @throw InputError naming the file if the mesh is invalid or the file cannot be written.
void write_mesh(const TriangleMesh& mesh, const std::filesystem::path& file, MeshFormat format);

}  // namespace vcrf
