// Turning a part into a triangle mesh: each face on a uniform grid in its parameters, two triangles per
// cell, cut along the face's trim.
#pragma once

#include <cstdint>

#include "vcrf/bezier_patch.h"
#include "vcrf/part.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

/// Largest mesh tessellate() builds (up to about 1.8 GB in memory, 2.5 GB as binary STL).
inline constexpr std::int64_t kMaxTessellationTriangles = 50'000'000;

/// The part as one triangle mesh. A mesh part is returned as it is. A part of faces: each face on the
/// grid of the fewest cells that keep every grid edge (the u and v edges of a cell) at most `spacing_mm`
/// long, by the face's proven speed bound (Face::speed_bound: an edge of parameter length
/// (hi - lo) / cells is at most B (hi - lo) / cells on the surface), each cell split along its
/// (i, j)-(i + 1, j + 1) diagonal into two triangles; the faces' meshes side by side (vertices are not
/// merged across faces), each oriented to face +z as tessellate(patch, ...) below.
///
/// Trims: a grid triangle with all three corners inside the face's trim is kept whole, one with none
/// is dropped, and one with some is clipped along its edges: the trim's crossing of each edge with one
/// corner in and one out is found by bisection (to rounding) and the inside part kept as one triangle or
/// two. Every vertex then lies on the face inside (or on) its trim, and neighbouring cut triangles share
/// their crossing vertices. Between two crossings the mesh follows the trim by a straight chord in
/// (u, v), so it may deviate from a curved trim by the chord's sagitta within one cell; trim features
/// smaller than a cell (a notch between two corners of an edge, an island or a hole within one
/// triangle) are not seen.
/// @throw InputError if `spacing_mm` is not a positive finite number or the mesh would have more than
/// kMaxTessellationTriangles triangles.
[[nodiscard]] TriangleMesh tessellate(const Part& part, double spacing_mm);

/// The part as one triangle mesh with every face on a cells_u x cells_v grid over its parameter
/// rectangle (trims as tessellate(part, spacing_mm)); a mesh part as it is.
/// @throw InputError if a cell count is below 1 or the mesh would be too large.
[[nodiscard]] TriangleMesh tessellate(const Part& part, int cells_u, int cells_v);

/// The (cells_u + 1) x (cells_v + 1) grid of points S(i / cells_u, j / cells_v), vertex
/// i * (cells_v + 1) + j, each cell split along its (i, j)-(i + 1, j + 1) diagonal into two triangles.
/// Every vertex lies exactly on the patch. All triangles share one orientation, chosen so that the
/// mesh faces +z, the side the tool comes from: counter-clockwise seen from above wherever the patch
/// is a height field (the sign of the mesh's projected area on the xy-plane decides; parametric order
/// S_u x S_v if that area is zero). The same tessellation as a one-face part's.
/// @throw InputError if a cell count is below 1 or the mesh would have more than
/// kMaxTessellationTriangles triangles.
[[nodiscard]] TriangleMesh tessellate(const BezierPatch& patch, int cells_u, int cells_v);

/// tessellate(patch, cells_u, cells_v) with the fewest cells that keep every grid edge at most
/// `spacing_mm` long (the cells tessellate(part, spacing_mm) chooses). A cell's diagonal is at most the
/// sum of its two edges, and about sqrt(2) times the spacing where S_u and S_v are near orthogonal (the
/// paper's surfaces). The bound comes from the control net (the hodograph): |S_u| <= m max_ij
/// |P_i+1,j - P_ij|.
/// @throw InputError if `spacing_mm` is not a positive finite number or the mesh would be too large.
[[nodiscard]] TriangleMesh tessellate_to_spacing(const BezierPatch& patch, double spacing_mm);

}  // namespace vcrf
