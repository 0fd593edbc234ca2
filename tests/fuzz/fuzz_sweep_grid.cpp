// libFuzzer target: a sweep grid (docs/sweep.md). Input starting with '{' is a grid file
// (apply_sweep_grid_json); otherwise each line "key=list" is a --grid option (set_sweep_axis). The grid
// is then expanded when small enough to stay fast; every run must have positive, finite steps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "vcrf/error.h"
#include "vcrf/sweep_grid.h"

namespace {

/// Grids larger than this are not expanded here (expand_sweep_grid itself refuses above a million).
constexpr double kMaxRunsExpanded = 4096;

double runs(const vcrf::SweepGrid& g) {
  return static_cast<double>(g.surfaces.size()) * g.cutters.size() * g.ro.size() * g.ri.size() *
         g.side_step.size() * g.forward_step.size() * g.drop_tolerance_mm.size() * g.tilt_tolerance_deg.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  vcrf::SweepGrid grid = vcrf::default_sweep_grid();
  try {
    if (!text.empty() && text.front() == '{') {
      vcrf::apply_sweep_grid_json(grid, std::string(text), "fuzz grid");
    } else {
      size_t start = 0;
      while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        const size_t eq = line.find('=');
        if (eq != std::string_view::npos) vcrf::set_sweep_axis(grid, line.substr(0, eq), line.substr(eq + 1));
        start = end + 1;
      }
    }
    (void)vcrf::sweep_grid_id(grid, "shared");
    if (runs(grid) > kMaxRunsExpanded) return 0;
    for (const vcrf::SweepRun& run : vcrf::expand_sweep_grid(grid))
      vcrf::fuzz::require(run.side_step > 0 && std::isfinite(run.side_step) && run.forward_step > 0 &&
                              std::isfinite(run.forward_step),
                          "positive finite steps");
  } catch (const vcrf::InputError&) {
  }
  return 0;
}
