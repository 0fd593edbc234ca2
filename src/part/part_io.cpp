#include "vcrf/part_io.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "io/file_reading.h"
#include "part/part_json.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"

namespace vcrf {

Part load_part(const std::string& spec, const PartLoadOptions& options) {
  const auto& names = paper_surface_names();
  if (std::find(names.begin(), names.end(), spec) != names.end()) {
    Part part = Part::of_faces(spec, {PartFace{std::make_shared<BezierPatch>(paper_surface(spec)), {}, "bezier"}});
    part.set_built_in(true);
    return part;
  }
  if (is_cad_file(spec)) return import_cad(spec, options.cad);
  if (is_mesh_file(spec)) {
    ImportedMesh imported = import_mesh(spec, options.mesh);
    Part part = Part::of_mesh(spec, std::move(imported.mesh));
    for (const std::string& w : imported.warnings) part.add_note("warning: " + w);
    return part;
  }
  const std::string reason = why_unreadable(spec);
  if (!reason.empty())
    throw InputError("cannot read surface '" + spec + "': " + reason +
                     " (and not a built-in name: convex, concave, saddle)");
  return part_from_document(json_document_in_file(spec, "surface"), spec);
}

}  // namespace vcrf
