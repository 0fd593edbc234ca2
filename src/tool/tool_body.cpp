#include "vcrf/tool_body.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {
namespace {

void check_section(const std::optional<CylinderSection>& s, const char* what) {
  if (!s) return;
  const auto ok = [](double v) { return std::isfinite(v) && v > 0 && v <= kMaxToolSectionMm; };
  if (!ok(s->diameter_mm) || !ok(s->length_mm)) {
    std::ostringstream msg;
    msg << "the " << what << " must have a positive, finite diameter and length of at most " << kMaxToolSectionMm
        << " mm (diameter " << s->diameter_mm << " mm, length " << s->length_mm << " mm)";
    throw InputError(msg.str());
  }
}

/// The whole of `text` as a number (strtod's syntax, "inf" included), else nullopt.
std::optional<double> whole_number(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

}  // namespace

void ToolBody::validate(const Cutter& cutter) const {
  std::ostringstream msg;
  if (body_face_mm && !(std::isfinite(*body_face_mm) && *body_face_mm >= 0 && *body_face_mm <= cutter.ri))
    msg << "the body face must lie 0 to Ri = " << cutter.ri << " mm above the tip, not " << *body_face_mm << " mm";
  else if (!(body_length_mm > 0) || (std::isfinite(body_length_mm) && body_length_mm > kMaxToolSectionMm))
    msg << "the body length must be positive, at most " << kMaxToolSectionMm << " mm or without end (inf), not "
        << body_length_mm << " mm";
  else if (std::isinf(body_length_mm) && (shank || holder))
    msg << "a shank or holder stands on the body's top: give the body a length (--body-length)";
  if (!msg.str().empty()) throw InputError(msg.str());
  check_section(shank, "shank");
  check_section(holder, "holder");
}

std::vector<ToolCylinder> ToolBody::cylinders(const Cutter& cutter) const {
  validate(cutter);
  std::vector<ToolCylinder> out;
  const double face = body_face_mm.value_or(cutter.ri);
  if (cutter.ro > cutter.ri && face < cutter.ri) out.push_back({"body face", cutter.ro - cutter.ri, face, cutter.ri});
  double top = cutter.ri + body_length_mm;
  out.push_back({"body", cutter.ro, cutter.ri, top});
  for (const auto& [section, name] : {std::pair{&shank, "shank"}, std::pair{&holder, "holder"}}) {
    if (!*section) continue;
    out.push_back({name, (*section)->diameter_mm / 2, top, top + (*section)->length_mm});
    top += (*section)->length_mm;
  }
  return out;
}

CylinderSection parse_cylinder_section(std::string_view text, std::string_view option) {
  const std::size_t comma = text.find(',');
  const auto bad = [&] {
    return InputError("--" + std::string(option) + " must be DIAMETER,LENGTH in mm (e.g. 20,40), not '" +
                      std::string(text) + "'");
  };
  if (comma == std::string_view::npos) throw bad();
  const std::optional<double> d = whole_number(text.substr(0, comma)), l = whole_number(text.substr(comma + 1));
  if (!d || !l) throw bad();
  return CylinderSection{*d, *l};
}

double parse_length_or_inf(std::string_view text, std::string_view option) {
  const std::optional<double> v = whole_number(text);
  if (!v || std::isnan(*v))
    throw InputError("--" + std::string(option) + " must be a length in mm or inf, not '" + std::string(text) + "'");
  return *v;
}

}  // namespace vcrf
