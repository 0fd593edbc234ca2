// Test helper: a Bézier patch cut into sub-patches by de Casteljau's algorithm, and parts made of them.
// Sub-patch [u0, u1] x [v0, v1] of S reparametrised over [0, 1]^2 is exactly S restricted there, so a
// part of the pieces is the same surface as the patch.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/part.h"

namespace vcrf::test {

/// de Casteljau at t on the control polygon `p` (in place): p becomes the left piece [0, t] and the
/// returned polygon the right piece [t, 1].
inline std::vector<Vec3> split_curve(std::vector<Vec3>& p, double t) {
  const int n = static_cast<int>(p.size()) - 1;
  std::vector<Vec3> left(p.size()), right(p.size());
  std::vector<Vec3> w = p;
  for (int r = 0; r <= n; ++r) {
    left[r] = w[0];
    right[n - r] = w[n - r];
    for (int i = 0; i < n - r; ++i) w[i] = (1 - t) * w[i] + t * w[i + 1];
  }
  p = left;
  return right;
}

/// The net of S restricted to u in [0, t] (`upper` false) or [t, 1] (true), over [0, 1] again.
inline std::vector<std::vector<Vec3>> split_net_u(const std::vector<std::vector<Vec3>>& net, double t, bool upper) {
  const std::size_t rows = net.size(), cols = net[0].size();
  std::vector<std::vector<Vec3>> out(rows, std::vector<Vec3>(cols));
  for (std::size_t j = 0; j < cols; ++j) {
    std::vector<Vec3> column(rows);
    for (std::size_t i = 0; i < rows; ++i) column[i] = net[i][j];
    const std::vector<Vec3> right = split_curve(column, t);
    for (std::size_t i = 0; i < rows; ++i) out[i][j] = upper ? right[i] : column[i];
  }
  return out;
}

inline std::vector<std::vector<Vec3>> transpose(const std::vector<std::vector<Vec3>>& net) {
  std::vector<std::vector<Vec3>> out(net[0].size(), std::vector<Vec3>(net.size()));
  for (std::size_t i = 0; i < net.size(); ++i)
    for (std::size_t j = 0; j < net[0].size(); ++j) out[j][i] = net[i][j];
  return out;
}

inline std::vector<std::vector<Vec3>> net_of(const BezierPatch& patch) {
  std::vector<std::vector<Vec3>> net(patch.degree_u() + 1, std::vector<Vec3>(patch.degree_v() + 1));
  for (int i = 0; i <= patch.degree_u(); ++i)
    for (int j = 0; j <= patch.degree_v(); ++j) net[i][j] = patch.control_point(i, j);
  return net;
}

/// The four sub-patches of `patch` cut at u = su and v = sv, in the order
/// [0, su] x [0, sv], [su, 1] x [0, sv], [0, su] x [sv, 1], [su, 1] x [sv, 1].
inline std::vector<BezierPatch> split_in_four(const BezierPatch& patch, double su, double sv) {
  std::vector<BezierPatch> out;
  const auto net = net_of(patch);
  for (const bool v_upper : {false, true})
    for (const bool u_upper : {false, true}) {
      const auto in_u = split_net_u(net, su, u_upper);
      out.emplace_back(transpose(split_net_u(transpose(in_u), sv, v_upper)));
    }
  return out;
}

/// A part of these faces, untrimmed, labelled "sub-patch 1", "sub-patch 2", ...
inline Part part_of_patches(const std::vector<BezierPatch>& patches) {
  std::vector<PartFace> faces;
  for (std::size_t k = 0; k < patches.size(); ++k)
    faces.push_back(PartFace{std::make_shared<BezierPatch>(patches[k]), {}, "sub-patch " + std::to_string(k + 1)});
  return Part::of_faces("split", std::move(faces));
}

/// A part of one face with these trimming loops.
inline Part trimmed_part(const BezierPatch& patch, std::vector<ParamLoop> trim) {
  return Part::of_faces("trimmed", {PartFace{std::make_shared<BezierPatch>(patch), std::move(trim), "trimmed face"}});
}

/// A closed polygon of `n` vertices on the circle of `radius` about `centre`, in parameters.
inline ParamLoop circle_loop(const Vec2& centre, double radius, int n) {
  ParamLoop loop;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / n;
    loop.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return loop;
}

}  // namespace vcrf::test
