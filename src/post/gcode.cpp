// The G-code writer: motion groups (a segment and its links, or a pass of the paper's scheme), one
// continuous rotary solution per group or split run, the safe Z between them, cut blocks subdivided
// until the machine's joint-linear interpolation holds the planned motion (docs/post-processing.md).
#include "vcrf/post/gcode.h"

#include <cmath>
#include <numbers>
#include <span>
#include <sstream>
#include <vector>

#include "post/block_subdivision.h"
#include "post/fixed_number.h"
#include "post/motion_groups.h"
#include "post/rotary_runs.h"
#include "vcrf/error.h"
#include "vcrf/post/kinematics.h"

namespace vcrf {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A retract along a tool axis this close to horizontal (machine z component) would run far sideways
/// before reaching the safe Z; such a machine setup is refused rather than written.
constexpr double kMinRetractAxisZ = 0.1;

/// Inverse time: a block whose tip moves less than this (a C turn in place near the singularity) is
/// timed by its gauge point's travel instead, and no block by less than this length.
constexpr double kMinTimedLengthMm = 1e-3;

std::string where(const ToolPosition& p) {
  std::ostringstream s;
  s << "pass " << p.pass << " index " << p.index << " (" << p.tip.x() << " " << p.tip.y() << " " << p.tip.z() << ")";
  return s.str();
}

class ProgramWriter {
 public:
  ProgramWriter(const Machine& m, const GcodeOptions& o, std::ostream& out)
      : m_(m), o_(o), tilt_(tilt_axis_letter(m.family)), out_(out) {}

  /// A comment. Its text can come from a machine file: a parenthesis would end or nest the comment and a
  /// control character (a newline) would start a line of its own, so they become '[', ']' and ' '.
  void comment(std::string text) {
    for (char& c : text) c = c == '(' ? '[' : c == ')' ? ']' : static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
    out_ << "(" << text << ")\n";
  }
  void line(const std::string& text) { out_ << text << "\n"; }

  /// A feed move to `a` at `feed` mm/min (with G93: F = 1 / the block's minutes at that feed).
  void feed_move(const MachineAxes& a, double feed) {
    if (o_.inverse_time) {
      set_mode("G93");
      const Vec3 tip_from = forward_kinematics(m_, last_).tip, tip_to = forward_kinematics(m_, a).tip;
      double length = (tip_to - tip_from).norm();
      if (length < kMinTimedLengthMm)
        length = std::max(kMinTimedLengthMm, Vec3(a.x - last_.x, a.y - last_.y, a.z - last_.z).norm());
      move("G1", a);
      out_ << " F" << fixed_number(feed / length, 4) << "\n";
      return;
    }
    move("G1", a);
    feed_word(feed);
    out_ << "\n";
  }

  /// A retract or approach: G0, or G1 at the rapid feed when the machine file sets one.
  void rapid(const MachineAxes& a, bool rotaries_only = false) {
    if (o_.inverse_time) set_mode("G94");
    move(m_.rapid_feed_mm_per_min ? "G1" : "G0", a, rotaries_only);
    feed_word(m_.rapid_feed_mm_per_min.value_or(0));
    out_ << "\n";
  }

  /// A rapid move of Z alone (machine coordinates: before any tool centre point control).
  void rapid_to_z(double z) {
    out_ << (m_.rapid_feed_mm_per_min ? "G1" : "G0") << " Z" << lin(z);
    feed_word(m_.rapid_feed_mm_per_min.value_or(0));
    out_ << "\n";
    last_.z = z;
    ++records_;
  }

  [[nodiscard]] int records() const { return records_; }

 private:
  void set_mode(const char* mode) {
    if (mode_ == mode) return;
    mode_ = mode;
    line(mode);
    current_feed_ = 0;  // F must be given again after a feed mode change
  }

  /// The F word when the feed changes (F is modal); G0 moves have none.
  void feed_word(double f) {
    if (f > 0 && f != current_feed_) {
      out_ << " F" << fixed_number(f, 1);
      current_feed_ = f;
    }
  }

  void move(const char* g, const MachineAxes& a, bool rotaries_only = false) {
    out_ << g;
    if (!rotaries_only) {
      // RTCP: the tip in the part frame; otherwise the gauge point in machine coordinates.
      const Vec3 p = o_.rtcp ? forward_kinematics(m_, a).tip : Vec3(a.x, a.y, a.z);
      out_ << " X" << lin(p.x()) << " Y" << lin(p.y()) << " Z" << lin(p.z());
    }
    out_ << " " << tilt_ << ang(a.tilt_deg) << " C" << ang(a.c_deg);
    if (!rotaries_only) last_ = a;
    else last_.tilt_deg = a.tilt_deg, last_.c_deg = a.c_deg;
    ++records_;
  }
  std::string lin(double v) const { return fixed_number(v, m_.linear_decimals); }
  std::string ang(double v) const { return fixed_number(v, m_.angular_decimals); }

