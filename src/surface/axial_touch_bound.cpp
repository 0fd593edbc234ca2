#include "surface/axial_touch_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vcrf {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The far bound's distance from the axis is taken this much (mm) nearer the major radius: far more
/// than the round-off of a distance of parts of a metre, far less than any tolerance (near the rim the
/// square root turns a round-off of rho into far more).
constexpr double kBoundRoundOff = 1e-12;
/// Added to the near bounds (mm): far above the round-off of their touches, far below any tolerance.
constexpr double kSlack = 1e-9;
/// Nearer the rim than this fraction of Ri in depth (the lower sheet's below the insert-centre plane)
/// the hull's gradient grows without bound and a round-off of rho moves the touch by more than the
/// slack: no tangent plane there.
constexpr double kMinTangentDepth = 1e-3;

/// A point in the tool's frame, and the tool's touch there.
struct Corner {
  Vec3 across;   // the point's offset across the axis
  double rho, z; // its distance from the axis, its height along it above the centre
  double off;    // rho - Ro
  double w;      // the lower sheet's depth sqrt(Ri^2 - off^2); NaN beyond the sheet
  double hull;   // the hull's touch (-infinity beyond the rim)
  double own;    // the tool's own (a torus's inner half lies above the hull's flat bottom)
};

Corner corner(const AxialTouchShape& tool, const Vec3& s) {
  const Vec3 d = s - tool.centre;
  Corner f;
  f.z = d.dot(tool.axis);
  f.across = d - f.z * tool.axis;
  f.rho = f.across.norm();
  f.off = f.rho - tool.ro;
  const double w2 = tool.ri * tool.ri - f.off * f.off;
  f.w = w2 >= 0 ? std::sqrt(w2) : std::numeric_limits<double>::quiet_NaN();
  f.own = w2 >= 0 ? f.z + f.w : -kInf;
  f.hull = f.off <= 0 ? f.z + tool.ri : f.own;
  if (tool.kind == CutterKind::Bullnose) f.own = f.hull;
  return f;
}

/// The hull's touch is concave, so its tangent plane at a point of the shadow is above it everywhere:
/// its gradient there, the axis less (off / w) times the unit vector across it (the axis alone on the
/// flat bottom). False where the point is within kMinTangentDepth of the rim or beyond it.
bool hull_gradient(const AxialTouchShape& tool, const Corner& f, Vec3& out) {
  if (f.off <= 0) {
    out = tool.axis;
    return true;
  }
  if (!(f.w > kMinTangentDepth * tool.ri)) return false;
  out = tool.axis - (f.off / (f.w * f.rho)) * f.across;
  return true;
}

/// The hull's deepest reach below the insert-centre plane over distances from the axis in [lo, hi]:
/// Ri at the major radius and inside it, less beyond; NaN beyond the tool's reach.
double deepest_reach(const AxialTouchShape& tool, double lo, double hi) {
  const double off = std::max(std::clamp(tool.ro, lo, hi) - tool.ro - kBoundRoundOff, 0.0);
  return off > tool.ri ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(tool.ri * tool.ri - off * off);
}

/// Ri^2 / (Ri^2 - off^2)^(3/2), the largest curvature of the lower sheet at |off| (docs/meshes.md,
/// "Bounding a facet's touch"); +infinity at or beyond the rim.
double sheet_curvature(const AxialTouchShape& tool, double off) {
  if (!(std::abs(off) < tool.ri)) return kInf;
  const double w2 = tool.ri * tool.ri - off * off;
  return tool.ri * tool.ri / (w2 * std::sqrt(w2));
}

/// The largest second derivative of the hull's lower sheet along a unit line, over the points no
/// farther than rho_max from the axis (all in its shadow: +infinity where they are not). The sheet is
/// -sqrt(Ri^2 - off^2) at off > 0 and flat inside; along a line its second derivative is at most
/// max(z'', z'/rho) <= z'', which grows with off.
double hull_curvature(const AxialTouchShape& tool, double rho_max) {
  const double off = rho_max - tool.ro;
  return off <= 0 ? 0 : sheet_curvature(tool, off);
}

/// A torus's own touch z + sqrt(Ri^2 - off^2) is not concave inside the major radius (its inner half is
/// saddle-shaped), but its second derivative along a unit line is at least -sheet_curvature on both
/// halves: this at the largest |off| over distances from the axis in [rho_lo, rho_hi] (+infinity where
/// they are not all on the torus's sheet).
double torus_curvature(const AxialTouchShape& tool, double rho_lo, double rho_hi) {
  return sheet_curvature(tool, std::max(rho_hi - tool.ro, tool.ro - rho_lo));
}

}  // namespace

