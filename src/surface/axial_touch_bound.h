// Upper bounds of the axial touch (the height along the tool's axis at which the tool moving along it
// touches a point: vertical_ray.h's touch height in the tool's frame) over a mesh's edge or facet,
// cheap enough to skip the elements that cannot rise above a touch already found. docs/meshes.md,
// "Bounding a facet's touch".
#pragma once

#include <limits>

#include "vcrf/geometry.h"
#include "vcrf/part_surface.h"

namespace vcrf {

/// An upper bound of the axial touch over the segment p-q: the least of two, as facet_touch_bound's
/// (below) over a segment, whose spread is at most a quarter of its length squared. -infinity where the
/// whole segment is beyond the tool's reach.
[[nodiscard]] double edge_touch_bound(const Vec3& p, const Vec3& q, const AxialTouchShape& tool);

/// An upper bound of the axial touch over the facet a, b, c: the least of three, all from the hull's touch
/// (which is concave where finite). Near the contacts, its corners' highest hull touch plus the hull's
/// curvature over the facet (its second derivative along any line of the facet is at least -K, so
/// nowhere inside does it rise more than K/2 times the facet's spread, at most its longest edge squared
/// over 3, above its corners'); where it slopes, each corner's tangent plane, highest at another corner;
/// far from the contacts, the highest corner along the axis plus the hull's deepest reach over the
/// facet's distances from the axis. -infinity where the whole facet is beyond the tool's reach. Once one
/// of them is at or below `enough`, that one is returned (the caller only asks whether the facet can
/// rise above it), without working out the others.
[[nodiscard]] double facet_touch_bound(const Vec3& a, const Vec3& b, const Vec3& c, const AxialTouchShape& tool,
                                       double enough = -std::numeric_limits<double>::infinity());

/// An upper bound of the axial touch over a cylinder: every point within `radius` of `centre` across the
/// unit `normal` and within `half_height` of it along. The hull's tangent plane at the centre (its touch
/// is concave) is above the touch everywhere, and its highest over the cylinder is
/// t(centre) + |g . normal| half_height + |g across normal| radius, g the gradient. Near a contact g is
/// close to the part's normal, so a cylinder flat along the part is bounded tightly. +infinity where the
/// centre is beyond the shadow or by its rim (no tangent plane there).
[[nodiscard]] double cylinder_touch_bound(const Vec3& centre, const Vec3& normal, double half_height, double radius,
                                          const AxialTouchShape& tool);

}  // namespace vcrf
