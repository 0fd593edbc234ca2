// The planner's view of a part: its samples and exact surface (vcrf/part_surface.h).
#pragma once

#include <memory>
#include <string>

#include "vcrf/part.h"
#include "vcrf/part_surface.h"

namespace vcrf {

/// How a mesh part is planned on: as itself (exact) or as the smooth surface it approximates
/// (docs/meshes.md). Parts of faces are always exact.
enum class MeshModel { Exact, Smooth };

/// "exact" or "smooth". @throw InputError for any other name.
[[nodiscard]] MeshModel mesh_model_from_string(const std::string& name);

/// The part sampled about `spacing_mm` apart. @throw InputError for a bad spacing or a degenerate face.
[[nodiscard]] std::unique_ptr<PartSurface> planner_surface(const Part& part, double spacing_mm,
                                                           MeshModel model = MeshModel::Exact);

}  // namespace vcrf
