// Local searches on a part surface, in its 2-D parameters: plain (u, v) coordinates, or polar
// coordinates about a point, where costs that are cone-shaped at the point (the circular rays' angles
// about the first contact P) become smooth and their valley towards the point a straight line.
#pragma once

#include <vector>

#include "vcrf/part_surface.h"

namespace vcrf {

struct SurfaceSearchResult {
  SurfacePoint at;
  double value = 0;
  int evaluations = 0;
  bool entered_zone = false;    ///< plain search: stopped on entering the zone it was told to avoid
  bool reached_centre = false;  ///< polar search: ran down to its innermost radius
  bool reached_outer = false;   ///< polar search: the minimum lies beyond its outer radius
};

/// Minimises `cost` from parameter `start` of face `face` (parameters the face's trim leaves out cost
/// +infinity) until steps move less than `stop_mm` on the surface, or
/// the cost settles to within `value_tolerance` (see LocalSearchOptions). With
/// zone_radius_mm > 0 it stops as soon as it comes within that distance of `zone_centre`.
[[nodiscard]] SurfaceSearchResult search_in_parameters(const PartSurface& surface, int face, const Vec2& start,
                                                       const PointCost& cost, double stop_mm,
                                                       double value_tolerance,
                                                       const Vec3& zone_centre = Vec3::Zero(),
                                                       double zone_radius_mm = 0);

/// Where `found` ended on an edge that another face continues, carries the search on in that face
/// (and on, across further shared edges, while it improves); `found` otherwise. Evaluations add up.
[[nodiscard]] SurfaceSearchResult search_across_edges(const PartSurface& surface, SurfaceSearchResult found,
                                                      const PointCost& cost, double stop_mm, double value_tolerance);

/// Minimises `cost` in polar coordinates (log r, psi) about `centre`, in centre's face, r between r_min_mm and r_max_mm
/// (measured in parameter cells of at most cell_mm each), from parameter `start`. With
/// `stop_at_centre` it stops as soon as it reaches r_min_mm (the caller knows the limit there).
[[nodiscard]] SurfaceSearchResult search_around(const PartSurface& surface, const SurfacePoint& centre,
                                                const Vec2& start, const PointCost& cost, double r_min_mm,
                                                double r_max_mm, double stop_mm, double value_tolerance,
                                                bool stop_at_centre = false);

/// A start of the polar grid: its parameter, its cost, and the largest rise from it to a grid
/// neighbour with a finite cost (+infinity without one), as DiscreteMinimum's.
struct PolarStart {
  Vec2 param;
  double cost;
  double rise;
};

/// As polar_starts, with each start's cost and rise.
[[nodiscard]] std::vector<PolarStart> polar_starts_with_rise(const PartSurface& surface, const SurfacePoint& centre,
                                                             const PointCost& cost, double r_min_mm, double r_max_mm,
                                                             int radii, int angles, int count);

/// The grid's values and minima, kept by a caller that plans many positions (no allocation once grown).
struct PolarScratch {
  struct Minimum {
    double value;
    int at;
    double rise;
  };
  std::vector<double> value;
  std::vector<Vec2> param;
  std::vector<Minimum> minima;
};

/// The same into `out`, with the caller's scratch: does not allocate once `out` and `scratch` have grown.
void polar_starts_with_rise(const PartSurface& surface, const SurfacePoint& centre, const PointCost& cost,
                            double r_min_mm, double r_max_mm, int radii, int angles, int count, PolarScratch& scratch,
                            std::vector<PolarStart>& out);

/// Starts for search_around: `cost` on a polar grid about `centre` (radii log-spaced from r_min_mm to
/// r_max_mm, `angles` directions), and the parameters of its `count` lowest discrete local minima (ring
/// neighbours wrap round). Near a first contact on a mesh the costs run in narrow radial valleys that a
/// grid of samples straddles; a polar grid lies along them.
[[nodiscard]] std::vector<Vec2> polar_starts(const PartSurface& surface, const SurfacePoint& centre, const PointCost& cost,
                                             double r_min_mm, double r_max_mm, int radii, int angles, int count);

}  // namespace vcrf
