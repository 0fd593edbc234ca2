#include "vcrf/surface_io.h"

#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "vcrf/error.h"

namespace vcrf {

BezierPatch parse_bezier_json(const std::string& text, const std::string& origin) {
  return bezier_from_json(json_document(text, origin), origin);
}

}  // namespace vcrf
