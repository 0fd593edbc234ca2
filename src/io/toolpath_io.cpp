#include "vcrf/toolpath_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "io/file_reading.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr int kCsvFields = 19;

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double parse_double(const std::string& s, const std::string& where) {
  double x = 0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(first, last, x);
  if (ec != std::errc() || ptr != last || !std::isfinite(x))
    throw InputError(where + ": '" + s + "' is not a finite number");
  return x;
}

int parse_int(const std::string& s, const std::string& where) {
  int x = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size()) throw InputError(where + ": '" + s + "' is not an integer");
  return x;
}

ContactStatus status_from_string(const std::string& s, const std::string& where) {
  for (ContactStatus st : {ContactStatus::TwoContacts, ContactStatus::LimitedAtP, ContactStatus::SingleContact,
                           ContactStatus::FlatContact, ContactStatus::NoSurface, ContactStatus::Lift,
                           ContactStatus::Blended, ContactStatus::Link, ContactStatus::BodyCollision,
                           ContactStatus::Interference})
    if (to_string(st) == s) return st;
  throw InputError(where + ": unknown status '" + s + "'");
}

PositionKind kind_from_field(const std::string& s, const std::string& where) {
  try {
    return position_kind_from_string(s);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

/// Reads the rows one line at a time: a toolpath of gigabytes is never held as text.
Toolpath parse_csv(std::istream& in, const std::string& origin) {
  std::string line;
  if (!std::getline(in, line)) throw InputError(origin + ": empty toolpath file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != toolpath_csv_header())
    throw InputError(origin + ": line 1 is not the vcrf toolpath header '" + toolpath_csv_header() + "'");
  Toolpath path;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const std::string where = origin + ":" + std::to_string(lineno);
    auto f = split_csv_line(line);
    if (static_cast<int>(f.size()) != kCsvFields)
      throw InputError(where + ": expected " + std::to_string(kCsvFields) + " fields, found " + std::to_string(f.size()));
    ToolPosition p;
    p.pass = parse_int(f[0], where + " pass");
    p.index = parse_int(f[1], where + " index");
    p.kind = kind_from_field(f[2], where);
    auto d = [&](int k) { return parse_double(f[k], where + " field " + std::to_string(k + 1)); };
    p.footprint = Vec2(d(3), d(4));
    p.tip = Vec3(d(5), d(6), d(7));
    p.axis = Vec3(d(8), d(9), d(10));
    if (std::abs(p.axis.norm() - 1) > 1e-6) throw InputError(where + ": the axis is not a unit vector");
    p.drop_z = d(11);
    p.tilt_deg = d(12);
    auto point = [&](int k) -> std::optional<Vec3> {
      const bool empty = f[k].empty() && f[k + 1].empty() && f[k + 2].empty();
      if (empty) return std::nullopt;
      return Vec3(d(k), d(k + 1), d(k + 2));
    };
    p.p1 = point(13);
    p.p2 = point(16);
    if (p.kind == PositionKind::Lift) p.status = ContactStatus::Lift;
    else if (is_link(p.kind)) p.status = ContactStatus::Link;
    else if (p.p2) p.status = ContactStatus::TwoContacts;
    else if (!p.p1) p.status = ContactStatus::NoSurface;
    else p.status = ContactStatus::SingleContact;
    path.positions.push_back(p);
  }
  return path;
}

ToolpathProvenance provenance_from_json(const nlohmann::json& j, const std::string& origin) {
  ToolpathProvenance out;
  if (j.contains("cutter") && !j["cutter"].is_null()) {
    const auto& c = j["cutter"];
    Cutter cutter;
    cutter.kind = cutter_kind_from_string(c.at("model").get<std::string>());
    cutter.ro = c.at("ro_mm").get<double>();
    cutter.ri = c.at("ri_mm").get<double>();
    try {
      cutter.validate();
    } catch (const InputError& e) {
      throw InputError(origin + ": provenance cutter: " + e.what());
    }
    out.cutter = cutter;
  }
  out.surface = j.value("surface", std::string());
  out.units = j.value("units", std::string("mm"));
  if (out.units != "mm") throw InputError(origin + ": provenance units '" + out.units + "' (only mm is known)");
  if (j.contains("options"))
    for (const auto& [key, value] : j["options"].items()) out.options[key] = value.get<std::string>();
  return out;
}

nlohmann::json provenance_json(const ToolpathProvenance& p) {
  nlohmann::json j;
  j["cutter"] = p.cutter ? nlohmann::json{{"model", std::string(to_string(p.cutter->kind))},
                                          {"ro_mm", p.cutter->ro},
                                          {"ri_mm", p.cutter->ri}}
                         : nlohmann::json(nullptr);
  j["surface"] = p.surface;
  j["units"] = p.units;
  j["options"] = nlohmann::json::object();
  for (const auto& [key, value] : p.options) j["options"][key] = value;
  return j;
}

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

/// An integer field: a number with no fraction that fits an int (nlohmann would convert 1e20 or 2.5
/// to an int silently, or with undefined behaviour).
int json_int(const nlohmann::json& j, const char* key, const std::string& origin) {
  const nlohmann::json& v = j.at(key);
  if (v.is_number_integer() || v.is_number_unsigned()) {
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                               : v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                     v.get<std::int64_t>() <= std::numeric_limits<int>::max())
      return static_cast<int>(v.get<std::int64_t>());
  } else if (v.is_number_float()) {
    const double x = v.get<double>();
    if (x == std::floor(x) && x >= std::numeric_limits<int>::min() && x <= std::numeric_limits<int>::max())
      return static_cast<int>(x);
  } else {
    throw InputError(origin + ": field '" + key + "' must be an integer, found " + v.dump());
  }
  throw InputError(origin + ": field '" + key + "' must be an integer from " + std::to_string(std::numeric_limits<int>::min()) +
                   " to " + std::to_string(std::numeric_limits<int>::max()) + ", found " + v.dump());
}

ToolPosition position_from_json(const nlohmann::json& j, const std::string& origin) {
  ToolPosition p;
  p.pass = json_int(j, "pass", origin);
  p.index = json_int(j, "index", origin);
  p.kind = kind_from_field(j.at("kind").get<std::string>(), origin);
  auto v3 = [&](const char* key) {
    const auto& a = j.at(key);
    Vec3 v(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
    if (!v.allFinite()) throw InputError(origin + ": field '" + key + "' is not finite");
    return v;
  };
  const auto& fp = j.at("footprint");
  p.footprint = Vec2(fp.at(0).get<double>(), fp.at(1).get<double>());
  p.tip = v3("tip");
  p.axis = v3("axis");
  if (std::abs(p.axis.norm() - 1) > 1e-6) throw InputError(origin + ": an axis is not a unit vector");
  p.drop_z = j.at("drop_z").get<double>();
  p.tilt_deg = j.at("tilt_deg").get<double>();
  if (!p.footprint.allFinite() || !std::isfinite(p.drop_z) || !std::isfinite(p.tilt_deg))
    throw InputError(origin + ": footprint, drop_z or tilt_deg is not finite");
  if (j.contains("p1") && !j["p1"].is_null()) p.p1 = v3("p1");
  if (j.contains("p2") && !j["p2"].is_null()) p.p2 = v3("p2");
  const auto face_index = [&](const char* key) {
    if (!j.contains(key)) return -1;
    const auto& f = j[key];
    if (!f.is_number_integer() || f.get<long long>() < 0 || f.get<long long>() > 1000000000)
      throw InputError(origin + ": '" + key + "' must be a face index from 0");
    return f.get<int>();
  };
  p.p1_face = face_index("p1_face");
  p.p2_face = face_index("p2_face");
  p.status = status_from_string(j.at("status").get<std::string>(), origin);
  return p;
}

/// Parsed as a stream, a position at a time: each is turned into a ToolPosition as soon as its object
/// ends and dropped from the document, which thus never holds the positions (a toolpath of gigabytes as
/// a JSON document would take ten times that).
Toolpath parse_json(std::istream& text, const std::string& origin) {
  using Event = nlohmann::json::parse_event_t;
  Toolpath path;
  bool in_positions = false;
  const auto take_positions = [&](int depth, Event event, nlohmann::json& parsed) {
    if (depth == 1 && event == Event::key) in_positions = parsed == "positions";
    if (!in_positions || depth != 2 || event != Event::object_end) return true;
    try {
      path.positions.push_back(position_from_json(parsed, origin));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(origin + ": not a vcrf toolpath: " + e.what());
    }
    return false;  // not kept in the document
  };
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text, take_positions);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": malformed JSON: " + e.what());
  }
  try {
    if (!doc.is_object() || !doc.contains("positions"))
      throw InputError(origin + ": not a vcrf toolpath: no \"positions\"");
    if (!doc["positions"].is_array() || !doc["positions"].empty())
      throw InputError(origin + ": not a vcrf toolpath: \"positions\" must be an array of objects");
    if (doc.contains("provenance")) path.provenance = provenance_from_json(doc["provenance"], origin);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": not a vcrf toolpath: " + e.what());
  }
  return path;
}

}  // namespace

