#include "vcrf/planner_surface.h"

#include "vcrf/error.h"
#include "vcrf/mesh_surface.h"
#include "vcrf/patch_surface.h"
#include "vcrf/smoothed_mesh_surface.h"

namespace vcrf {

MeshModel mesh_model_from_string(const std::string& name) {
  if (name == "exact") return MeshModel::Exact;
  if (name == "smooth") return MeshModel::Smooth;
  throw InputError("unknown --mesh-model '" + name + "' (known: exact, smooth)");
}

std::unique_ptr<PartSurface> planner_surface(const Part& part, double spacing_mm, MeshModel model) {
  if (const TriangleMesh* mesh = part.mesh()) {
    if (model == MeshModel::Smooth) return std::make_unique<SmoothedMeshSurface>(*mesh, spacing_mm);
    return std::make_unique<MeshSurface>(*mesh, spacing_mm);
  }
  return std::make_unique<PatchSurface>(part.faces(), spacing_mm);
}

}  // namespace vcrf
