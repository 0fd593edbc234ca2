// format_verify_report: the verifier's report as one screen of text (both verifiers, faces and meshes).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "verify/report_building.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr int kListedFailures = 8;  // failing positions and moves listed by the report

/// " on patch 2" for a point on a face of a part of several faces; "" for one face or a mesh.
std::string on_face(const VerifyReport& report, int face) {
  if (report.faces < 2 || face < 0 || face >= static_cast<int>(report.face_labels.size())) return "";
  return " on " + report.face_labels[face];
}

/// ", grid 41 x 41", ", 4 faces, 6724 samples" or ", mesh of 2 triangles".
std::string sampling_of(const VerifyReport& report) {
  if (report.faces == 0) return ", mesh of " + std::to_string(report.grid_u) + " triangles";
  if (report.faces == 1) return ", grid " + std::to_string(report.grid_u) + " x " + std::to_string(report.grid_v);
  return ", " + std::to_string(report.faces) + " faces, " + std::to_string(report.samples) + " samples";
}

const PositionCheck* find_check(const VerifyReport& report, int position) {
  for (const PositionCheck& c : report.checks)
    if (c.position == position) return &c;
  return nullptr;
}

std::string name_position(const VerifyReport& report, int position) {
  const PositionCheck* c = find_check(report, position);
  if (c == nullptr) return "none";
  return "position " + std::to_string(position) + " (pass " + std::to_string(c->pass) + ", index " +
         std::to_string(c->index) + ")";
}

std::string mm(double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, std::abs(x) < 1e-3 && x != 0 ? "%.3g mm" : "%.6f mm", x);
  return buf;
}

std::string contact_errors_of(const PositionCheck& c) {
  std::string s;
  if (c.has_p1) s += "p1 to surface " + mm(c.p1_surface_mm) + ", to tool " + mm(c.p1_tool_mm);
  if (c.has_p1 && c.has_p2) s += "; ";
  if (c.has_p2) s += "p2 to surface " + mm(c.p2_surface_mm) + ", to tool " + mm(c.p2_tool_mm);
  return s;
}

void list_failures(std::ostringstream& out, const VerifyReport& report, bool gouges) {
  const int total = gouges ? report.gouging : report.contacts_off;
  if (total == 0) return;
  out << (gouges ? "  first gouging positions:" : "  first positions with a contact off:") << "\n";
  int listed = 0;
  for (const PositionCheck& c : report.checks) {
    if (!(gouges ? c.gouge : c.contact_off)) continue;
    if (listed++ == kListedFailures) break;
    out << "    " << name_position(report, c.position) << ": ";
    if (gouges)
      out << "depth " << mm(c.max_penetration_mm) << " at " << verify::describe(c.worst_point)
          << on_face(report, c.worst_face) << "\n";
    else
      out << contact_errors_of(c) << "\n";
  }
  if (total > kListedFailures) out << "    ... and " << total - kListedFailures << " more\n";
}

/// 1520 -> "1,520".
std::string with_thousands(long long n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return n < 0 ? "-" + out : out;
}

/// "pass 3 index 17 and index 18 (rows 120 and 121)", or "pass 3 index 40 and pass 4 index 0 (...)".
std::string name_move(const MoveCheck& m) {
  std::string s = "pass " + std::to_string(m.from_pass) + " index " + std::to_string(m.from_index) + " and ";
  if (m.to_pass != m.from_pass) s += "pass " + std::to_string(m.to_pass) + " ";
  return s + "index " + std::to_string(m.to_index) + " (rows " + std::to_string(m.from) + " and " +
         std::to_string(m.to) + ")";
}

std::string depth_along(const VerifyReport& report, const MoveCheck& m) {
  char s_text[32];
  std::snprintf(s_text, sizeof s_text, "%.4g", m.s);
  return mm(m.max_penetration_mm) + " between " + name_move(m) + " at s = " + s_text + ", at " +
         verify::describe(m.worst_point) + on_face(report, m.worst_face);
}

