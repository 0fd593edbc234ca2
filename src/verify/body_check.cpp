#include "verify/body_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "verify/motion.h"
#include "vcrf/error.h"

namespace vcrf::verify {
namespace {

constexpr long long kMaxBodyPoints = 40'000'000;  // the same limit as the face samples
constexpr int kMaxBucketsPerSide = 2048;
constexpr int kMaxSubSteps = 20000;  // per move
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Intrusion {
  int cylinder = -1;
  Vec3 point{0, 0, 0};
  double depth = -kInf;
};

/// The highest height above the tip at which a cylinder's points can lie below top_z when the axis is
/// tilted no further than cos_t from vertical and the tip is no lower than tip_z.
double relevant_top(const ToolCylinder& c, double tip_z, double cos_t, double top_z) {
  if (!(cos_t > 0)) return c.to_mm;  // the axis does not point up: every height may matter
  const double sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
  return std::min(c.to_mm, (top_z - tip_z + c.radius_mm * sin_t) / cos_t);
}

/// The deepest part point inside any cylinder at the pose.
Intrusion deepest_at(const std::vector<ToolCylinder>& stack, const Vec3& tip, const Vec3& axis,
                     const BodyPoints& points) {
  Intrusion out;
  const double sin_t = std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
  double reach = -1;
  for (const ToolCylinder& c : stack) {
    const double h = relevant_top(c, tip.z(), axis.z(), points.top_z());
    if (h > c.from_mm) reach = std::max(reach, h * sin_t + c.radius_mm);
  }
  if (reach < 0) return out;
  if (!std::isfinite(reach)) reach = std::numeric_limits<double>::max();
  points.for_each_within(tip.head<2>(), reach, [&](const Vec3& x) {
    const Vec3 d = x - tip;
    const double h = d.dot(axis);
    const double rho = (d - h * axis).norm();
    for (int k = 0; k < static_cast<int>(stack.size()); ++k) {
      const ToolCylinder& c = stack[k];
      const double depth = std::min({c.radius_mm - rho, h - c.from_mm, c.to_mm - h});
      if (depth > out.depth) out = Intrusion{k, x, depth};
    }
  });
  return out;
}

}  // namespace

BodyPoints::BodyPoints(std::vector<Vec3> points, double spacing_mm) : spacing_(spacing_mm) {
  if (points.empty()) throw InputError("the part has no points to check the tool's body against");
  Vec2 hi = points.front().head<2>();
  lo_ = hi;
  top_z_ = -kInf;
  for (const Vec3& p : points) {
    lo_ = lo_.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    top_z_ = std::max(top_z_, p.z());
  }
  // Buckets of a few spacings, at most kMaxBucketsPerSide a side.
  const double extent = std::max({hi.x() - lo_.x(), hi.y() - lo_.y(), 1e-9});
  size_ = std::max(4 * spacing_mm, extent / kMaxBucketsPerSide);
  columns_ = std::clamp(static_cast<int>((hi.x() - lo_.x()) / size_) + 1, 1, kMaxBucketsPerSide);
  rows_ = std::clamp(static_cast<int>((hi.y() - lo_.y()) / size_) + 1, 1, kMaxBucketsPerSide);
  std::vector<int> cell(points.size());
  start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    cell[k] = row(points[k].y()) * columns_ + column(points[k].x());
    ++start_[cell[k] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  points_.resize(points.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < points.size(); ++k) points_[fill[cell[k]]++] = points[k];
}

std::vector<Vec3> mesh_body_points(const TriangleMesh& mesh, double spacing_mm) {
  std::vector<Vec3> out;
  out.reserve(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
    const double steps = std::ceil(longest / spacing_mm);
    if (!(steps < 1e5) || static_cast<long long>(out.size()) + (steps + 1) * (steps + 2) / 2 > kMaxBodyPoints)
      throw InputError("the mesh needs more than " + std::to_string(kMaxBodyPoints) +
                       " points to check the tool's body at this sample spacing");
    const int n = std::max(1, static_cast<int>(steps));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) out.push_back(a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a));
  }
  return out;
}

void check_tool_body(const Toolpath& path, const Cutter& cutter, const VerifyOptions& options,
                     const BodyPoints& points, VerifyReport& report) {
  const std::vector<ToolCylinder> stack = options.body.cylinders(cutter);
  const auto record = [&](const Intrusion& hit, int from, int to, double s) {
    const ToolPosition& row = path.positions[from];
    report.body_collisions.push_back(
        BodyCollisionCheck{from, to, s, row.pass, row.index, stack[hit.cylinder].name, hit.point, hit.depth});
  };
  const int rows = static_cast<int>(path.positions.size());
  for (int i = 0; i < rows; ++i) {
    const ToolPosition& p = path.positions[i];
    const Intrusion hit = deepest_at(stack, p.tip, p.axis, points);
    if (hit.depth > options.tolerance_mm) record(hit, i, -1, 0);
  }
  if (options.check_motion) {
    for (int i = 0; i + 1 < rows; ++i) {
      const ToolPosition &a = path.positions[i], &b = path.positions[i + 1];
      if (!is_checked_move(a, b)) continue;
      const PlannedMove move(a, b, i);
      // R: no relevant cylinder point lies farther from the tip (at any pose of the move).
      const double cos_t = std::min(a.axis.z(), b.axis.z());
      double farthest = 0;
      for (const ToolCylinder& c : stack) {
        const double h = relevant_top(c, std::min(a.tip.z(), b.tip.z()), cos_t, points.top_z());
        if (h > c.from_mm) farthest = std::max(farthest, std::hypot(h, c.radius_mm));
      }
      if (farthest == 0) continue;  // no cylinder comes below the part's top
      const std::vector<double> sub = sub_step_parameters(move, farthest, points.spacing_mm(), kMaxSubSteps);
      Intrusion worst;
      double worst_s = 0;
      for (std::size_t k = 1; k + 1 < sub.size(); ++k) {
        const double s = sub[k];
        const Intrusion hit = deepest_at(stack, move.tip(s), move.axis(s), points);
        if (hit.depth > worst.depth) worst = hit, worst_s = s;
      }
      if (worst.depth > options.tolerance_mm) record(worst, i, i + 1, worst_s);
    }
  }
  if (!report.body_collisions.empty()) report.passed = false;
}

}  // namespace vcrf::verify