std::string_view to_string(ContactStatus status) {
  switch (status) {
    case ContactStatus::TwoContacts: return "two-contacts";
    case ContactStatus::LimitedAtP: return "limited-at-p";
    case ContactStatus::SingleContact: return "single-contact";
    case ContactStatus::FlatContact: return "flat-contact";
    case ContactStatus::NoSurface: return "no-surface";
    case ContactStatus::Lift: return "lift";
    case ContactStatus::Blended: return "blended";
    case ContactStatus::Link: return "link";
    case ContactStatus::BodyCollision: return "body-collision";
    case ContactStatus::Interference: return "interference";
  }
  return "?";
}

std::string_view to_string(PositionKind kind) {
  switch (kind) {
    case PositionKind::Cut: return "cut";
    case PositionKind::Lift: return "lift";
    case PositionKind::Retract: return "retract";
    case PositionKind::Rapid: return "rapid";
    case PositionKind::Approach: return "approach";
  }
  return "?";
}

PositionKind position_kind_from_string(std::string_view name) {
  for (PositionKind k : {PositionKind::Cut, PositionKind::Lift, PositionKind::Retract, PositionKind::Rapid,
                         PositionKind::Approach})
    if (to_string(k) == name) return k;
  throw InputError("kind must be cut, lift, retract, rapid or approach, found '" + std::string(name) + "'");
}