  const Machine& m_;
  const GcodeOptions& o_;
  char tilt_;
  double current_feed_ = 0;
  std::string mode_ = "G94";
  MachineAxes last_;
  int records_ = 0;
  std::ostream& out_;  // the program, written as it is made
};

/// `a` moved along the machine tool axis until the gauge point is at the safe Z (never downwards).
/// The part's top is at least as high as its highest tip: at safe Z a vertical tool's tip must be above
/// every tip of the program, or the moves between segments at safe Z run through the part.
void check_tip_below_safe_z(const Machine& m, const MachineAxes& a, const ToolPosition& p) {
  const double tip_z = a.z - m.tool_length_mm * machine_tool_axis(m, a.tilt_deg).z();
  if (tip_z > m.safe_z_mm - m.tool_length_mm)
    throw InputError(where(p) + ": the tip is at machine Z " + fixed_number(tip_z, 4) + ", above safe Z less the tool length (" +
                     fixed_number(m.safe_z_mm - m.tool_length_mm, 4) + "): \"safe_z_mm\" is below the part");
}

MachineAxes retracted(const Machine& m, const MachineAxes& a, const std::string& context) {
  const Vec3 axis = machine_tool_axis(m, a.tilt_deg);
  if (axis.z() < kMinRetractAxisZ)
    throw InputError(context + ": the tool axis is too close to horizontal to retract along it");
  const double s = std::max(0.0, (m.safe_z_mm - a.z) / axis.z());
  MachineAxes r = a;
  r.x += s * axis.x(), r.y += s * axis.y(), r.z += s * axis.z();
  r = rounded_as_written(m, r);
  if (const auto bad = linear_limit_violation(m, r)) throw InputError(context + ": " + *bad);
  return r;
}

void check_options(const GcodeOptions& o) {
  if (!(o.linearisation_tolerance_mm > 0) || !std::isfinite(o.linearisation_tolerance_mm))
    throw InputError("the linearisation tolerance must be a positive number of mm");
  if (!(o.axis_tolerance_deg > 0) || !std::isfinite(o.axis_tolerance_deg))
    throw InputError("the axis tolerance must be a positive number of degrees");
}

/// The error for row `p`, the first of its group that no rotary solution within the limits holds
/// (with the inverse kinematics' reasons when the row alone has none).
[[noreturn]] void refuse_unsolvable(const Machine& m, const ToolPosition& p, const MachineAxes& previous) {
  const InverseKinematicsResult ik = inverse_kinematics(m, {p.tip, p.axis}, previous);
  std::ostringstream at;
  at << where(p) << ", axis " << p.axis.x() << " " << p.axis.y() << " " << p.axis.z();
  throw InputError(at.str() + ": " + (ik.failure.empty() ? "no rotary solution holds it with its neighbours" : ik.failure));
}

class GcodePoster {
 public:
  GcodePoster(const Machine& m, const GcodeOptions& o, std::ostream& out) : m_(m), o_(o), w_(m, o, out) {
    tol_.tip_mm = o.linearisation_tolerance_mm;
    tol_.axis_rad = o.axis_tolerance_deg / kDegPerRad;
    tol_.rtcp = o.rtcp;
  }

  void header(const Cutter& cutter) {
    w_.line("%");
    w_.comment("vcrf 5-axis program, machine " + (m_.name.empty() ? std::string("unnamed") : m_.name) + ", family " +
               std::string(to_string(m_.family)));
    w_.comment(std::string(to_string(cutter.kind)) + " cutter Ro " + fixed_number(cutter.ro, 4) + " Ri " +
               fixed_number(cutter.ri, 4) + " mm, gauge to tip " + fixed_number(m_.tool_length_mm, 4) + " mm");
    if (o_.rtcp) w_.comment("RTCP: X Y Z are the tool tip in the part frame; the controller does the kinematics");
    else w_.comment("X Y Z are the spindle gauge point: no tool length compensation");
    w_.comment("cut blocks hold the tip within " + fixed_number(o_.linearisation_tolerance_mm, 4) + " mm and the axis within " +
               fixed_number(o_.axis_tolerance_deg, 4) + " deg of the planned motion");
    w_.line("G21 G90 G94 G17 G49");
    if (m_.spindle_rpm) w_.line("S" + fixed_number(*m_.spindle_rpm, 0) + " M3");
    w_.rapid_to_z(m_.safe_z_mm);  // from wherever the program starts, straight up first
    if (o_.rtcp) w_.line("G43.4 H1");
  }

  void group(std::span<const ToolPosition> rows) {
    std::vector<Vec3> axes;
    for (const ToolPosition& p : rows) axes.push_back(p.axis);
    const std::vector<RotaryRun> runs = rotary_runs(m_, axes, previous_);
    const std::size_t covered = runs.empty() ? 0 : runs.back().end;
    if (covered < rows.size()) refuse_unsolvable(m_, rows[covered], runs.empty() ? previous_ : runs.back().rotaries.back());
    if (rows.front().pass != commented_pass_) w_.comment("pass " + std::to_string(commented_pass_ = rows.front().pass));
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (r > 0) split_warning(rows, runs[r]);
      run(rows, runs[r]);
    }
  }

