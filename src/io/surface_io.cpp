#include "vcrf/surface_io.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/face_json.h"
#include "io/file_reading.h"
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

NamedSurface load_surface(const std::string& spec) {
  const auto& names = paper_surface_names();
  if (std::find(names.begin(), names.end(), spec) != names.end()) return {paper_surface(spec), spec, true};
  const std::string reason = why_unreadable(spec);
  if (!reason.empty())
    throw InputError("cannot read surface '" + spec + "': " + reason +
                     " (and not a built-in name: convex, concave, saddle)");
  return {parse_bezier_json(read_whole_file(spec, "surface"), spec), spec, false};
}

}  // namespace vcrf