double edge_touch_bound(const Vec3& p, const Vec3& q, const AxialTouchShape& tool) {
  const Corner fp = corner(tool, p), fq = corner(tool, q);
  const Vec3 d = fq.across - fp.across;
  const double dd = d.squaredNorm();
  const double w = dd > 0 ? std::clamp(-fp.across.dot(d) / dd, 0.0, 1.0) : 0.0;
  const double rho_min = (fp.across + w * d).norm(), rho_max = std::max(fp.rho, fq.rho);
  const double reach = deepest_reach(tool, rho_min, rho_max);
  if (std::isnan(reach)) return -kInf;
  const double far = std::max(fp.z, fq.z) + reach;
  // Near: as a facet's (below), over a segment, whose spread is at most a quarter of its length squared.
  const double k = hull_curvature(tool, rho_max);
  if (!std::isfinite(k)) return far;
  const double length2 = (q - p).squaredNorm();
  double near = std::max(fp.hull, fq.hull) + k * length2 / 8;
  // And below both ends' tangents, the touch being concave along the segment.
  Vec3 gp, gq;
  if (hull_gradient(tool, fp, gp) && hull_gradient(tool, fq, gq)) {
    const double mp = gp.dot(q - p), mq = gq.dot(q - p);  // slopes per unit of the segment's parameter
    double tangents;
    if (mp <= 0) tangents = fp.hull;
    else if (mq >= 0) tangents = fq.hull;
    else tangents = fp.hull + mp * std::clamp((fq.hull - fp.hull - mq) / (mp - mq), 0.0, 1.0);
    near = std::min(near, tangents);
  }
  if (tool.kind == CutterKind::Torus) {
    const double kt = torus_curvature(tool, rho_min, rho_max);
    if (std::isfinite(kt)) near = std::min(near, std::max(fp.own, fq.own) + kt * length2 / 8);
  }
  return std::min(far, near + kSlack);
}

double facet_touch_bound(const Vec3& a, const Vec3& b, const Vec3& c, const AxialTouchShape& tool, double enough) {
  const Corner f[3] = {corner(tool, a), corner(tool, b), corner(tool, c)};
  const double rho_max = std::max({f[0].rho, f[1].rho, f[2].rho});
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  double bound = kInf;
  const auto settles = [&](double candidate) {
    bound = std::min(bound, candidate);
    return bound <= enough;
  };
  // 1. Near the contacts: the corners' highest touch plus the curvature, where the whole facet is in the
  //    shadow; the hull's, and a torus's own (inside the major radius far below the hull's).
  const double k = hull_curvature(tool, rho_max);
  if (std::isfinite(k) && settles(std::max({f[0].hull, f[1].hull, f[2].hull}) + k * longest2 / 6 + kSlack)) return bound;
  // Every point of the facet is within its longest edge of each corner, so no nearer the axis than the
  // nearest corner less that edge (rho is 1-Lipschitz), and no farther than the farthest (rho is convex).
  const double rho_min = std::max(0.0, std::min({f[0].rho, f[1].rho, f[2].rho}) - std::sqrt(longest2));
  if (tool.kind == CutterKind::Torus) {
    const double kt = torus_curvature(tool, rho_min, rho_max);
    if (std::isfinite(kt) && settles(std::max({f[0].own, f[1].own, f[2].own}) + kt * longest2 / 6 + kSlack)) return bound;
  }
  // 2. Where the touch slopes: below each corner's tangent plane, whose highest over the facet is at a
  //    corner.
  const Vec3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    Vec3 g;
    if (!hull_gradient(tool, f[i], g)) continue;
    const double rise = std::max({0.0, g.dot(*v[(i + 1) % 3] - *v[i]), g.dot(*v[(i + 2) % 3] - *v[i])});
    if (settles(f[i].hull + rise + kSlack)) return bound;
  }
  // 3. Far from them (and near the rim): the highest corner along the axis plus the deepest reach.
  const double reach = deepest_reach(tool, rho_min, rho_max);
  return std::isnan(reach) ? -kInf : std::min(bound, std::max({f[0].z, f[1].z, f[2].z}) + reach);
}

double cylinder_touch_bound(const Vec3& centre, const Vec3& normal, double half_height, double radius,
                            const AxialTouchShape& tool) {
  const Corner f = corner(tool, centre);
  Vec3 g;
  if (!hull_gradient(tool, f, g)) return kInf;
  const double along = g.dot(normal);
  return f.hull + std::abs(along) * half_height + (g - along * normal).norm() * radius + kSlack;
}

}  // namespace vcrf
