// The G-code writer: inverse kinematics position by position, retracts and approaches between passes.
#include "vcrf/post/gcode.h"

#include <span>
#include <sstream>
#include <vector>

#include "post/fixed_number.h"
#include "post/passes.h"
#include "vcrf/error.h"
#include "vcrf/post/kinematics.h"

namespace vcrf {
namespace {

/// A retract along a tool axis this close to horizontal (machine z component) would run far sideways
/// before reaching the safe Z; such a machine setup is refused rather than written.
constexpr double kMinRetractAxisZ = 0.1;

std::string where(const ToolPosition& p) {
  return "pass " + std::to_string(p.pass) + " index " + std::to_string(p.index);
}

class ProgramWriter {
 public:
  explicit ProgramWriter(const Machine& m) : m_(m), tilt_(tilt_axis_letter(m.family)) {}

  /// A comment. Its text can come from a machine file: a parenthesis would end or nest the comment and a
  /// control character (a newline) would start a line of its own, so they become '[', ']' and ' '.
  void comment(std::string text) {
    for (char& c : text) c = c == '(' ? '[' : c == ')' ? ']' : static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
    out_ << "(" << text << ")\n";
  }
  void line(const std::string& text) { out_ << text << "\n"; }

  /// A cutting move to `a` at the cut feed.
  void cut(const MachineAxes& a) { move("G1", a, m_.cut_feed_mm_per_min); }

  /// A retract or approach: G0, or G1 at the rapid feed when the machine file sets one.
  void rapid(const MachineAxes& a, bool rotaries_only = false) {
    if (m_.rapid_feed_mm_per_min) move("G1", a, *m_.rapid_feed_mm_per_min, rotaries_only);
    else move("G0", a, 0, rotaries_only);
  }

  /// A rapid move of Z alone.
  void rapid_to_z(double z) {
    out_ << (m_.rapid_feed_mm_per_min ? "G1" : "G0") << " Z" << lin(z);
    feed(m_.rapid_feed_mm_per_min.value_or(0));
    out_ << "\n";
  }

  [[nodiscard]] std::string text() const { return out_.str(); }

 private:
  /// The F word when the feed changes (F is modal); G0 moves have none.
  void feed(double f) {
    if (f > 0 && f != current_feed_) {
      out_ << " F" << fixed_number(f, 1);
      current_feed_ = f;
    }
  }

  void move(const char* g, const MachineAxes& a, double f, bool rotaries_only = false) {
    out_ << g;
    if (!rotaries_only)
      out_ << " X" << lin(a.x) << " Y" << lin(a.y) << " Z" << lin(a.z);
    out_ << " " << tilt_ << ang(a.tilt_deg) << " C" << ang(a.c_deg);
    feed(f);
    out_ << "\n";
  }
  std::string lin(double v) const { return fixed_number(v, m_.linear_decimals); }
  std::string ang(double v) const { return fixed_number(v, m_.angular_decimals); }

