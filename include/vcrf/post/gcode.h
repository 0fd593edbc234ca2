// 5-axis G-code for a toolpath on a named machine (docs/post-processing.md, docs/file-formats.md).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/post/machine.h"
#include "vcrf/toolpath.h"

namespace vcrf {

struct GcodeOptions {
  /// The tip may leave the planned motion (tip linear, axis nlerp between rows) by at most this
  /// between a cut block's ends, under the machine's joint-linear interpolation (mm, > 0).
  double linearisation_tolerance_mm = 0.01;
  /// The axis likewise (degrees, > 0).
  double axis_tolerance_deg = 0.1;
  /// Tool centre point control: X Y Z are the tip in the part frame, the controller does the
  /// kinematics (G43.4 H1 ... G49).
  bool rtcp = false;
  /// Inverse-time feed (G93) for the feed blocks: F = 1 / minutes of the block; G94 for the rapids.
  bool inverse_time = false;
};

/// What the post did, for the user: counts, the worst deviation left after subdivision, warnings.
struct GcodeReport {
  int blocks_written = 0;          ///< motion records (G0 / G1 lines)
  int blocks_added = 0;            ///< of those, intermediate poses inserted into cut blocks
  double largest_tip_deviation_mm = 0;
  double largest_axis_deviation_deg = 0;
  int segment_splits = 0;          ///< segments the limits forced to retract, turn and re-approach
  /// Each names the location (pass, index, tip x y z) and what happened.
  std::vector<std::string> warnings;
};

struct GcodeProgram {
  std::string text;
  GcodeReport report;
};

/// The program. Rows are posted by their kinds (cut rows G1 at the cut feed, the first cut of a
/// segment at the plunge feed, link rows as rapids); each cutting segment with its links gets one
/// continuous rotary solution within the limits, or is split (retract, turn, re-approach; a warning);
/// between segments the tool goes through the machine's safe Z, where the rotaries turn; every feed
/// block is subdivided until the machine's joint-linear interpolation holds the linearisation
/// tolerance.
/// @throw InputError naming the position (pass, index) and the axis when a position, a retract or an
/// intermediate pose is out of the machine's limits or has no rotary solution within them, or when an
/// option is not a positive number.
[[nodiscard]] GcodeProgram post_gcode(const Toolpath& path, const Cutter& cutter, const Machine& machine,
                                      const GcodeOptions& options);

/// post_gcode's program written to `out` as it is made (a program of gigabytes is never held whole);
/// returns the report. An exception leaves `out` with the program's beginning.
GcodeReport write_gcode(const Toolpath& path, const Cutter& cutter, const Machine& machine, const GcodeOptions& options,
                        std::ostream& out);

/// post_gcode with the default options, the text only.
[[nodiscard]] std::string toolpath_to_gcode(const Toolpath& path, const Cutter& cutter, const Machine& machine);

}  // namespace vcrf