void describe_motion(std::ostringstream& out, const VerifyReport& report) {
  if (!report.motion_checked) {
    out << "  motion: not checked (positions only)\n";
    return;
  }
  out << "  motion: " << with_thousands(report.moves_checked) << " moves checked, "
      << with_thousands(report.moves_gouging) << " gouge; worst ";
  if (report.worst_move < 0)
    out << "none (no surface in reach of any move)\n";
  else
    out << depth_along(report, report.moves[report.worst_move]) << "\n";
  out << "    (" << with_thousands(report.motion_poses) << " poses measured, sub-steps moving the cutter at most "
      << mm(report.largest_sub_step_mm) << ")\n";
  if (report.moves_gouging == 0) return;
  out << "  first gouging moves:\n";
  int listed = 0;
  for (const MoveCheck& m : report.moves) {
    if (!m.gouge) continue;
    if (listed++ == kListedFailures) break;
    out << "    depth " << depth_along(report, m) << "\n";
  }
  if (report.moves_gouging > kListedFailures)
    out << "    ... and " << report.moves_gouging - kListedFailures << " more\n";
}

void describe_body(std::ostringstream& out, const VerifyReport& report) {
  out << "  tool body (body face, body, shank, holder): " << report.body_collisions.size() << " collisions\n";
  int listed = 0;
  for (const BodyCollisionCheck& c : report.body_collisions) {
    if (listed++ == kListedFailures) {
      out << "    ... and " << report.body_collisions.size() - kListedFailures << " more\n";
      break;
    }
    out << "    the " << c.cylinder << " meets the part at row " << c.from << " (pass " << c.pass << ", index "
        << c.index << ")";
    if (c.to >= 0) out << ", moving to row " << c.to << " (at s " << c.s << ")";
    out << ": point " << verify::describe(c.point) << " " << mm(c.depth_mm) << " inside it\n";
  }
}

}  // namespace

std::string format_verify_report(const VerifyReport& report, const VerifyOptions& options) {
  std::ostringstream out;
  out << "gouge verification: " << (report.passed ? "PASSED" : "FAILED") << "  (tolerance "
      << mm(options.tolerance_mm) << ", sample spacing " << mm(options.sample_spacing_mm)
      << sampling_of(report)
      << ")\n";
  if (report.nothing_to_check)
    out << "  nothing to check: the toolpath has no cut row (" << report.positions
        << " rows, all lifts or links): not passed\n";
  out << "  positions " << report.positions << " (cut " << report.cut_positions << ", links and lifts "
      << report.positions - report.cut_positions << "), checked " << report.checked << " with surface in reach, "
      << report.with_p1 << " with p1, " << report.with_p2 << " with p2\n";
  out << "  gouging positions: " << report.gouging << "; deepest penetration ";
  if (report.worst_gouge_position < 0)
    out << "none (no surface in reach of any cut position)\n";
  else
    out << mm(report.worst_gouge_mm) << " at " << name_position(report, report.worst_gouge_position) << ", point "
        << verify::describe(report.worst_gouge_point) << on_face(report, report.worst_gouge_face) << "\n";
  if (report.faces > 0 && report.checked > 0 && !report.second_order_bound)
    out << "  bound: not proved (a face of a kind without second-derivative bounds: the deepest samples refined "
           "only)\n";
  if (report.checked > 0 && report.second_order_bound) {  // parts of faces and meshes
    const double slack = verify::depth_bound_slack(options);
    out << "  bound: exhaustive search (" << (report.second_order_bound ? "second" : "first") << "-order cell bounds, slack "
        << mm(slack) << ", " << with_thousands(report.bound_cells) << " cells): every true depth within "
        << mm(report.worst_bound_gap_mm) << " above the depth found; " << report.undecided << " undecided\n";
  }
  out << "  contacts off: " << report.contacts_off << "; worst contact error ";
  if (report.worst_contact_position < 0)
    out << "none (no contacts given)\n";
  else
    out << mm(report.worst_contact_error_mm) << " at " << name_position(report, report.worst_contact_position)
        << "\n";
  describe_motion(out, report);
  describe_body(out, report);
  list_failures(out, report, true);
  list_failures(out, report, false);
  return out.str();
}

}  // namespace vcrf
