// Reading a machine file (JSON, docs/post-processing.md "Machine files").
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "io/file_reading.h"
#include "vcrf/error.h"
#include "vcrf/post/machine.h"

namespace vcrf {
namespace {

using Json = nlohmann::json;

/// Refuses keys that are not in `known`: a misspelt key must not silently fall back to a default.
void refuse_unknown_keys(const Json& object, const std::set<std::string>& known, const std::string& where) {
  for (const auto& [key, value] : object.items())
    if (!known.count(key)) throw InputError(where + ": unknown key \"" + key + "\"");
}

const Json& required(const Json& object, const std::string& key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(where + ": missing key \"" + key + "\"");
  return *it;
}

double finite_number(const Json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + " must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(where + " is not finite");
  return x;
}

double positive_number(const Json& value, const std::string& where) {
  const double x = finite_number(value, where);
  if (!(x > 0)) throw InputError(where + " must be positive");
  return x;
}

Vec3 point(const Json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) throw InputError(where + " must be [x, y, z]");
  return {finite_number(value[0], where + "[0]"), finite_number(value[1], where + "[1]"),
          finite_number(value[2], where + "[2]")};
}

AxisRange range(const Json& limits, const std::string& axis, const std::string& where) {
  const std::string at = where + " \"" + axis + "\"";
  const Json& value = required(limits, axis, where);
  if (!value.is_array() || value.size() != 2) throw InputError(at + " must be [min, max]");
  const AxisRange r{finite_number(value[0], at + " min"), finite_number(value[1], at + " max")};
  if (!(r.min <= r.max)) throw InputError(at + ": min must not exceed max");
  return r;
}

int decimals(const Json& value, const std::string& where) {
  if (!value.is_number_integer() || value.get<int>() < 0 || value.get<int>() > 12)
    throw InputError(where + " must be an integer from 0 to 12");
  return value.get<int>();
}

Machine parse(const Json& doc) {
  if (!doc.is_object()) throw InputError("expected a JSON object");
  Machine m;
  const Json& family = required(doc, "family", "machine");
  if (!family.is_string()) throw InputError("\"family\" must be a string");
  m.family = kinematic_family_from_string(family.get<std::string>());
  const bool table_table = m.family != KinematicFamily::HeadTableBC;
  const std::string tilt(1, tilt_axis_letter(m.family));
  std::set<std::string> known = {"format", "version", "name", "family", "tool_length_mm", "part_origin_mm",
                                 "c_axis_point_mm", "limits", "feeds", "spindle_rpm", "safe_z_mm", "number_format"};
  known.insert(table_table ? "tilt_axis_point_mm" : "head_pivot_length_mm");
  refuse_unknown_keys(doc, known, "machine (" + std::string(to_string(m.family)) + ")");
  if (doc.contains("format") && doc["format"] != "vcrf-machine") throw InputError("\"format\" must be \"vcrf-machine\"");
  if (doc.contains("version") && doc["version"] != 1) throw InputError("\"version\" must be 1");
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) throw InputError("\"name\" must be a string");
    m.name = doc["name"].get<std::string>();
    // The name is written in G-code comments: a newline would start a program line of its own.
    for (const char c : m.name)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        throw InputError("\"name\" must be one line of printable text (it has a control character such as a newline)");
  }
  m.tool_length_mm = positive_number(required(doc, "tool_length_mm", "machine"), "\"tool_length_mm\"");
  m.part_origin_mm = point(required(doc, "part_origin_mm", "machine"), "\"part_origin_mm\"");
  m.c_axis_point_mm = point(required(doc, "c_axis_point_mm", "machine"), "\"c_axis_point_mm\"");
  if (table_table)
    m.tilt_axis_point_mm = point(required(doc, "tilt_axis_point_mm", "machine"), "\"tilt_axis_point_mm\"");
  else
    m.head_pivot_length_mm =
        finite_number(required(doc, "head_pivot_length_mm", "machine"), "\"head_pivot_length_mm\"");
  if (m.head_pivot_length_mm < 0) throw InputError("\"head_pivot_length_mm\" must not be negative");

  const Json& limits = required(doc, "limits", "machine");
  if (!limits.is_object()) throw InputError("\"limits\" must be an object");
  refuse_unknown_keys(limits, {"X", "Y", "Z", tilt, "C"}, "\"limits\"");
  m.limits = {range(limits, "X", "\"limits\""), range(limits, "Y", "\"limits\""), range(limits, "Z", "\"limits\""),
              range(limits, tilt, "\"limits\""), range(limits, "C", "\"limits\"")};
  if (m.limits.tilt.min < -180 || m.limits.tilt.max > 180)
    throw InputError("\"limits\" \"" + tilt + "\" must lie within [-180, 180] degrees");

  const Json& feeds = required(doc, "feeds", "machine");
  if (!feeds.is_object()) throw InputError("\"feeds\" must be an object");
  refuse_unknown_keys(feeds, {"cut_mm_per_min", "plunge_mm_per_min", "rapid_mm_per_min"}, "\"feeds\"");
  m.cut_feed_mm_per_min = positive_number(required(feeds, "cut_mm_per_min", "\"feeds\""), "\"feeds\" \"cut_mm_per_min\"");
  if (feeds.contains("plunge_mm_per_min"))
    m.plunge_feed_mm_per_min = positive_number(feeds["plunge_mm_per_min"], "\"feeds\" \"plunge_mm_per_min\"");
  if (feeds.contains("rapid_mm_per_min"))
    m.rapid_feed_mm_per_min = positive_number(feeds["rapid_mm_per_min"], "\"feeds\" \"rapid_mm_per_min\"");
  if (doc.contains("spindle_rpm")) m.spindle_rpm = positive_number(doc["spindle_rpm"], "\"spindle_rpm\"");

  m.safe_z_mm = finite_number(required(doc, "safe_z_mm", "machine"), "\"safe_z_mm\"");
  if (!m.limits.z.contains(m.safe_z_mm)) throw InputError("\"safe_z_mm\" is outside the Z limits");
  if (doc.contains("number_format")) {
    const Json& f = doc["number_format"];
    if (!f.is_object()) throw InputError("\"number_format\" must be an object");
    refuse_unknown_keys(f, {"linear_decimals", "angular_decimals"}, "\"number_format\"");
    if (f.contains("linear_decimals")) m.linear_decimals = decimals(f["linear_decimals"], "\"linear_decimals\"");
    if (f.contains("angular_decimals")) m.angular_decimals = decimals(f["angular_decimals"], "\"angular_decimals\"");
  }
  return m;
}

}  // namespace

