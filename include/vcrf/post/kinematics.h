// Forward and inverse kinematics of the 5-axis families in vcrf/post/machine.h. Derivations, rotation
// senses, the choice between the two solutions and the C singularity: docs/post-processing.md.
#pragma once

#include <optional>
#include <string>

#include "vcrf/geometry.h"
#include "vcrf/post/machine.h"

namespace vcrf {

/// Machine axis values: X Y Z of the spindle gauge point in mm, the tilt axis (A or B) and C in degrees.
struct MachineAxes {
  double x = 0, y = 0, z = 0;
  double tilt_deg = 0;
  double c_deg = 0;
};

/// A tool pose in the part (toolpath) frame: the tip and the unit axis from the tip towards the spindle.
struct ToolPose {
  Vec3 tip{0, 0, 0};
  Vec3 axis{0, 0, 1};
};

/// Below this tilt from the C axis (radians) C is undefined to the output's precision: it keeps its
/// previous value. The axis written is then off by at most twice this angle (docs/post-processing.md).
inline constexpr double kCAxisSingularTiltRad = 1e-7;

/// Where the tool is, in the part frame, for given machine axes.
[[nodiscard]] ToolPose forward_kinematics(const Machine& machine, const MachineAxes& axes);

/// The linear axes that put the tip at `tip` (part frame) with the rotaries at `tilt_deg`, `c_deg`.
[[nodiscard]] MachineAxes linear_axes_for(const Machine& machine, const Vec3& tip, double tilt_deg, double c_deg);

/// The tool axis in machine coordinates for a tilt angle (table-table: always +Z).
[[nodiscard]] Vec3 machine_tool_axis(const Machine& machine, double tilt_deg);

struct InverseKinematicsResult {
  std::optional<MachineAxes> axes;  ///< set when a solution lies within the rotary limits
  std::string failure;              ///< otherwise: why, naming the axis and its limits
  bool singular = false;            ///< the axis is along C: C was kept at its previous value
};

/// The machine axes for `pose`: of the two rotary solutions (tilt t, C c) and (-t, c + 180°), with C
/// taken among its 360° turns nearest to `previous` (never a 360° jump), the one within the rotary
/// limits nearest to `previous`. Linear limits are not checked here (see linear_limit_violation).
[[nodiscard]] InverseKinematicsResult inverse_kinematics(const Machine& machine, const ToolPose& pose,
                                                         const MachineAxes& previous);

/// The rotary solution with the tilt >= 0 for a tool axis (part frame): tilt = atan2(|u_xy|, u_z) and
/// C in (-180, 180]; the other solution is (-tilt, C + 180). When `singular` (the axis along C) the C
/// given is meaningless and a caller keeps its previous C.
struct RotarySolution {
  double tilt_deg = 0;
  double c_deg = 0;
  bool singular = false;
};
[[nodiscard]] RotarySolution positive_tilt_solution(const Machine& machine, const Vec3& axis);

/// A message naming the first linear axis outside its limits, or nothing when X, Y and Z are within.
[[nodiscard]] std::optional<std::string> linear_limit_violation(const Machine& machine, const MachineAxes& axes);

}  // namespace vcrf
