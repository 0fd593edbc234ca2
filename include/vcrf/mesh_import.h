// Importing part meshes through assimp (STL, OBJ, PLY, OFF, 3MF and every other format it reads).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vcrf/triangle_mesh.h"

namespace vcrf {

struct MeshImportOptions {
  double scale = 1.0;   ///< multiplies every coordinate: 25.4 for a file in inches, 1000 for metres
  int mesh_index = -1;  ///< which mesh of a multi-mesh file; -1 joins them all
  /// Wall-clock seconds assimp may take on the file (in its child process) before the file is refused
  /// as taking too long; 0: no limit.
  double time_limit_s = 600;
};

/// The imported mesh and what was noticed about it. Problems that still allow planning are warnings.
struct ImportedMesh {
  TriangleMesh mesh;
  int meshes_in_file = 0;
  int degenerate_triangles_dropped = 0;  ///< zero-area triangles (collinear or repeated vertices)
  int boundary_edges = 0;                ///< edges of one triangle only: the mesh is open
  int non_manifold_edges = 0;            ///< edges of three triangles or more
  std::vector<std::string> warnings;
};

/// True when the file's extension names a format assimp can import.
[[nodiscard]] bool is_mesh_file(const std::filesystem::path& file);

/// Loads, triangulates and joins identical vertices (assimp), applies the scene's node transforms,
/// scales, drops zero-area triangles.
/// @throw InputError naming the file when it cannot be read, is not a mesh, is truncated, holds only
/// points or lines, has non-finite coordinates, names a mesh index it does not have, crashes assimp or
/// takes it longer than the time limit.
[[nodiscard]] ImportedMesh import_mesh(const std::filesystem::path& file, const MeshImportOptions& options = {});

}  // namespace vcrf