const std::string& toolpath_csv_header() {
  static const std::string header =
      "pass,index,kind,fx,fy,tip_x,tip_y,tip_z,axis_x,axis_y,axis_z,drop_z,tilt_deg,p1_x,p1_y,p1_z,p2_x,p2_y,p2_z";
  return header;
}

namespace {

/// The CSV has no status column: a cut row refused for the tool's body or by the planner's final check
/// would read back as a cut, and a post would drive the tool into the part. Such a toolpath is written
/// as JSON only.
void refuse_csv_of_refused_cuts(const Toolpath& path) {
  for (const ContactStatus status : {ContactStatus::BodyCollision, ContactStatus::Interference}) {
    const auto refused = std::count_if(path.positions.begin(), path.positions.end(), [&](const ToolPosition& p) {
      return p.kind == PositionKind::Cut && p.status == status;
    });
    if (refused > 0)
      throw InputError(std::to_string(refused) + " cut position" + (refused == 1 ? " is" : "s are") + " refused " +
                       (status == ContactStatus::BodyCollision ? "for the tool's body" : "by the planner's final check") +
                       " (status " + std::string(to_string(status)) +
                       "), which CSV cannot say (it would read back as a cut): write JSON (--format json or an --out "
                       "ending in .json), or plan as motion");
  }
}

nlohmann::json position_json(const ToolPosition& p) {
  nlohmann::json j;
  j["pass"] = p.pass;
  j["index"] = p.index;
  j["kind"] = std::string(to_string(p.kind));
  j["status"] = std::string(to_string(p.status));
  j["footprint"] = {p.footprint.x(), p.footprint.y()};
  j["tip"] = vec_json(p.tip);
  j["axis"] = vec_json(p.axis);
  j["drop_z"] = p.drop_z;
  j["tilt_deg"] = p.tilt_deg;
  j["p1"] = p.p1 ? vec_json(*p.p1) : nlohmann::json(nullptr);
  j["p2"] = p.p2 ? vec_json(*p.p2) : nlohmann::json(nullptr);
  if (p.p1 && p.p1_face >= 0) j["p1_face"] = p.p1_face;
  if (p.p2 && p.p2_face >= 0) j["p2_face"] = p.p2_face;
  return j;
}

/// The document without its positions (an empty array in their place).
nlohmann::json document_json(const Toolpath& path) {
  nlohmann::json doc;
  doc["format"] = "vcrf-toolpath";
  doc["version"] = 1;
  doc["units"] = {{"length", "mm"}, {"angle", "deg"}};
  doc["provenance"] = provenance_json(path.provenance);
  doc["positions"] = nlohmann::json::array();
  return doc;
}

constexpr int kJsonIndent = 1;  // nlohmann writes doubles with round-trip (17 significant digit) precision

}  // namespace

