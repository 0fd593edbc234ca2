// The motion pipeline (docs/motion.md): passes over the region -> stations planned -> cutting
// segments where the tool is on the part -> links.
#include <cmath>
#include <memory>
#include <sstream>

#include "motion/links.h"
#include "motion/motion_steps.h"
#include "planner/parallel_chunks.h"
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
  else if (!(max_axis_step_deg > 0) || !finite(max_axis_step_deg)) msg << "the largest axis step must be a positive number of degrees";
  else if (!(chord_tolerance_mm > 0) || !finite(chord_tolerance_mm)) msg << "the chordal tolerance must be a positive number of mm";
  else if (!(min_forward_step_mm > 0) || !(min_forward_step_mm <= forward_step_mm))
    msg << "the minimum forward step must be a positive number of mm, at most the forward step";
  if (!msg.str().empty()) throw InputError(msg.str());
}

void RefinedPasses::append(RefinedPasses&& other) {
  for (auto& s : other.segments) segments.push_back(std::move(s));
  counts.off_part += other.counts.off_part;
  counts.edge_contacts += other.counts.edge_contacts;
  counts.short_segments += other.counts.short_segments;
  if (counts.body_collisions == 0 && other.counts.first_body_collision)
    counts.first_body_collision = other.counts.first_body_collision;
  counts.body_collisions += other.counts.body_collisions;
  if (counts.interferences == 0 && other.counts.first_interference)
    counts.first_interference = other.counts.first_interference;
  counts.interferences += other.counts.interferences;
  refinement += other.refinement;
  passes += other.passes;
  stations += other.stations;
}

RefinedPasses refine_passes(const Planner& planner, const PartRegion& region, const RasterLayout& layout,
                            const MotionOptions& options, const PlanExecution& run) {
  std::vector<FootprintPoint> footprint;
  footprint.reserve(layout.stations.size());
  for (std::size_t k = 0; k < layout.stations.size(); ++k)
    footprint.push_back({layout.stations[k].pass, static_cast<int>(k), layout.stations[k].xy, PositionKind::Cut});
  const std::vector<ToolPosition> planned = planner.plan(footprint, run).positions;

  RefinedPasses out;
  out.passes = layout.passes;
  out.stations = static_cast<int>(layout.stations.size());
  const std::vector<std::vector<ToolPosition>> stretches = cutting_segments(layout, planned, region, out.counts);

  // Each segment refined on its own, into its own slot: the same toolpath for any thread count.
  SegmentRefinementOptions refine;
  refine.max_axis_step_deg = options.max_axis_step_deg;
  refine.chord_tolerance_mm = options.chord_tolerance_mm;
  refine.min_forward_step_mm = options.min_forward_step_mm;
  const PositionAcceptance on_part = [&](const ToolPosition& p) {
    return judge_station(p, region) == StationVerdict::OnPart;
  };
  std::vector<RefinedSegment> refined(stretches.size());
  for_each_chunk(stretches.size(), resolve_thread_count(run.threads), {}, [] { return std::make_unique<int>(0); },
                 [&](int&, std::size_t begin, std::size_t end) {
                   for (std::size_t k = begin; k < end; ++k)
                     refined[k] = refine_segment(planner, stretches[k], refine, on_part);
                 });
  // A position the refinement re-tilted may have brought the body onto the part: the segment ends
  // there and the next one starts after it.
  const auto keep = [&](std::vector<ToolPosition>&& s) {
    if (s.size() >= 2) out.segments.push_back(std::move(s));
    else if (!s.empty()) ++out.counts.short_segments;
  };
  for (RefinedSegment& r : refined) {
    out.refinement += r.report;
    for (auto& s : r.segments) {
      std::vector<ToolPosition> clear_run;
      for (ToolPosition& p : s) {
        if (!refused_for_cutting(p.status)) {
          clear_run.push_back(std::move(p));
          continue;
        }
        if (p.status == ContactStatus::Interference) {
          if (out.counts.interferences++ == 0) out.counts.first_interference = p.tip;
        } else if (out.counts.body_collisions++ == 0) {
          out.counts.first_body_collision = p.tip;
        }
        keep(std::move(clear_run));
        clear_run.clear();
      }
      keep(std::move(clear_run));
    }
  }
  return out;
}

Toolpath link_passes(const RefinedPasses& passes, const PartSurface& part, const Cutter& cutter,
                     const std::vector<ToolCylinder>& body,
                     const MotionOptions& options, MotionReport* report) {
  const auto& segments = passes.segments;
  const SegmentRefinementReport& refinement = passes.refinement;
  if (segments.empty())
    throw InputError("no cutting segment remains: every station is off the part, on its edge, or alone");

  MotionReport out;
  out.added_for_axis = refinement.added_for_axis;
  out.added_for_chord = refinement.added_for_chord;
  out.blended = refinement.blended;
  out.second_contacts_given_up = refinement.second_contacts_given_up;
  out.splits = refinement.splits;
  out.steps_material_left = refinement.steps_material_left;
  out.largest_axis_step_before_deg = refinement.largest_axis_step_before_deg;
  out.largest_axis_step_deg = refinement.largest_axis_step_after_deg;
  out.largest_chord_gouge_mm = refinement.largest_chord_gouge_after_mm;
  Toolpath path;
  path.positions = link_segments(segments, cutter, body, part.bounds().max.z(), options, out.clearance_z_mm);
  out.passes = passes.passes;
  out.stations = passes.stations;
  out.segments = static_cast<int>(segments.size());
  for (const auto& s : segments) out.cut_positions += static_cast<int>(s.size());
  out.links = out.segments;  // one before each segment (the first from the start), the last retract after
  out.off_part = passes.counts.off_part;
  out.edge_contacts = passes.counts.edge_contacts;
  out.short_segments = passes.counts.short_segments;
  out.body_collisions = passes.counts.body_collisions;
  out.first_body_collision = passes.counts.first_body_collision;
  out.interferences = passes.counts.interferences;
  out.first_interference = passes.counts.first_interference;
  if (report) *report = out;
  return path;
}

Toolpath plan_motion(const Planner& planner, const PartSurface& part, const Cutter& cutter,
                     const MotionOptions& options, const PlanExecution& run, MotionReport* report) {
  options.validate();
  const PartRegion region(part, options.boundary);
  const RasterLayout layout = raster_layout(region, options);
  return link_passes(refine_passes(planner, region, layout, options, run), part, cutter, planner.tool_body(), options,
                     report);
}

}  // namespace vcrf
