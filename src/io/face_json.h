// Faces from their JSON objects: {"type": "bezier", ...} and {"type": "nurbs", ...}
// (docs/file-formats.md). The one place that reads a face's JSON: the surface file reader and the
// part reader both come through here.
#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "vcrf/bezier_patch.h"
#include "vcrf/face.h"
#include "vcrf/nurbs_patch.h"

namespace vcrf {

/// The JSON document in `text`. @throw InputError "origin: malformed JSON: ..." if it does not parse.
[[nodiscard]] nlohmann::json json_document(const std::string& text, const std::string& origin);

/// The JSON document in `file`, parsed as it is read (its text is never held besides the document);
/// `what` names the file's kind in messages. @throw InputError "cannot read WHAT 'FILE': REASON", or
/// "FILE: malformed JSON: ...".
[[nodiscard]] nlohmann::json json_document_in_file(const std::string& file, const std::string& what);

/// The face an object describes, by its "type". `origin` names the object in every message
/// ("part.json: patches[1]"), followed by the JSON path of the problem ("knots_u[3] is smaller than
/// knots_u[2]").
/// @throw InputError for a missing or unknown "type" and for everything the two readers below refuse.
[[nodiscard]] std::shared_ptr<const Face> face_from_json(const nlohmann::json& object, const std::string& origin);

/// {"type": "bezier", "control_points": [[[x, y, z], ...], ...]}.
/// @throw InputError for another type, a missing or malformed net, non-numbers, non-finite or
/// too-distant coordinates, and what BezierPatch refuses.
[[nodiscard]] BezierPatch bezier_from_json(const nlohmann::json& object, const std::string& origin);

/// {"type": "nurbs", "degree": [p, q], "knots_u": [...], "knots_v": [...], "control_points": [...],
/// "weights": [...] (optional)}.
/// @throw InputError for another type, missing or malformed members, and what NurbsPatch refuses.
[[nodiscard]] NurbsPatch nurbs_from_json(const nlohmann::json& object, const std::string& origin);

}  // namespace vcrf
