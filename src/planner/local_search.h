// Derivative-free local minimisation in a 2-D box: a compass search that finds the basin, then
// Newton steps on finite differences that converge quadratically where the cost is smooth.
#pragma once

#include "vcrf/function_ref.h"
#include "vcrf/geometry.h"

namespace vcrf {

struct LocalSearchResult {
  Vec2 x{0, 0};
  double value = 0;
  int evaluations = 0;
  bool aborted = false;  ///< stopped because `abort_at` said so
};

/// Accepted moves over which the value_tolerance is judged.
inline constexpr int kStallMoves = 16;

struct LocalSearchOptions {
  Vec2 lo{0, 0}, hi{1, 1};  ///< the box searched
  Vec2 step{0.01, 0.01};    ///< first compass step per coordinate
  double stop_fraction = 1e-6;  ///< stop once steps are below this fraction of `step`
  /// Also stop once the last kStallMoves accepted moves together lowered f by less than this: on the
  /// flat, curved valleys of near-conforming contacts a compass search would crawl for ever while
  /// gaining nothing that matters. 0 disables it.
  double value_tolerance = 0;
  /// Optional: checked at every accepted point; a true answer ends the search there. Non-owning: bind
  /// it to a named callable that outlives the search.
  FunctionRef<bool(const Vec2&)> abort_at;
};

/// Minimises f from `start`. The result is never worse than f(start).
///
/// Newton steps with a central-difference gradient and Hessian (eigenvalues by magnitude, a coordinate
/// held on the box's edge where its slope points out, within a trust region of two compass steps) are
/// tried first, each kept only if it lowers f. Where they cannot go on (a crease, an infinite value),
/// a compass search does: each round tries the 8 neighbours at the current step, moves to the best
/// improvement and on along that move while it pays (doubling the step after two successes in a row),
/// or halves the step; Newton is tried again each time the step has shrunk sixteenfold. Infinite
/// values mark inadmissible points.
/// The cost of a point of the box (non-owning, vcrf/function_ref.h).
using ParamCost = FunctionRef<double(const Vec2&)>;

[[nodiscard]] LocalSearchResult local_minimize(ParamCost f, const Vec2& start,
                                               const LocalSearchOptions& options);

}  // namespace vcrf