void write_toolpath_csv(const Toolpath& path, std::ostream& out) {
  refuse_csv_of_refused_cuts(path);
  out << toolpath_csv_header() << "\n";
  auto point = [&](const std::optional<Vec3>& p) {
    if (!p) return std::string(",,");
    return number(p->x()) + "," + number(p->y()) + "," + number(p->z());
  };
  std::string row;
  for (const ToolPosition& p : path.positions) {
    row = std::to_string(p.pass) + "," + std::to_string(p.index) + "," + std::string(to_string(p.kind));
    for (double x : {p.footprint.x(), p.footprint.y(), p.tip.x(), p.tip.y(), p.tip.z(), p.axis.x(), p.axis.y(),
                     p.axis.z(), p.drop_z, p.tilt_deg}) {
      row += ',';
      row += number(x);
    }
    row += ',';
    row += point(p.p1);
    row += ',';
    row += point(p.p2);
    row += '\n';
    out << row;
  }
}

void write_toolpath_json(const Toolpath& path, std::ostream& out) {
  // The document as nlohmann's dump(1) writes it, a position at a time: the positions array is the
  // document's one array of objects, at depth 1, so each position is its own dump(1) indented by two.
  const std::string doc = document_json(path).dump(kJsonIndent);
  const std::string empty = "\"positions\": []";
  const std::size_t at = doc.find(empty);
  if (at == std::string::npos || path.positions.empty()) {
    out << doc << "\n";
    return;
  }
  out << doc.substr(0, at) << "\"positions\": [\n";
  std::string text;
  for (std::size_t k = 0; k < path.positions.size(); ++k) {
    text = position_json(path.positions[k]).dump(kJsonIndent);
    out << (k == 0 ? "  " : ",\n  ");
    std::size_t from = 0;
    for (std::size_t nl = text.find('\n'); nl != std::string::npos; from = nl + 1, nl = text.find('\n', from))
      out.write(text.data() + from, static_cast<std::streamsize>(nl + 1 - from)) << "  ";
    out.write(text.data() + from, static_cast<std::streamsize>(text.size() - from));
  }
  out << "\n ]" << doc.substr(at + empty.size()) << "\n";
}

std::string toolpath_to_csv(const Toolpath& path) {
  std::ostringstream out;
  write_toolpath_csv(path, out);
  return std::move(out).str();
}

std::string toolpath_to_json(const Toolpath& path) {
  nlohmann::json doc = document_json(path);
  for (const ToolPosition& p : path.positions) doc["positions"].push_back(position_json(p));
  return doc.dump(kJsonIndent) + "\n";
}

void write_toolpath(const Toolpath& path, const std::filesystem::path& file, ToolpathFormat format) {
  if (format == ToolpathFormat::Csv) refuse_csv_of_refused_cuts(path);  // before the file is touched
  write_file_atomically(file, [&](std::ostream& out) {
    if (format == ToolpathFormat::Csv) write_toolpath_csv(path, out);
    else write_toolpath_json(path, out);
  });
}

Toolpath read_toolpath(const std::filesystem::path& file) {
  require_readable(file, "toolpath file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read toolpath file '" + file.string() + "'");
  // Streamed, never read whole: the first character that is not blank says JSON or CSV.
  in >> std::ws;
  const int first = in.peek();
  if (first == std::ifstream::traits_type::eof()) {
    if (in.bad()) throw InputError("cannot read toolpath file '" + file.string() + "' (read failed)");
    throw InputError(file.string() + ": empty toolpath file");
  }
  Toolpath path = first == '{' ? parse_json(in, file.string()) : parse_csv(in, file.string());
  if (in.bad()) throw InputError("cannot read toolpath file '" + file.string() + "' (read failed)");
  return path;
}

void check_planned_cutter(const Toolpath& path, const Cutter& cutter, const std::string& origin) {
  const std::optional<Cutter>& planned = path.provenance.cutter;
  if (!planned) return;
  constexpr double kRelative = 1e-12;  // radii are written with round-trip precision
  const auto same = [](double a, double b) { return std::abs(a - b) <= kRelative * std::max(std::abs(a), std::abs(b)); };
  if (planned->kind == cutter.kind && same(planned->ro, cutter.ro) && same(planned->ri, cutter.ri)) return;
  const auto describe = [](const Cutter& c) {
    return std::string(to_string(c.kind)) + " Ro " + number(c.ro) + " mm, Ri " + number(c.ri) + " mm";
  };
  throw InputError(origin + ": this toolpath was planned for the " + describe(*planned) + " cutter, not the " +
                   describe(cutter) + " given (--cutter, --ro, --ri)");
}

ToolpathFormat toolpath_format_from_string(const std::string& name) {
  if (name == "csv") return ToolpathFormat::Csv;
  if (name == "json") return ToolpathFormat::Json;
  throw InputError("unknown toolpath format '" + name + "' (known: csv, json)");
}

}  // namespace vcrf
