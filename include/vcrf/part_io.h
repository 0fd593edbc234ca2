// Loading a part named on the command line: a paper surface by name, a surface JSON file (Bézier,
// NURBS or a multi-patch part, docs/file-formats.md), a STEP/IGES file or a mesh file.
#pragma once

#include <string>

#include "vcrf/cad_import.h"
#include "vcrf/mesh_import.h"
#include "vcrf/part.h"

namespace vcrf {

struct PartLoadOptions {
  MeshImportOptions mesh;  ///< mesh files
  CadImportOptions cad;    ///< STEP and IGES files
};

/// @throw InputError naming the file and the problem.
[[nodiscard]] Part load_part(const std::string& spec, const PartLoadOptions& options = {});

}  // namespace vcrf
