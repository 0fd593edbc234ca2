// The ridge (scallop) left between two adjacent passes, from the swept envelope of each pass on cross
// sections across them (docs/scallop.md, "The ridge between two passes"). Independent of the full
// simulation (vcrf/simulate.h), which its tests compare it with.
#pragma once

#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"
#include "vcrf/toolpath.h"

namespace vcrf {

/// One pass as the tool sweeps it: its cutting segments, each a run of consecutive cut positions (tip and
/// axis interpolated linearly between them, the axis renormalised, as the simulation and the posts do).
using PassSweep = std::vector<std::vector<ToolPosition>>;

struct RidgeOptions {
  double section_spacing_mm = 4;    ///< cross sections along the passes (both ends of the common stretch included)
  double across_spacing_mm = 0.5;   ///< samples across, between the passes, before the crossings are bisected
  /// Sections stay this far inside the stretch both passes cover (at most a quarter of its length): near
  /// a pass end the lowest cut of a cross section comes from poses beyond the end, which do not exist.
  double end_margin_mm = 0;
  /// Only points at least this far inside the part's XY bounds are judged (negative: every point), as
  /// `vcrf verify --simulate` judges the scallop Ro + Ri inside the part.
  double edge_margin_mm = -1;
  /// Each local maximum of the sections' ridge (at least half the target, or half the largest) is
  /// refined between its neighbours until sections this close (0: not refined): a ridge peaking between
  /// the sections would otherwise be missed.
  double refine_spacing_mm = 0.5;
  /// The target the ridge is judged against (0: none). With one, nothing is refined once a section
  /// exceeds it (the answer is known), and the local maxima worth refining are those above half of it.
  double target_mm = 0;
  int sub_steps = 2;                ///< poses sampled per step between cuts before the lowest is refined
  int threads = 1;                  ///< sections in parallel (the result does not depend on it)
  /// b is the last pass: its own strip, up to its contact farthest from a, is judged too.
  bool b_is_last = false;
  /// @throw InputError naming the first bad option.
  void validate() const;
};

struct RidgeReport {
  double max_mm = 0;   ///< the largest ridge over the sections
  double mean_mm = 0;  ///< the mean of each section's largest ridge (over the evenly spaced sections with a ridge)
  Vec2 where{0, 0};    ///< XY of the largest
  int sections = 0;    ///< sections with design surface between the passes (the evenly spaced ones)
  int refined_sections = 0;  ///< local maxima refined between them
  /// Points between the passes, on the surface, under neither pass's tool (a gap in a pass, where its
  /// stations were off the part or on its edge): counted, not part of the ridge.
  int uncut_points = 0;
  [[nodiscard]] bool holds(double target_mm) const { return max_mm <= target_mm; }
};

/// Height of the lower of the two passes' swept envelopes above the design surface, on cross sections
/// (lines along `across`, the unit XY direction from pass `a` to pass `b`), at section_spacing along the
/// stretch both passes' footprints and contacts cover (beyond a pass's outermost contact its tool touches
/// nothing and past its last footprint its solid rounds off: what is left there is the pass end's, which
/// no side step changes); on each section, samples from pass a's
/// contact nearest the passes before it to b's contact nearest a (of the stations nearest the section:
/// a's own strip between its two contacts is judged with b, which may still cut it), and every
/// crossing of the two envelopes (where the ridge's crest lies) bisected. Only the passes given are swept:
/// what a later pass might still cut is not counted (b's own strip is judged with the pass after it).
/// Thread-safe; deterministic.
/// @throw InputError for bad options or a pass without a cut.
/// `earlier` passes (before `a`, any order) are swept too: their envelopes lower the one between a and b
/// where they reach (a tool wider than the step reaches over several passes).
[[nodiscard]] RidgeReport estimate_ridge(const PassSweep& a, const PassSweep& b, const Vec2& across,
                                         const PartSurface& part, const Cutter& cutter,
                                         const RidgeOptions& options = {},
                                         const std::vector<const PassSweep*>& earlier = {});

/// The lowest point of the solid swept along `pass` on the vertical line through `xy` (+inf when no pose
/// of the pass is over it): sampled poses, then a golden-section search around every sampled local
/// minimum near the lowest (sampled poses are taken lowest solid first, and the rest skipped once the
/// lowest point of their solid lies kRefineMarginMm above the lowest entry found).
[[nodiscard]] double pass_envelope_z(const PassSweep& pass, const Cutter& cutter, const Vec2& xy, int sub_steps = 2);

}  // namespace vcrf
