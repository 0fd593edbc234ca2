// Simulated machined surface: the lower boundary of the solid swept by the tool along each pass,
// measured vertically above the design surface on an XY grid (derivation in docs/simulation.md).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/part.h"
#include "vcrf/toolpath.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

struct SimulateOptions {
  double grid_mm = 0.5;  ///< XY spacing of the height map; grid points sit on multiples of it
  /// Interpolated poses sampled per step between consecutive cut positions before the lowest one is
  /// refined by a golden-section search in the interpolation parameter.
  int sub_steps = 2;
  double parameter_tolerance = 1e-9;  ///< golden-section stop, in steps between positions
  /// Width of the strip along the part's XY bounds left out of the "interior" extremes, where tools
  /// rest on the part's edges and corners; negative: Ro + Ri (the tool's reach).
  double edge_margin_mm = -1;

  /// @throw InputError naming the first bad option.
  void validate() const;
};

/// Called now and then with (grid rows done, rows); from the calling thread only.
using SimulateProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The height map on a regular XY grid: point (i, j) is (x0 + i step, y0 + j step), stored at
/// j * nx + i. NaN marks "none": no design surface under the point, or no tool pose over it.
struct HeightMap {
  double x0 = 0, y0 = 0, step = 1;
  int nx = 0, ny = 0;
  std::vector<double> surface_z;   ///< design surface height
  std::vector<double> envelope_z;  ///< lowest point of the swept tool solid on the vertical line
  std::vector<int> pass;           ///< pass whose sweep gives envelope_z (-1 if none)
  std::vector<char> covered;       ///< inside the region the passes machined (docs/simulation.md)

  [[nodiscard]] std::size_t at(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
  [[nodiscard]] double x(int i) const { return x0 + i * step; }
  [[nodiscard]] double y(int j) const { return y0 + j * step; }
  /// envelope_z - surface_z: > 0 material left, < 0 gouge; NaN where either is missing.
  [[nodiscard]] double height(std::size_t k) const { return envelope_z[k] - surface_z[k]; }
};

/// A largest deviation and where it is.
struct MapExtreme {
  double mm = -std::numeric_limits<double>::infinity();  ///< -inf when no grid point qualified
  Vec2 xy{0, 0};
  int pass = -1;
  [[nodiscard]] bool found() const { return mm > -std::numeric_limits<double>::infinity(); }
};

struct SimulationReport {
  HeightMap map;
  MapExtreme scallop;  ///< largest envelope_z - surface_z over the covered region
  MapExtreme gouge;    ///< largest surface_z - envelope_z over every grid point the tool passes over
  MapExtreme interior_scallop;  ///< the same two at least edge_margin_mm inside the part's XY bounds
  MapExtreme interior_gouge;
  double edge_margin_mm = 0;    ///< the margin used
  int grid_points = 0, surface_points = 0, swept_points = 0, covered_points = 0;
  int passes = 0, segments = 0, poses_sampled = 0;
  double seconds = 0;
};

/// Simulates `path` over the part. The design height of a part of faces is the upper envelope of its
/// faces: at each grid point the highest face whose parameters reach it inside their trim (x(u, v),
/// y(u, v) inverted, z evaluated exactly); no face there, no surface (NaN; a trimmed hole is not part).
/// A mesh part: the highest triangle under each grid point. Lifts are skipped; each pass's consecutive
/// cut positions are joined by poses with tip and axis interpolated linearly, the axis renormalised.
/// @throw InputError for an invalid cutter or options, a non-unit or non-finite pose, a grid of more
/// than 50 million points, or a mesh with an index out of range.
[[nodiscard]] SimulationReport simulate_machining(const Toolpath& path, const Part& part, const Cutter& cutter,
                                                  const SimulateOptions& options = {},
                                                  const SimulateProgress& progress = {});

/// simulate_machining on a part of this one patch (kept for the callers that hold a patch).
[[nodiscard]] SimulationReport simulate_machining(const Toolpath& path, const BezierPatch& patch, const Cutter& cutter,
                                                  const SimulateOptions& options = {},
                                                  const SimulateProgress& progress = {});

/// The same over a triangle mesh: heights are the highest triangle under each grid point.
/// @throw InputError as above, and for a mesh without triangles or with an index out of range.
[[nodiscard]] SimulationReport simulate_machining(const Toolpath& path, const TriangleMesh& mesh, const Cutter& cutter,
                                                  const SimulateOptions& options = {},
                                                  const SimulateProgress& progress = {});

/// A few lines: grid, points covered, largest scallop and gouge with their x, y and pass, time.
[[nodiscard]] std::string format_simulation_report(const SimulationReport& report, const SimulateOptions& options);

/// CSV "x,y,surface_z,envelope_z,height,covered,pass", one line per grid point with a surface
/// (empty fields for NaN), 12 significant digits.
[[nodiscard]] std::string height_map_to_csv(const HeightMap& map);

/// Writes height_map_to_csv() atomically. @throw InputError naming the file on failure.
void write_height_map_csv(const HeightMap& map, const std::filesystem::path& file);

}  // namespace vcrf
