#include "vcrf/footprint.h"

#include <cmath>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {
namespace {

constexpr double kMaxPositions = 5e7;  // keeps a mistyped step from exhausting memory

void check(const char* what, double start, double end, double step) {
  std::ostringstream msg;
  if (!std::isfinite(start) || !std::isfinite(end) || !std::isfinite(step)) {
    msg << "footprint " << what << ": values must be finite";
  } else if (!(step > 0)) {
    msg << "footprint " << what << ": the step must be positive, got " << step;
  } else if (end < start) {
    msg << "footprint " << what << ": the extent is empty (end " << end << " < start " << start << ")";
  } else if ((end - start) / step > kMaxPositions) {
    msg << "footprint " << what << ": too many positions (" << (end - start) / step << ")";
  } else {
    return;
  }
  throw InputError(msg.str());
}

}  // namespace

std::vector<double> evenly_spaced(double start, double end, double step) {
  std::vector<double> out;
  const double slack = 0.01 * step;  // a station this close to `end` is taken as `end` itself
  const double count = std::floor((end - start + slack) / step);
  if (!(count <= kMaxPositions)) {  // also NaN: a step of 1e-300 over 100 mm must not exhaust memory
    std::ostringstream msg;
    msg << "a step of " << step << " mm from " << start << " to " << end << " mm makes " << count
        << " positions, more than " << kMaxPositions << " (a step too small for the extent)";
    throw InputError(msg.str());
  }
  const long n = static_cast<long>(count);
  for (long k = 0; k <= n; ++k) out.push_back(start + k * step);
  if (out.empty() || end - out.back() > slack) out.push_back(end);
  else out.back() = end;
  return out;
}

std::vector<FootprintPoint> make_footprint(const FootprintSpec& spec) {
  check("across the passes (side step)", spec.across_start, spec.across_end, spec.side_step);
  check("along the passes (forward step)", spec.along_start, spec.along_end, spec.forward_step);
  const std::vector<double> across = evenly_spaced(spec.across_start, spec.across_end, spec.side_step);
  const std::vector<double> along_cuts = evenly_spaced(spec.along_start, spec.along_end, spec.forward_step);
  if (static_cast<double>(across.size()) * along_cuts.size() > kMaxPositions)
    throw InputError("footprint has too many positions");
  std::vector<FootprintPoint> out;
  for (size_t p = 0; p < across.size(); ++p) {
    std::vector<std::pair<double, PositionKind>> along;
    if (spec.lifts) along.emplace_back(spec.along_start - spec.forward_step, PositionKind::Lift);
    for (double a : along_cuts) along.emplace_back(a, PositionKind::Cut);
    if (spec.lifts) along.emplace_back(spec.along_end + spec.forward_step, PositionKind::Lift);
    if (spec.zigzag && p % 2 == 1) std::reverse(along.begin(), along.end());
    int index = 0;
    for (const auto& [a, kind] : along) {
      const Vec2 xy = spec.axis == PassAxis::Y ? Vec2(across[p], a) : Vec2(a, across[p]);
      out.push_back({static_cast<int>(p), index++, xy, kind});
    }
  }
  return out;
}

FootprintSpec paper_footprint() { return FootprintSpec{}; }

FootprintSpec footprint_over(const Box3& bounds) {
  FootprintSpec spec;
  spec.across_start = bounds.min.x();
  spec.across_end = bounds.max.x();
  spec.along_start = bounds.min.y();
  spec.along_end = bounds.max.y();
  return spec;
}

}  // namespace vcrf
