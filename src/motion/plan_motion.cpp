// The motion pipeline (docs/motion.md): passes over the region -> stations planned -> cutting
// segments where the tool is on the part -> links.
#include <cmath>
#include <sstream>

#include "motion/cut_segments.h"
#include "motion/links.h"
#include "motion/part_region.h"
#include "motion/raster_layout.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"

namespace vcrf {

void MotionOptions::validate() const {
  std::ostringstream msg;
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(raster_angle_deg)) msg << "the raster angle must be a finite number of degrees";
  else if (!(side_step_mm > 0) || !finite(side_step_mm)) msg << "the side step must be a positive number of mm";
  else if (!(forward_step_mm > 0) || !finite(forward_step_mm)) msg << "the forward step must be a positive number of mm";
  else if (!finite(overhang_mm)) msg << "the overhang must be a finite number of mm";
  else if (!(clearance_mm > 0) || !finite(clearance_mm)) msg << "the link clearance must be a positive number of mm";
  else if (!(approach_mm >= 0) || !finite(approach_mm)) msg << "the approach distance must be a non-negative number of mm";
  if (!msg.str().empty()) throw InputError(msg.str());
}

Toolpath plan_motion(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                     const MotionOptions& options, const PlanExecution& run, MotionReport* report) {
  options.validate();
  const PartRegion region(part, options.boundary);
  const RasterLayout layout = raster_layout(region, options);

  std::vector<FootprintPoint> footprint;
  footprint.reserve(layout.stations.size());
  for (std::size_t k = 0; k < layout.stations.size(); ++k)
    footprint.push_back({layout.stations[k].pass, static_cast<int>(k), layout.stations[k].xy, PositionKind::Cut});
  std::vector<ToolPosition> planned;
  planned.reserve(footprint.size());
  for (PositionReport& r : planner.plan_reports(footprint, run)) planned.push_back(r.position);

  SegmentCounts counts;
  const std::vector<std::vector<ToolPosition>> segments = cutting_segments(layout, planned, region, counts);
  if (segments.empty())
    throw InputError("no cutting segment remains: every station is off the part, on its edge, or alone");

  MotionReport out;
  Toolpath path;
  path.positions = link_segments(segments, cutter, part.bounds().max.z(), options, out.clearance_z_mm);
  out.passes = layout.passes;
  out.stations = static_cast<int>(layout.stations.size());
  out.segments = static_cast<int>(segments.size());
  for (const auto& s : segments) out.cut_positions += static_cast<int>(s.size());
  out.links = out.segments;  // one before each segment (the first from the start), the last retract after
  out.off_part = counts.off_part;
  out.edge_contacts = counts.edge_contacts;
  out.short_segments = counts.short_segments;
  if (report) *report = out;
  return path;
}

}  // namespace vcrf
