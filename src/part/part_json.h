// A part from the text of a surface JSON file: one face ({"type": "bezier"} or {"type": "nurbs"}) or a
// part of several ({"type": "part", "patches": [face, ...]}), docs/file-formats.md. load_part
// (vcrf/part_io.h) reads the file and comes here; the fuzz target tests/fuzz/fuzz_surface_json.cpp
// feeds text directly.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "vcrf/part.h"

namespace vcrf {

/// `origin` names the file in every message.
/// @throw InputError for malformed JSON, a missing or unknown "type", and whatever the face readers
/// (io/face_json.h) refuse.
[[nodiscard]] Part part_from_json(const std::string& text, const std::string& origin);
/// As part_from_json, from the parsed document (load_part parses the file as a stream).
[[nodiscard]] Part part_from_document(const nlohmann::json& doc, const std::string& origin);

}  // namespace vcrf
