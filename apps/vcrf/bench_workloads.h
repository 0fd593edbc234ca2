// The named workloads `vcrf bench` runs: what is planned, and the reference its accuracy is measured by.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/footprint.h"
#include "vcrf/part_surface.h"

namespace vcrf::cli {

struct Workload {
  std::string name;
  std::string description;
  /// Builds the part surface (meshes are tessellated here, timed apart from planning).
  std::function<std::unique_ptr<PartSurface>(double spacing_mm)> surface;
  Cutter cutter;
  std::vector<FootprintPoint> footprint;
  bool baseline = false;    ///< also run the full-grid baseline on it
  int threads_measured = 1; ///< thread count of the headline time (more threads are measured too)
};

/// Every workload, in the order the bench runs them: the paper's three surfaces x both cutters, meshes
/// of the convex surface with 45,000 and 1,002,528 triangles, and a 100,000-position footprint. `quick` shrinks the
/// mesh and the dense footprint (for smoke tests), not the paper runs.
[[nodiscard]] std::vector<Workload> bench_workloads(bool quick);

/// The scaling series of docs/performance.md: mesh size, footprint size, accuracy asked.
[[nodiscard]] std::vector<Workload> scaling_workloads(bool quick);

}  // namespace vcrf::cli
