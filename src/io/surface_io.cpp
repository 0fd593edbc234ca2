#include "vcrf/surface_io.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/file_reading.h"
#include "vcrf/error.h"
#include "vcrf/input_limits.h"

namespace vcrf {

BezierPatch parse_bezier_json(const std::string& text, const std::string& origin) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object()) throw InputError(origin + ": expected a JSON object with \"type\" and \"control_points\"");
  if (doc.value("type", std::string()) != "bezier")
    throw InputError(origin + ": \"type\" must be \"bezier\"");
  if (!doc.contains("control_points") || !doc["control_points"].is_array())
    throw InputError(origin + ": \"control_points\" must be an array of rows");
  std::vector<std::vector<Vec3>> net;
  const auto& rows = doc["control_points"];
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].is_array()) throw InputError(origin + ": control_points[" + std::to_string(i) + "] is not an array");
    std::vector<Vec3> row;
    for (size_t j = 0; j < rows[i].size(); ++j) {
      const auto& p = rows[i][j];
      const std::string where = origin + ": control_points[" + std::to_string(i) + "][" + std::to_string(j) + "]";
      if (!p.is_array() || p.size() != 3) throw InputError(where + " must be [x, y, z]");
      Vec3 v;
      for (int k = 0; k < 3; ++k) {
        // JSON has no NaN literal; a string such as "nan" or a null is reported as what it is.
        if (!p[k].is_number()) throw InputError(where + " coordinate " + std::to_string(k) + " is not a number");
        v[k] = p[k].get<double>();
      }
      if (!v.allFinite()) throw InputError(where + " is not finite");
      if (v.cwiseAbs().maxCoeff() > kMaxCoordinateMm)
        throw InputError(where + " is too far out: coordinates must lie within +-1e9 mm (their squares and "
                         "products must not overflow)");
      row.push_back(v);
    }
    net.push_back(std::move(row));
  }
  try {
    return BezierPatch(std::move(net));
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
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
