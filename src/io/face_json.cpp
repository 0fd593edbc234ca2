#include "io/face_json.h"

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/file_reading.h"
#include "vcrf/error.h"
#include "vcrf/input_limits.h"

namespace vcrf {

nlohmann::json json_document(const std::string& text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": malformed JSON: " + e.what());
  }
}

nlohmann::json json_document_in_file(const std::string& file, const std::string& what) {
  require_readable(file, what);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + what + " '" + file + "'");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    if (in.bad()) throw InputError("cannot read " + what + " '" + file + "' (read failed)");
    throw InputError(file + ": malformed JSON: " + e.what());
  }
  return doc;
}
namespace {

using nlohmann::json;

std::string index(const std::string& name, size_t i) { return name + "[" + std::to_string(i) + "]"; }

/// The object's "type" string, or "" when there is none (or it is not a string).
std::string type_of(const json& object) {
  const auto it = object.find("type");
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// control_points: rows of [x, y, z] points, every coordinate a finite number within
/// +-kMaxCoordinateMm. The net's shape (rectangular, large enough) is the patch's to check.
std::vector<std::vector<Vec3>> control_net_from_json(const json& object, const std::string& origin) {
  const auto it = object.find("control_points");
  if (it == object.end() || !it->is_array()) throw InputError(origin + ": \"control_points\" must be an array of rows");
  const json& rows = *it;
  std::vector<std::vector<Vec3>> net;
  net.reserve(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].is_array()) throw InputError(origin + ": control_points[" + std::to_string(i) + "] is not an array");
    std::vector<Vec3> row;
    row.reserve(rows[i].size());
    for (size_t j = 0; j < rows[i].size(); ++j) {
      const json& p = rows[i][j];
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
  return net;
}

/// A member that must be an array of numbers ("knots_u").
std::vector<double> numbers_from_json(const json& object, const std::string& name, const std::string& origin) {
  const auto it = object.find(name);
  if (it == object.end()) throw InputError(origin + ": \"" + name + "\" is missing (an array of knots)");
  if (!it->is_array()) throw InputError(origin + ": \"" + name + "\" must be an array of numbers");
  std::vector<double> out;
  out.reserve(it->size());
  for (size_t i = 0; i < it->size(); ++i) {
    if (!(*it)[i].is_number()) throw InputError(origin + ": " + index(name, i) + " is not a number");
    out.push_back((*it)[i].get<double>());
  }
  return out;
}

/// "degree": [p, q], two integers (their range is the patch's to check, within +-1e6 here so that
/// they fit an int).
void degrees_from_json(const json& object, const std::string& origin, int& p, int& q) {
  const auto it = object.find("degree");
  if (it == object.end() || !it->is_array() || it->size() != 2)
    throw InputError(origin + ": \"degree\" must be [p, q], the degrees along u and v");
  int* out[2] = {&p, &q};
  for (size_t k = 0; k < 2; ++k) {
    const json& d = (*it)[k];
    const std::string where = origin + ": " + index("degree", k);
    if (!d.is_number_integer()) throw InputError(where + " is not an integer");
    const bool in_range = d.is_number_unsigned()
                              ? d.get<std::uint64_t>() <= 1000000u
                              : (d.get<std::int64_t>() >= -1000000 && d.get<std::int64_t>() <= 1000000);
    if (!in_range)
      throw InputError(where + " is out of range: degrees are at most 15");
    *out[k] = static_cast<int>(d.get<std::int64_t>());
  }
}

/// "weights": rows of numbers, or absent.
std::vector<std::vector<double>> weights_from_json(const json& object, const std::string& origin) {
  const auto it = object.find("weights");
  if (it == object.end()) return {};
  if (!it->is_array()) throw InputError(origin + ": \"weights\" must be an array of rows of numbers");
  std::vector<std::vector<double>> weights;
  for (size_t i = 0; i < it->size(); ++i) {
    const json& row = (*it)[i];
    if (!row.is_array()) throw InputError(origin + ": " + index("weights", i) + " is not an array");
    std::vector<double> values;
    for (size_t j = 0; j < row.size(); ++j) {
      if (!row[j].is_number())
        throw InputError(origin + ": " + index("weights", i) + "[" + std::to_string(j) + "] is not a number");
      values.push_back(row[j].get<double>());
    }
    weights.push_back(std::move(values));
  }
  return weights;
}

}  // namespace

BezierPatch bezier_from_json(const json& object, const std::string& origin) {
  if (!object.is_object()) throw InputError(origin + ": expected a JSON object with \"type\" and \"control_points\"");
  if (type_of(object) != "bezier") throw InputError(origin + ": \"type\" must be \"bezier\"");
  auto net = control_net_from_json(object, origin);
  try {
    return BezierPatch(std::move(net));
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  }
}

NurbsPatch nurbs_from_json(const json& object, const std::string& origin) {
  if (!object.is_object()) throw InputError(origin + ": expected a JSON object with \"type\": \"nurbs\"");
  if (type_of(object) != "nurbs") throw InputError(origin + ": \"type\" must be \"nurbs\"");
  NurbsData data;
  degrees_from_json(object, origin, data.degree_u, data.degree_v);
  data.knots_u = numbers_from_json(object, "knots_u", origin);
  data.knots_v = numbers_from_json(object, "knots_v", origin);
  data.control_points = control_net_from_json(object, origin);
  data.weights = weights_from_json(object, origin);
  return NurbsPatch(std::move(data), origin);
}

std::shared_ptr<const Face> face_from_json(const json& object, const std::string& origin) {
  if (!object.is_object())
    throw InputError(origin + ": expected a JSON object with a \"type\" (\"bezier\" or \"nurbs\")");
  const std::string type = type_of(object);
  if (type == "bezier") return std::make_shared<const BezierPatch>(bezier_from_json(object, origin));
  if (type == "nurbs") return std::make_shared<const NurbsPatch>(nurbs_from_json(object, origin));
  if (!object.contains("type")) throw InputError(origin + ": \"type\" is missing (\"bezier\" or \"nurbs\")");
  throw InputError(origin + ": \"type\" must be \"bezier\" or \"nurbs\", not " + object["type"].dump());
}

}  // namespace vcrf
