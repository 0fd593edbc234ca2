#include "motion/links.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace vcrf {
namespace {

/// How far below the tip the tool, its body and holder reach at an axis tilted from vertical: tip z -
/// lowest z.
double reach_below_tip(const Cutter& cutter, const std::vector<ToolCylinder>& body, const Vec3& axis) {
  return -(lowest_assembly_z(cutter, body, Vec3::Zero(), axis));
}

ToolPosition link_row(PositionKind kind, int pass, const Vec3& tip, const ToolPosition& cut) {
  ToolPosition row;
  row.pass = pass;
  row.kind = kind;
  row.footprint = tip.head<2>();
  row.tip = tip;
  row.axis = cut.axis;
  row.drop_z = tip.z();
  row.tilt_deg = cut.tilt_deg;
  row.status = ContactStatus::Link;
  return row;
}

Vec3 at_height(const Vec3& p, double z) { return Vec3(p.x(), p.y(), z); }

}  // namespace

double lowest_tool_z(const Cutter& cutter, const Vec3& tip, const Vec3& axis) {
  const double sin_tilt = std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
  return tip.z() + cutter.ri * axis.z() - cutter.ro * sin_tilt - cutter.ri;
}

double lowest_assembly_z(const Cutter& cutter, const std::vector<ToolCylinder>& body, const Vec3& tip,
                         const Vec3& axis) {
  const double sin_tilt = std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
  double lowest = lowest_tool_z(cutter, tip, axis);
  // A cylinder's lowest point is on the rim of one of its end discs; with the axis pointing up
  // (axis.z() >= 0) the bottom one, else the top one (an infinite top then reaches without bound).
  for (const ToolCylinder& c : body) {
    const double h = axis.z() >= 0 ? c.from_mm : c.to_mm;
    lowest = std::min(lowest, tip.z() + h * axis.z() - c.radius_mm * sin_tilt);
  }
  return lowest;
}

std::vector<ToolPosition> link_segments(const std::vector<std::vector<ToolPosition>>& segments,
                                        const Cutter& cutter, const std::vector<ToolCylinder>& body,
                                        double part_top_z, const MotionOptions& options,
                                        double& clearance_z) {
  clearance_z = part_top_z + options.clearance_mm;
  std::vector<ToolPosition> rows;
  const ToolPosition* previous = nullptr;  // the last cut so far
  for (const std::vector<ToolPosition>& segment : segments) {
    const ToolPosition& first = segment.front();
    double reach = reach_below_tip(cutter, body, first.axis);
    if (previous) reach = std::max(reach, reach_below_tip(cutter, body, previous->axis));
    const double tip_z = clearance_z + reach;
    if (previous) rows.push_back(link_row(PositionKind::Retract, previous->pass, at_height(previous->tip, tip_z), *previous));
    rows.push_back(link_row(PositionKind::Rapid, first.pass, at_height(first.tip, tip_z), first));
    rows.push_back(link_row(PositionKind::Approach, first.pass,
                            at_height(first.tip, std::min(tip_z, first.tip.z() + options.approach_mm)), first));
    rows.insert(rows.end(), segment.begin(), segment.end());
    previous = &segment.back();
  }
  if (previous)
    rows.push_back(link_row(PositionKind::Retract, previous->pass,
                            at_height(previous->tip, clearance_z + reach_below_tip(cutter, body, previous->axis)), *previous));
  std::map<int, int> next_index;
  for (ToolPosition& row : rows) row.index = next_index[row.pass]++;
  return rows;
}

}  // namespace vcrf