  const Machine& m_;
  char tilt_;
  double current_feed_ = 0;
  std::ostringstream out_;
};

/// `a` moved along the machine tool axis until the gauge point is at the safe Z (never downwards).
MachineAxes retracted(const Machine& m, const MachineAxes& a, const std::string& context) {
  const Vec3 axis = machine_tool_axis(m, a.tilt_deg);
  if (axis.z() < kMinRetractAxisZ)
    throw InputError(context + ": the tool axis is too close to horizontal to retract along it");
  const double s = std::max(0.0, (m.safe_z_mm - a.z) / axis.z());
  MachineAxes r = a;
  r.x += s * axis.x(), r.y += s * axis.y(), r.z += s * axis.z();
  if (const auto bad = linear_limit_violation(m, r)) throw InputError(context + ": " + *bad);
  return r;
}

/// The part's top is at least as high as its highest tip: at safe Z a vertical tool's tip must be above
/// every tip of the program, or the moves between passes at safe Z run through the part.
void check_tip_below_safe_z(const Machine& m, const MachineAxes& a, const ToolPosition& p) {
  const double tip_z = a.z - m.tool_length_mm * machine_tool_axis(m, a.tilt_deg).z();
  if (tip_z > m.safe_z_mm - m.tool_length_mm)
    throw InputError(where(p) + ": the tip is at machine Z " + fixed_number(tip_z, 4) + ", above safe Z less the tool length (" +
                     fixed_number(m.safe_z_mm - m.tool_length_mm, 4) + "): \"safe_z_mm\" is below the part");
}

InverseKinematicsResult solve(const Machine& m, const ToolPosition& p, const MachineAxes& previous) {
  InverseKinematicsResult ik = inverse_kinematics(m, {p.tip, p.axis}, previous);
  std::ostringstream at;
  at << where(p) << " (tip " << p.tip.x() << " " << p.tip.y() << " " << p.tip.z() << ", axis " << p.axis.x() << " "
     << p.axis.y() << " " << p.axis.z() << ")";
  if (!ik.axes) throw InputError(at.str() + ": " + ik.failure);
  if (const auto bad = linear_limit_violation(m, *ik.axes)) throw InputError(at.str() + ": " + *bad);
  return ik;
}

/// The machine axes of a pass. Positions with the axis along C (the vertical lifts) keep C constant;
/// those that open the pass take the C of its first tilted position, so that C turns at the safe Z
/// before the approach rather than beside the part on the way in.
std::vector<MachineAxes> solve_pass(const Machine& m, std::span<const ToolPosition> pass, MachineAxes previous) {
  std::vector<MachineAxes> axes;
  std::size_t leading_singular = 0;
  for (const ToolPosition& p : pass) {
    const InverseKinematicsResult ik = solve(m, p, previous);
    if (ik.singular && leading_singular == axes.size()) ++leading_singular;
    axes.push_back(previous = *ik.axes);
  }
  if (leading_singular > 0 && leading_singular < axes.size()) {
    const double c = axes[leading_singular].c_deg;
    for (std::size_t i = 0; i < leading_singular; ++i) {
      const MachineAxes turned = linear_axes_for(m, pass[i].tip, axes[i].tilt_deg, c);
      if (m.limits.c.contains(c) && !linear_limit_violation(m, turned)) axes[i] = turned;
    }
  }
  return axes;
}

}  // namespace

std::string toolpath_to_gcode(const Toolpath& path, const Cutter& cutter, const Machine& m) {
  ProgramWriter w(m);
  w.line("%");
  w.comment("vcrf 5-axis program, machine " + (m.name.empty() ? std::string("unnamed") : m.name) + ", family " +
            std::string(to_string(m.family)));
  w.comment(std::string(to_string(cutter.kind)) + " cutter Ro " + fixed_number(cutter.ro, 4) + " Ri " +
            fixed_number(cutter.ri, 4) + " mm, gauge to tip " + fixed_number(m.tool_length_mm, 4) + " mm");
  w.comment("X Y Z are the spindle gauge point: no tool length compensation");
  w.line("G21 G90 G94 G17 G49");
  if (m.spindle_rpm) w.line("S" + fixed_number(*m.spindle_rpm, 0) + " M3");
  w.rapid_to_z(m.safe_z_mm);  // from wherever the program starts, straight up first
  MachineAxes previous{0, 0, m.safe_z_mm, 0, 0};
  for (const auto& pass : split_into_passes(path)) {
    w.comment("pass " + std::to_string(pass.front().pass));
    const std::vector<MachineAxes> axes = solve_pass(m, pass, previous);
    for (std::size_t i = 0; i < axes.size(); ++i) check_tip_below_safe_z(m, axes[i], pass[i]);
    // Turn the rotaries at the safe Z, then come down along the pass's first axis.
    w.rapid(axes.front(), /*rotaries_only=*/true);
    w.rapid(retracted(m, axes.front(), "approach to " + where(pass.front())));
    for (const MachineAxes& a : axes) w.cut(a);
    w.rapid(previous = retracted(m, axes.back(), "retract after " + where(pass.back())));
  }
  if (m.spindle_rpm) w.line("M5");
  w.line("M30");
  w.line("%");
  return w.text();
}

}  // namespace vcrf
