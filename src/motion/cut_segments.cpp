#include "motion/cut_segments.h"

namespace vcrf {

StationVerdict judge_station(const ToolPosition& position, const PartRegion& region) {
  if (position.status == ContactStatus::NoSurface || !position.p1) return StationVerdict::OffPart;
  if (position.status == ContactStatus::BodyCollision) return StationVerdict::BodyCollision;
  if (position.status == ContactStatus::Interference) return StationVerdict::Interference;
  for (const auto& contact : {position.p1, position.p2})
    if (contact && region.near_part_edge(contact->head<2>(), kEdgeProbeMm)) return StationVerdict::EdgeContact;
  return StationVerdict::OnPart;
}

std::vector<std::vector<ToolPosition>> cutting_segments(const RasterLayout& layout,
                                                        const std::vector<ToolPosition>& positions,
                                                        const PartRegion& region, SegmentCounts& counts) {
  std::vector<std::vector<ToolPosition>> segments;
  std::vector<ToolPosition> run;
  const auto close_run = [&] {
    if (run.size() >= 2) segments.push_back(std::move(run));
    else if (!run.empty()) ++counts.short_segments;
    run.clear();
  };
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const RasterStation& s = layout.stations[k];
    if (k > 0 && (s.pass != layout.stations[k - 1].pass || s.interval != layout.stations[k - 1].interval)) close_run();
    switch (judge_station(positions[k], region)) {
      case StationVerdict::OnPart: run.push_back(positions[k]); break;
      case StationVerdict::OffPart: ++counts.off_part, close_run(); break;
      case StationVerdict::EdgeContact: ++counts.edge_contacts, close_run(); break;
      case StationVerdict::BodyCollision:
        if (counts.body_collisions++ == 0) counts.first_body_collision = positions[k].tip;
        close_run();
        break;
      case StationVerdict::Interference:
        if (counts.interferences++ == 0) counts.first_interference = positions[k].tip;
        close_run();
        break;
    }
  }
  close_run();
  return segments;
}

}  // namespace vcrf
