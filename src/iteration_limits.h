// Bounds for loops that step in floating point. A bracket search that stops on `b - a > tolerance`
// runs for ever once the bracket is a few spacings of doubles wide and the tolerance is below that
// (far from the origin, or a tolerance asked too fine): the midpoints then round onto the ends and the
// bracket stops shrinking. Each such loop also counts its steps and ends at these bounds, which no
// bracket of doubles needs: its answer is then as good as doubles can hold.
#pragma once

namespace vcrf {

/// Golden-section steps: each shrinks the bracket to 0.618 of itself, so 200 shrink any bracket by
/// 1e-42, far below the 2^-52 relative spacing of doubles (75 steps).
constexpr int kMaxGoldenSectionSteps = 200;

/// Bisection steps: 200 halvings shrink any bracket by 2^-200, past the spacing of doubles in it.
constexpr int kMaxBisectionSteps = 200;

}  // namespace vcrf
