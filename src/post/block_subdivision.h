// Cut blocks the machine can interpolate: a controller moves its joints linearly through a block, so
// the tool leaves the planned motion between the block's ends. A block is split, with intermediate
// poses on the planned motion, until forward kinematics of the joint-linear interpolant stays within
// the linearisation tolerance of it (docs/post-processing.md, "Linearisation").
#pragma once

#include <string>
#include <vector>

#include "vcrf/post/kinematics.h"
#include "vcrf/post/machine.h"

namespace vcrf {

/// The planned motion between two toolpath rows: tip linear, axis interpolated linearly and
/// renormalised (nlerp), s in [0, 1] (docs/motion.md).
struct PlannedMove {
  ToolPose from, to;
  [[nodiscard]] ToolPose at(double s) const;
};

struct LinearisationTolerance {
  double tip_mm = 0.01;
  double axis_rad = 0.1 * 3.14159265358979323846 / 180;
  /// RTCP: the controller moves the tip linearly in the part frame and only the rotaries are
  /// interpolated in joint space; the tip needs no subdivision then, the axis still does.
  bool rtcp = false;
};

/// How far a block's interpolant strays from the planned motion, at the points checked.
struct Deviation {
  double tip_mm = 0;
  double axis_rad = 0;
};

struct SubdividedBlock {
  /// The records to write after the block's start: intermediate poses, then the block's end.
  std::vector<MachineAxes> records;
  Deviation largest;          ///< over every sub-block, after subdivision
  bool within = true;         ///< false when the depth limit stopped the subdivision short
  std::string limit_problem;  ///< set when an intermediate pose is outside the machine's limits
};

/// The pose the machine is at a fraction `lambda` through the block from `a` to `b`.
[[nodiscard]] ToolPose interpolated_pose(const Machine& machine, const MachineAxes& a, const MachineAxes& b,
                                         double lambda, bool rtcp);

/// Splits the block from `from` to `to` (the written, rounded axes of the move's two rows) into
/// sub-blocks that each hold `tolerance` (checked at 9 points of each, ends included), with
/// intermediate poses by inverse kinematics on the planned motion, continuous with their neighbours,
/// rounded as written.
[[nodiscard]] SubdividedBlock subdivide_block(const Machine& machine, const PlannedMove& move,
                                              const MachineAxes& from, const MachineAxes& to,
                                              const LinearisationTolerance& tolerance);

/// `a` rounded to the machine's output digits (what the controller reads back).
[[nodiscard]] MachineAxes rounded_as_written(const Machine& machine, const MachineAxes& a);

}  // namespace vcrf
