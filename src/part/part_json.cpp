#include "part/part_json.h"

#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "vcrf/error.h"

namespace vcrf {

Part part_from_json(const std::string& text, const std::string& origin) {
  return part_from_document(json_document(text, origin), origin);
}

Part part_from_document(const nlohmann::json& doc, const std::string& origin) {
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

}  // namespace vcrf