std::string_view to_string(KinematicFamily family) {
  switch (family) {
    case KinematicFamily::TableTableAC: return "table-table-ac";
    case KinematicFamily::TableTableBC: return "table-table-bc";
    case KinematicFamily::HeadTableBC: return "head-table-bc";
  }
  return "?";
}

KinematicFamily kinematic_family_from_string(std::string_view name) {
  for (KinematicFamily f : {KinematicFamily::TableTableAC, KinematicFamily::TableTableBC, KinematicFamily::HeadTableBC})
    if (to_string(f) == name) return f;
  throw InputError("unknown kinematic family \"" + std::string(name) +
                   "\" (known: table-table-ac, table-table-bc, head-table-bc)");
}

char tilt_axis_letter(KinematicFamily family) { return family == KinematicFamily::TableTableAC ? 'A' : 'B'; }

Machine machine_from_json(const std::string& text, const std::string& origin) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(origin + ": malformed JSON: " + e.what());
  }
  try {
    return parse(doc);
  } catch (const InputError& e) {
    throw InputError(origin + ": " + e.what());
  } catch (const Json::exception& e) {
    throw InputError(origin + ": " + e.what());
  }
}

Machine read_machine(const std::filesystem::path& file) {
  return machine_from_json(read_whole_file(file, "machine file"), "machine file '" + file.string() + "'");
}

}  // namespace vcrf
