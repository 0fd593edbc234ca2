#include "vcrf/surface_io.h"

#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "vcrf/error.h"

namespace vcrf {

BezierPatch parse_bezier_json(const std::string& text, const std::string& origin) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": malformed JSON: " + e.what());
  }
  return bezier_from_json(doc, origin);
}

}  // namespace vcrf
