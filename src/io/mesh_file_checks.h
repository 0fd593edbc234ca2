// Checks of a PLY or OFF file's structure made before assimp reads it. assimp trusts the counts in a
// header (it reserves what a header claims, and reads past the data it has when a file is truncated) and
// the vertex indices of a face (its triangulation reads vertices[index] unchecked), so a hostile file can
// exhaust memory or crash it. These checks walk the file once, in constant memory.
#pragma once

#include <filesystem>

namespace vcrf {

/// For a .ply or .off file: the header's element counts fit the file's size, the data holds every element
/// the header declares, and every face's vertex indices name a vertex of the file. Other formats pass.
/// @throw InputError naming the file and the problem.
void check_mesh_file_structure(const std::filesystem::path& file);

}  // namespace vcrf
