// The machine's view of a written program, for the tests: the G-code text parsed back, each toolpath
// row found among its records, and every feed block between two rows replayed as a controller does
// (joints interpolated linearly; with RTCP the tip linear and the rotaries joint-linear) at interior
// points, through forward kinematics, against the planned motion between the rows (tip on the segment
// between the two tips, axis on the arc between the two axes).
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "post/gcode_reader.h"
#include "post/motion_groups.h"
#include "vcrf/post/kinematics.h"
#include "vcrf/toolpath.h"

namespace vcrf::test {

inline double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

inline double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * d)).norm();
}

/// The angle from unit `v` to the shorter great-circle arc from unit `a` to unit `b` (what nlerp sweeps).
inline double angle_to_arc(const Vec3& v, const Vec3& a, const Vec3& b) {
  const double ends = std::min(angle_between(v, a), angle_between(v, b));
  const Vec3 n = a.cross(b);
  if (n.norm() < 1e-12) return ends;
  const Vec3 nn = n.normalized();
  const Vec3 in_plane = v - v.dot(nn) * nn;
  if (in_plane.norm() < 1e-12) return ends;
  const Vec3 p = in_plane.normalized();
  const bool within = std::abs(angle_between(a, p) + angle_between(p, b) - angle_between(a, b)) < 1e-9;
  return within ? std::asin(std::min(1.0, std::abs(v.dot(nn)))) : ends;
}

/// The pose a record stands for: FK of the joints, or with RTCP the written tip and FK's axis.
inline ToolPose record_pose(const Machine& m, const GcodeMotion& r, bool rtcp) {
  ToolPose pose = forward_kinematics(m, r.axes);
  if (rtcp) pose.tip = Vec3(r.axes.x, r.axes.y, r.axes.z);
  return pose;
}

/// The pose a fraction `l` through the block from record `a` to record `b`, as the controller moves.
inline ToolPose controller_pose(const Machine& m, const GcodeMotion& a, const GcodeMotion& b, double l, bool rtcp) {
  const MachineAxes& p = a.axes;
  const MachineAxes& q = b.axes;
  const MachineAxes j{p.x + l * (q.x - p.x), p.y + l * (q.y - p.y), p.z + l * (q.z - p.z),
                      p.tilt_deg + l * (q.tilt_deg - p.tilt_deg), p.c_deg + l * (q.c_deg - p.c_deg)};
  ToolPose pose = forward_kinematics(m, j);
  if (rtcp) pose.tip = Vec3(j.x, j.y, j.z);
  return pose;
}

struct Replay {
  std::vector<GcodeMotion> records;
  std::vector<std::size_t> row_record;  ///< the record of each toolpath row (in order)
  double tip_mm = 0;                    ///< largest interior tip distance from the planned segment
  double axis_rad = 0;                  ///< largest interior axis angle from the planned arc
  int feed_blocks = 0;                  ///< feed blocks replayed
  int records_per_row_block_max = 0;
  /// Feed blocks inside a cutting segment whose joints jump: the tilt changing sign away from the
  /// C axis (a branch flip) or C turning by more than 90 degrees (a winding or branch change).
  int solution_changes = 0;
  std::string problem;  ///< a row not found, or a record that is not a feed move inside a block
};

/// Rows match records to `match_mm` (tip) and `match_rad` (axis): the written rounding, well below the
/// distance between neighbouring rows and intermediate poses.
inline Replay replay(const Machine& m, const Toolpath& path, const std::string& program, bool rtcp,
                     double match_mm = 1e-3, double match_rad = 1e-4, int interior_points = 16) {
  Replay r;
  r.records = read_gcode_motions(program);
  const auto matches = [&](std::size_t k, const ToolPosition& row) {
    const ToolPose pose = record_pose(m, r.records[k], rtcp);
    return (pose.tip - row.tip).norm() < match_mm && angle_between(pose.axis, row.axis) < match_rad;
  };
  std::size_t k = 0;
  for (const ToolPosition& row : path.positions) {
    while (k < r.records.size() && !matches(k, row)) ++k;
    if (k == r.records.size()) {
      r.problem = "row pass " + std::to_string(row.pass) + " index " + std::to_string(row.index) + " not found";
      return r;
    }
    r.row_record.push_back(k++);
  }
  const auto& rows = path.positions;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    if (starts_group(rows[i], rows[i + 1]) || move_to(rows[i], rows[i + 1]) == MoveKind::Rapid) continue;
    // A split leaves row i (G0 up) and re-approaches it: the block starts at row i's record after the
    // last G0. (Records at row i's pose before that, a C turn in place, are part of the block.)
    std::size_t begin = r.row_record[i];
    bool left = false;
    for (std::size_t j = begin + 1; j < r.row_record[i + 1]; ++j) {
      if (r.records[j].g == 0) left = true;
      if (left && matches(j, rows[i])) begin = j, left = false;
    }
    const std::size_t end = r.row_record[i + 1];
    r.records_per_row_block_max = std::max(r.records_per_row_block_max, static_cast<int>(end - begin));
    const bool in_segment = rows[i].kind == PositionKind::Cut && rows[i + 1].kind == PositionKind::Cut;
    for (std::size_t j = begin; j < end; ++j) {
      const GcodeMotion& a = r.records[j];
      const GcodeMotion& b = r.records[j + 1];
      if (b.g != 1) {
        r.problem = "a G0 inside the feed block to row index " + std::to_string(rows[i + 1].index);
        return r;
      }
      ++r.feed_blocks;
      for (int n = 1; n < interior_points; ++n) {
        const ToolPose pose = controller_pose(m, a, b, static_cast<double>(n) / interior_points, rtcp);
        r.tip_mm = std::max(r.tip_mm, distance_to_segment(pose.tip, rows[i].tip, rows[i + 1].tip));
        r.axis_rad = std::max(r.axis_rad, angle_to_arc(pose.axis, rows[i].axis.normalized(), rows[i + 1].axis.normalized()));
      }
      const bool flip = a.axes.tilt_deg * b.axes.tilt_deg < 0 && std::min(std::abs(a.axes.tilt_deg), std::abs(b.axes.tilt_deg)) > 0.5;
      if (in_segment && (flip || std::abs(b.axes.c_deg - a.axes.c_deg) > 90)) ++r.solution_changes;
    }
  }
  return r;
}

}  // namespace vcrf::test
