// Turning a Bézier patch into a triangle mesh: a uniform grid in (u, v), two triangles per cell.
#pragma once

#include <cstdint>

#include "vcrf/bezier_patch.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

/// Largest mesh tessellate() builds (up to about 1.8 GB in memory, 2.5 GB as binary STL).
inline constexpr std::int64_t kMaxTessellationTriangles = 50'000'000;

/// The (cells_u + 1) x (cells_v + 1) grid of points S(i / cells_u, j / cells_v), vertex
/// i * (cells_v + 1) + j, each cell split along its (i, j)-(i + 1, j + 1) diagonal into two triangles.
/// Every vertex lies exactly on the patch. All triangles share one orientation, chosen so that the
/// mesh faces +z, the side the tool comes from: counter-clockwise seen from above wherever the patch
/// is a height field (the sign of the mesh's projected area on the xy-plane decides; parametric order
/// S_u x S_v if that area is zero).
/// @throw InputError if a cell count is below 1 or the mesh would have more than
/// kMaxTessellationTriangles triangles.
[[nodiscard]] TriangleMesh tessellate(const BezierPatch& patch, int cells_u, int cells_v);

/// tessellate() with the fewest cells that keep every grid edge (the u and v edges of a cell) at most
/// `spacing_mm` long. A cell's diagonal is at most the sum of its two edges, and about sqrt(2) times
/// the spacing where S_u and S_v are near orthogonal (the paper's surfaces).
/// The bound comes from the control net (the hodograph): |S_u| <= m max_ij |P_i+1,j - P_ij|, so an
/// edge of parameter length 1 / cells_u is at most m max |P_i+1,j - P_ij| / cells_u; likewise in v.
/// @throw InputError if `spacing_mm` is not a positive finite number or the mesh would be too large.
[[nodiscard]] TriangleMesh tessellate_to_spacing(const BezierPatch& patch, double spacing_mm);

}  // namespace vcrf