  GcodeReport finish() {
    if (o_.rtcp) w_.line("G49");
    if (o_.inverse_time) w_.line("G94");
    if (m_.spindle_rpm) w_.line("M5");
    w_.line("M30");
    w_.line("%");
    report_.blocks_written = w_.records();
    return report_;
  }

 private:
  void split_warning(std::span<const ToolPosition> rows, const RotaryRun& run) {
    ++report_.segment_splits;
    const ToolPosition& p = rows[run.begin];
    std::string text = where(p) + ": no single rotary solution holds the segment within the limits: retract to "
                       "safe Z, turn, re-approach here";
    if (run.gap_before)
      text += "; the cut from " + where(rows[run.begin - 1]) + " to here is NOT made (no solution holds both rows)";
    report_.warnings.push_back(text);
    w_.comment("split: " + text);
  }

  MachineAxes solved(const ToolPosition& p, const MachineAxes& rotaries) {
    const MachineAxes a = rounded_as_written(m_, linear_axes_for(m_, p.tip, rotaries.tilt_deg, rotaries.c_deg));
    if (const auto bad = linear_limit_violation(m_, a)) throw InputError(where(p) + ": " + *bad);
    return a;
  }

  double feed_for(MoveKind kind) const {
    return kind == MoveKind::Plunge ? m_.plunge_feed_mm_per_min.value_or(m_.cut_feed_mm_per_min) : m_.cut_feed_mm_per_min;
  }

  void run(std::span<const ToolPosition> rows, const RotaryRun& run) {
    std::vector<MachineAxes> axes;
    for (std::size_t i = run.begin; i < run.end; ++i) {
      axes.push_back(solved(rows[i], run.rotaries[i - run.begin]));
      if (!is_link(rows[i].kind)) check_tip_below_safe_z(m_, axes.back(), rows[i]);
    }
    // Turn the rotaries at the safe Z, move across above the first row along its axis, come down.
    w_.rapid(axes.front(), /*rotaries_only=*/true);
    w_.rapid(retracted(m_, axes.front(), "approach to " + where(rows[run.begin])));
    const MoveKind descent = descent_to(rows[run.begin]);
    if (descent == MoveKind::Rapid) w_.rapid(axes.front());
    else w_.feed_move(axes.front(), feed_for(descent));
    for (std::size_t i = run.begin + 1; i < run.end; ++i) {
      const MoveKind kind = move_to(rows[i - 1], rows[i]);
      const MachineAxes& to = axes[i - run.begin];
      if (kind == MoveKind::Rapid) {
        w_.rapid(to);
        continue;
      }
      const PlannedMove move{{rows[i - 1].tip, rows[i - 1].axis}, {rows[i].tip, rows[i].axis}};
      const SubdividedBlock block = subdivide_block(m_, move, axes[i - 1 - run.begin], to, tol_);
      if (!block.limit_problem.empty())
        throw InputError("the block from " + where(rows[i - 1]) + " to " + where(rows[i]) + ": " + block.limit_problem);
      if (!block.within)
        report_.warnings.push_back("the block from " + where(rows[i - 1]) + " to " + where(rows[i]) +
                                   " holds the planned motion only within " + fixed_number(block.largest.tip_mm, 4) +
                                   " mm and " + fixed_number(block.largest.axis_rad * kDegPerRad, 4) + " deg");
      report_.blocks_added += static_cast<int>(block.records.size()) - 1;
      report_.largest_tip_deviation_mm = std::max(report_.largest_tip_deviation_mm, block.largest.tip_mm);
      report_.largest_axis_deviation_deg =
          std::max(report_.largest_axis_deviation_deg, block.largest.axis_rad * kDegPerRad);
      for (const MachineAxes& a : block.records) w_.feed_move(a, feed_for(kind));
    }
    // Back along the last axis to the safe Z (through the toolpath's own retract row, if any).
    w_.rapid(previous_ = retracted(m_, axes.back(), "retract after " + where(rows[run.end - 1])));
  }

  const Machine& m_;
  const GcodeOptions& o_;
  ProgramWriter w_;
  LinearisationTolerance tol_;
  GcodeReport report_;
  MachineAxes previous_{0, 0, 0, 0, 0};
  int commented_pass_ = -1;
};

}  // namespace

GcodeReport write_gcode(const Toolpath& path, const Cutter& cutter, const Machine& m, const GcodeOptions& options,
                        std::ostream& out) {
  check_options(options);
  GcodePoster poster(m, options, out);
  poster.header(cutter);
  for (const auto& group : split_into_motion_groups(path)) poster.group(group);
  return poster.finish();
}

GcodeProgram post_gcode(const Toolpath& path, const Cutter& cutter, const Machine& m, const GcodeOptions& options) {
  std::ostringstream out;
  GcodeReport report = write_gcode(path, cutter, m, options, out);
  return {std::move(out).str(), std::move(report)};
}

std::string toolpath_to_gcode(const Toolpath& path, const Cutter& cutter, const Machine& m) {
  return post_gcode(path, cutter, m, GcodeOptions{}).text;
}

}  // namespace vcrf
