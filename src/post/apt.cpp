// The APT CL writer. CUTTER/d,r,e,f,a,b,h is APT's 7-parameter tool: d the diameter, r the corner
// radius, e and f the corner centre's distance from the axis and height above the tip, a and b the
// bottom and side angles, h the height. A round-insert torus (Ro, Ri) is d = 2 (Ro + Ri), r = f = Ri,
// e = Ro, a = b = 0 (docs/file-formats.md).
#include "vcrf/post/apt.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "post/fixed_number.h"
#include "post/motion_groups.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

/// The smallest axis z component a retract along the axis may have: nearer horizontal it would travel
/// far sideways to gain height, so the retract goes straight up instead.
constexpr double kMinRetractAxisZ = 0.1;

class ClWriter {
 public:
  explicit ClWriter(int decimals) : decimals_(decimals) {}
  void record(const std::string& text) { out_ << text << "\n"; }
  void go_to(const Vec3& p, const Vec3& axis) {
    out_ << "GOTO/" << n(p.x()) << "," << n(p.y()) << "," << n(p.z()) << "," << n(axis.x()) << "," << n(axis.y())
         << "," << n(axis.z()) << "\n";
  }
  [[nodiscard]] std::string n(double v) const { return fixed_number(v, decimals_); }
  [[nodiscard]] std::string text() const { return out_.str(); }

 private:
  int decimals_;
  std::ostringstream out_;
};

/// `p` moved along its axis (or straight up when the axis is near horizontal) to `safe_z`, never down.
Vec3 retract_point(const ToolPosition& p, double safe_z) {
  const Vec3 dir = p.axis.z() >= kMinRetractAxisZ ? Vec3(p.axis.normalized()) : Vec3::UnitZ();
  return p.tip + std::max(0.0, (safe_z - p.tip.z()) / dir.z()) * dir;
}

std::string part_name(const std::string& name) {
  std::string s;
  for (char c : name)
    if (c != ',' && c != '\n' && c != '\r') s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s.empty() ? "VCRF" : s;
}

}  // namespace

std::string toolpath_to_apt(const Toolpath& path, const Cutter& cutter, const AptOptions& o) {
  if (!(o.cut_feed_mm_per_min > 0) || !std::isfinite(o.cut_feed_mm_per_min))
    throw InputError("APT: the cut feed must be a positive number");
  if (o.safe_z_mm && !std::isfinite(*o.safe_z_mm)) throw InputError("APT: the safe height must be finite");
  const double h = o.tool_height_mm.value_or(2 * cutter.ri);
  if (!(h > 0) || !std::isfinite(h)) throw InputError("APT: the tool height must be a positive number");
  double highest = -INFINITY;
  for (const ToolPosition& p : path.positions) highest = std::max(highest, p.tip.z());
  const double safe_z = o.safe_z_mm.value_or(highest + kAptDefaultSafeClearanceMm);

  if (o.plunge_feed_mm_per_min && (!(*o.plunge_feed_mm_per_min > 0) || !std::isfinite(*o.plunge_feed_mm_per_min)))
    throw InputError("APT: the plunge feed must be a positive number");
  const double plunge = o.plunge_feed_mm_per_min.value_or(o.cut_feed_mm_per_min);

  ClWriter w(o.decimals);
  w.record("$$ vcrf toolpath: two-contact positions (VCRF), " + std::string(to_string(cutter.kind)) + " cutter");
  w.record("PARTNO/" + part_name(o.part_name));
  w.record("UNITS/MM");
  w.record("MULTAX/ON");
  w.record("CUTTER/" + w.n(2 * (cutter.ro + cutter.ri)) + "," + w.n(cutter.ri) + "," + w.n(cutter.ro) + "," +
           w.n(cutter.ri) + "," + w.n(0) + "," + w.n(0) + "," + w.n(h));
  double feed = 0;  // the FEDRAT in force; a RAPID applies to its next GOTO only, the FEDRAT is repeated after it
  const auto move = [&](MoveKind kind, const Vec3& tip, const Vec3& axis) {
    if (kind == MoveKind::Rapid) {
      w.record("RAPID");
      feed = 0;
    } else if (const double f = kind == MoveKind::Plunge ? plunge : o.cut_feed_mm_per_min; f != feed) {
      w.record("FEDRAT/" + w.n(f) + ",MMPM");
      feed = f;
    }
    w.go_to(tip, axis);
  };
  int commented_pass = -1;
  for (const auto& group : split_into_motion_groups(path)) {
    if (group.front().pass != commented_pass) w.record("$$ pass " + std::to_string(commented_pass = group.front().pass));
    // From the safe height down along the first row's axis, the rows by their kinds, back up.
    move(MoveKind::Rapid, retract_point(group.front(), safe_z), group.front().axis);
    move(descent_to(group.front()), group.front().tip, group.front().axis);
    for (std::size_t i = 1; i < group.size(); ++i) move(move_to(group[i - 1], group[i]), group[i].tip, group[i].axis);
    move(MoveKind::Rapid, retract_point(group.back(), safe_z), group.back().axis);
  }
  w.record("END");
  w.record("FINI");
  return w.text();
}

}  // namespace vcrf
