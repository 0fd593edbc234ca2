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
/// Added to the near bound (mm): far above the round-off of its touches, far below any tolerance.
constexpr double kCurvatureBoundSlack = 1e-9;

/// The hull's touch at a point, and its gradient where the point is well inside the shadow: the touch is
/// concave, so its tangent plane there is above it everywhere. Nearer the rim than kMinTangentDepth
/// (a fraction of Ri, the depth of the lower sheet below the insert-centre plane) the gradient grows
/// without bound and a round-off of rho moves the touch by more than the bounds' slack: no tangent.
constexpr double kMinTangentDepth = 1e-3;

struct InFrame {
  Vec3 across;  // the point's offset across the axis
  double rho, z;
  double touch;  // the hull's
  double own;    // the tool's own (a torus's inner half lies above the hull's flat bottom)
  bool has_tangent;
  Vec3 gradient;  // of the hull's touch, where has_tangent
};

InFrame in_frame(const AxialTouchShape& tool, const Vec3& s) {
  const Vec3 d = s - tool.centre;
  InFrame f;
  f.z = d.dot(tool.axis);
  f.across = d - f.z * tool.axis;
  f.rho = f.across.norm();
  const double off = f.rho - tool.ro;
  const double w2 = tool.ri * tool.ri - off * off;
  f.own = w2 >= 0 ? f.z + std::sqrt(w2) : -kInf;
  if (off <= 0) {  // the flat bottom: the touch is the height along the axis plus Ri
    f.touch = f.z + tool.ri, f.has_tangent = true, f.gradient = tool.axis;
    if (tool.kind == CutterKind::Bullnose) f.own = f.touch;
    return f;
  }
  f.touch = f.own;
  f.has_tangent = w2 > kMinTangentDepth * kMinTangentDepth * tool.ri * tool.ri;
  if (f.has_tangent) f.gradient = tool.axis - (off / std::sqrt(w2) / f.rho) * f.across;
  return f;
}

/// The hull's deepest reach below the insert-centre plane over distances from the axis in [lo, hi]:
/// Ri at the major radius and inside it, less beyond; NaN beyond the tool's reach.
double deepest_reach(const AxialTouchShape& tool, double lo, double hi) {
  const double off = std::max(std::clamp(tool.ro, lo, hi) - tool.ro - kBoundRoundOff, 0.0);
  return off > tool.ri ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(tool.ri * tool.ri - off * off);
}

/// The largest second derivative of the hull's lower sheet along a unit line, over the points no
/// farther than rho_max from the axis (all in the hull's shadow); +infinity where rho_max is not. The
/// sheet is -sqrt(Ri^2 - off^2) at off = rho - Ro > 0 and flat inside: along a line, its second
/// derivative is at most max(z'', z'/rho) <= z'' = Ri^2 / (Ri^2 - off^2)^(3/2), which grows with off
/// (docs/meshes.md, "Bounding a facet's touch").
double hull_curvature(const AxialTouchShape& tool, double rho_max) {
  const double off = rho_max - tool.ro;
  if (!(off < tool.ri)) return kInf;
  if (off <= 0) return 0;
  const double w2 = tool.ri * tool.ri - off * off;
  return tool.ri * tool.ri / (w2 * std::sqrt(w2));
}

/// A torus's own touch z + sqrt(Ri^2 - off^2) is not concave inside the major radius (its inner half is
/// saddle-shaped), but its second derivative along a unit line is still at least -Ri^2 / (Ri^2 -
/// off^2)^(3/2) on both halves (docs/meshes.md): this, at the largest |off| over distances from the axis
/// in [rho_lo, rho_hi]; +infinity where they are not all on the torus's sheet.
double torus_curvature(const AxialTouchShape& tool, double rho_lo, double rho_hi) {
  const double off = std::max(rho_hi - tool.ro, tool.ro - rho_lo);
  if (!(off < tool.ri)) return kInf;
  const double w2 = tool.ri * tool.ri - off * off;
  return tool.ri * tool.ri / (w2 * std::sqrt(w2));
}

}  // namespace

