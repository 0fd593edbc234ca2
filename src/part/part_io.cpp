#include "vcrf/part_io.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "io/file_reading.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

/// A surface JSON file: one face ({"type": "bezier"} or {"type": "nurbs"}) or a part of several
/// ({"type": "part", "patches": [face, ...]}).
Part part_from_json(const nlohmann::json& doc, const std::string& origin) {
  if (!doc.is_object()) throw InputError(origin + ": expected a JSON object with a \"type\"");
  const auto type = doc.find("type");
  if (type == doc.end() || !type->is_string())
    throw InputError(origin + ": \"type\" must be \"bezier\", \"nurbs\" or \"part\"");
  std::vector<PartFace> faces;
  if (type->get<std::string>() == "part") {
    const auto patches = doc.find("patches");
    if (patches == doc.end() || !patches->is_array())
      throw InputError(origin + ": a part needs \"patches\": an array of bezier or nurbs objects");
    if (patches->empty()) throw InputError(origin + ": \"patches\" is empty: a part needs at least one patch");
    for (std::size_t k = 0; k < patches->size(); ++k) {
      const std::string where = origin + ": patches[" + std::to_string(k) + "]";
      std::shared_ptr<const Face> face = face_from_json((*patches)[k], where);
      faces.push_back(PartFace{face, {}, "patch " + std::to_string(k) + " (" + std::string(face->kind()) + ")"});
    }
  } else {
    std::shared_ptr<const Face> face = face_from_json(doc, origin);
    faces.push_back(PartFace{face, {}, std::string(face->kind())});
  }
  Part part = Part::of_faces(origin, std::move(faces));
  if (part.faces().size() > 1) {
    std::string kinds;
    for (const PartFace& f : part.faces()) kinds += (kinds.empty() ? "" : ", ") + f.label;
    part.add_note(std::to_string(part.faces().size()) + " patches: " + kinds);
  }
  return part;
}

}  // namespace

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
  return part_from_json(json_document_in_file(spec, "surface"), spec);
}

}  // namespace vcrf
