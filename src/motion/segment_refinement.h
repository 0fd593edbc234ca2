// Refinement of one cutting segment (docs/motion.md, "Smooth orientation and the chordal tolerance"):
// positions are added where the axis turns faster than a limit or where the straight motion between
// neighbours leaves the design surface by more than the chordal tolerance, and where a turn remains
// (the second contact switching regions) the tilt is blended down towards 0 about each position's own
// pseudo-insert axis, which is gouge-free by the method.
#pragma once

#include <functional>
#include <vector>

#include "vcrf/planner.h"
#include "vcrf/toolpath.h"

namespace vcrf {

struct SegmentRefinementOptions {
  double max_axis_step_deg = 2.5;   ///< the axis turns at most this much between consecutive cuts
  double min_forward_step_mm = 0.05;  ///< no step is halved below this (the floor of every insertion)
  double chord_tolerance_mm = 1e-3;   ///< the motion stays this close to the design surface (verify's default)
  /// The motion may enter the part by at most this fraction of the tolerance before a midpoint is added:
  /// the independent verifier samples the motion differently and must still find it within the tolerance.
  double gouge_fraction = 0.5;
  /// A step whose halves still turn by more than this fraction of its own turn is a jump (the second
  /// contact switching regions), not a fast turn: halving it again would only crowd positions there, so
  /// it is blended instead.
  double jump_ratio = 0.75;
};

/// What the refinement did to one segment (sum reports over segments with +=).
struct SegmentRefinementReport {
  int positions_in = 0, positions_out = 0;
  int added_for_axis = 0;   ///< midpoints inserted because the axis turned faster than the limit
  int added_for_chord = 0;  ///< midpoints inserted for the chordal tolerance
  int blended = 0;          ///< output positions whose tilt was turned back (status Blended)
  int second_contacts_given_up = 0;  ///< of those, positions planned with two contacts
  int splits = 0;               ///< places the segment was cut in two (the caller links around them)
  int splits_not_accepted = 0;  ///< of those: a midpoint the acceptance rule refused (or off the surface)
  int splits_for_gouge = 0;     ///< of those: a chord gouge left at the minimum step
  int steps_material_left = 0;  ///< steps at the minimum step that still leave more than the tolerance
  /// Steps at the minimum step whose axis limit was tightened because the turn itself left the chord.
  int steps_tightened = 0;
  int steps_unchecked = 0;      ///< steps whose motion was not checked (a round guard tripped; 0 normally)
  double largest_axis_step_before_deg = 0;  ///< between consecutive input positions
  double largest_axis_step_after_deg = 0;   ///< between consecutive output positions of one segment
  double largest_chord_gouge_after_mm = 0;  ///< deepest checked motion pose inside the part (0: none)
  double largest_chord_excess_after_mm = 0; ///< largest gap of a checked motion pose between touching ends
  SegmentRefinementReport& operator+=(const SegmentRefinementReport& other);
};

struct RefinedSegment {
  /// The refined positions, split where the motion could not be kept on the part: each inner vector a
  /// cutting segment, in order along the input.
  std::vector<std::vector<ToolPosition>> segments;
  SegmentRefinementReport report;
};

/// Whether an inserted position may be cut (the caller's rule for staying on the part). Called once per
/// inserted position, with the position as planned (before any blending).
using PositionAcceptance = std::function<bool(const ToolPosition&)>;

/// @throw InputError naming the option that is not a finite positive number (or the fractions not in (0, 1)).
void validate(const SegmentRefinementOptions& options);

/// Refines one cutting segment: consecutive cut positions along a straight raster line, in order, each
/// planned by `planner` at its footprint. Inserted positions are planned at footprint midpoints; they
/// copy the pass of the segment and the index of their left neighbour (the caller numbers rows). The
/// result depends only on the inputs (deterministic, any thread count: segments may be refined in
/// parallel). Insertions are bounded: every step ends at least min_forward_step_mm long, so a step of
/// length L gains at most L / min_forward_step_mm positions.
/// @throw InputError for invalid options or a segment position that is not a cut with a first contact.
[[nodiscard]] RefinedSegment refine_segment(const Planner& planner, const std::vector<ToolPosition>& segment,
                                            const SegmentRefinementOptions& options, const PositionAcceptance& accept);

}  // namespace vcrf