double edge_touch_bound(const Vec3& p, const Vec3& q, const AxialTouchShape& tool) {
  const InFrame fp = in_frame(tool, p), fq = in_frame(tool, q);
  const Vec3 d = fq.across - fp.across;
  const double dd = d.squaredNorm();
  const double w = dd > 0 ? std::clamp(-fp.across.dot(d) / dd, 0.0, 1.0) : 0.0;
  const double rho_max = std::max(fp.rho, fq.rho);
  const double rho_min = (fp.across + w * d).norm();
  const double reach = deepest_reach(tool, rho_min, rho_max);
  if (std::isnan(reach)) return -kInf;
  const double far = std::max(fp.z, fq.z) + reach;
  // Near: as a facet's (below), over a segment, whose spread is at most a quarter of its length squared.
  const double k = hull_curvature(tool, rho_max);
  if (!std::isfinite(k)) return far;
  const double length2 = (q - p).squaredNorm();
  double near = std::max(fp.touch, fq.touch) + k * length2 / 8;
  // And below both ends' tangents, the touch being concave along the segment.
  if (fp.has_tangent && fq.has_tangent) {
    const double mp = fp.gradient.dot(q - p), mq = fq.gradient.dot(q - p);  // slopes per unit of w in [0, 1]
    double tangents;
    if (mp <= 0) tangents = fp.touch;
    else if (mq >= 0) tangents = fq.touch;
    else tangents = fp.touch + mp * std::clamp((fq.touch - fp.touch - mq) / (mp - mq), 0.0, 1.0);
    near = std::min(near, tangents);
  }
  if (tool.kind == CutterKind::Torus) {
    const double kt = torus_curvature(tool, rho_min, rho_max);
    if (std::isfinite(kt)) near = std::min(near, std::max(fp.own, fq.own) + kt * length2 / 8);
  }
  return std::min(far, near + kCurvatureBoundSlack);
}

double facet_touch_bound(const Vec3& a, const Vec3& b, const Vec3& c, const AxialTouchShape& tool) {
  const InFrame f[3] = {in_frame(tool, a), in_frame(tool, b), in_frame(tool, c)};
  const Vec3* v[3] = {&a, &b, &c};
  const double rho_max = std::max({f[0].rho, f[1].rho, f[2].rho});
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  // Far: every point of the facet is within its longest edge of each vertex, so no nearer the axis than
  // the nearest vertex less that edge (rho is 1-Lipschitz), and no farther than the farthest vertex
  // (rho is convex).
  const double rho_min = std::max(0.0, std::min({f[0].rho, f[1].rho, f[2].rho}) - std::sqrt(longest2));
  const double reach = deepest_reach(tool, rho_min, rho_max);
  if (std::isnan(reach)) return -kInf;
  double bound = std::max({f[0].z, f[1].z, f[2].z}) + reach;
  // Near: where the whole facet is in the hull's shadow, its corners' highest touch plus the curvature.
  const double k = hull_curvature(tool, rho_max);
  if (std::isfinite(k))
    bound = std::min(bound, std::max({f[0].touch, f[1].touch, f[2].touch}) + k * longest2 / 6 + kCurvatureBoundSlack);
  // A torus's own corners' touch plus its curvature: inside the major radius, far below the hull's.
  if (tool.kind == CutterKind::Torus) {
    const double kt = torus_curvature(tool, rho_min, rho_max);
    if (std::isfinite(kt))
      bound = std::min(bound, std::max({f[0].own, f[1].own, f[2].own}) + kt * longest2 / 6 + kCurvatureBoundSlack);
  }
  // Below each corner's tangent plane (the touch is concave), whose highest over the facet is at a corner.
  for (int i = 0; i < 3; ++i) {
    if (!f[i].has_tangent) continue;
    const double rise = std::max({0.0, f[i].gradient.dot(*v[(i + 1) % 3] - *v[i]), f[i].gradient.dot(*v[(i + 2) % 3] - *v[i])});
    bound = std::min(bound, f[i].touch + rise + kCurvatureBoundSlack);
  }
  return bound;
}

}  // namespace vcrf
