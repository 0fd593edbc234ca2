// Bounds on the magnitudes vcrf accepts from outside, checked where the data comes in.
#pragma once

namespace vcrf {

/// The largest coordinate magnitude of a part (1000 km). Far beyond any machine, and far from where the
/// squares and products of coordinates the geometry forms overflow a double (about 1e154): a control
/// point at 1e300 would otherwise plan, then leave the verifier with infinite distances.
inline constexpr double kMaxCoordinateMm = 1e9;

}  // namespace vcrf
