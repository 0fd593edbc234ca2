// Raster passes over a region: parallel lines in any XY direction, side_step apart, each clipped to
// where the region covers it (docs/motion.md, "Passes").
#pragma once

#include <vector>

#include "motion/part_region.h"
#include "vcrf/geometry.h"
#include "vcrf/motion.h"

namespace vcrf {

/// One footprint point of the layout.
struct RasterStation {
  int pass = 0;      ///< raster line, in side-step order (0, 1, ...: only lines that cross the region)
  int interval = 0;  ///< the covered stretch of its line it lies on (stations of different stretches never share a segment)
  Vec2 xy{0, 0};
};

struct RasterLayout {
  std::vector<RasterStation> stations;  ///< pass by pass, each in cutting order
  int passes = 0;
};

/// Unit vectors of the layout: along the passes (d) and across them, the side-step direction (n).
struct RasterFrame {
  Vec2 d, n;
  explicit RasterFrame(double angle_deg);
};

/// The region's extent across the passes, along `n`: the outermost pass lines.
struct AcrossExtent {
  double lo = 0, hi = 0;
};

/// The region's extent across the passes (along `n`) from the part's samples inside it, the extreme
/// ones bisected outwards (within two sample spacings). @throw InputError when none lies inside.
[[nodiscard]] AcrossExtent across_extent(const PartRegion& region, const RasterFrame& frame);

/// The stations of the one pass line at `a` along `n`, numbered `pass` (stretches scanned and bisected
/// as raster_layout() describes); empty when the line misses the region.
[[nodiscard]] std::vector<RasterStation> pass_stations(const PartRegion& region, const MotionOptions& options,
                                                       double a, int pass);

/// The region's extent across the passes (along `n`) comes from the part's samples inside it, the
/// extreme ones bisected outwards (within two sample spacings); then each pass line is scanned at a quarter of the forward step (at most kLineSamples points) and every
/// change between covered and not covered is bisected to kEdgeTolerance: stretches narrower than the
/// scan step can be missed, and gaps narrower than it bridged (the on-part rule then drops the positions
/// whose tool touches nothing there). Stretches are extended by the overhang (or shortened, if negative)
/// and carry stations forward_step apart, both ends included.
/// @throw InputError when no line crosses the region.
[[nodiscard]] RasterLayout raster_layout(const PartRegion& region, const MotionOptions& options);

}  // namespace vcrf
