// Checks the property and hostile-geometry tests share: every number of a toolpath finite, two toolpaths
// the same bits, and the verifier's verdict with the only honest failure a row that says so itself.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "vcrf/toolpath.h"
#include "vcrf/verifier.h"

namespace vcrf::test {

inline bool finite(const ToolPosition& p) {
  return p.tip.allFinite() && p.axis.allFinite() && std::isfinite(p.drop_z) && std::isfinite(p.tilt_deg) &&
         (!p.p1 || p.p1->allFinite()) && (!p.p2 || p.p2->allFinite());
}

/// Every row finite (no NaN, no infinity) with an axis of unit length.
inline void expect_finite_rows(const Toolpath& path) {
  for (std::size_t k = 0; k < path.positions.size(); ++k) {
    const ToolPosition& r = path.positions[k];
    EXPECT_TRUE(finite(r)) << "row " << k << " (pass " << r.pass << ", index " << r.index << ") has a non-finite value";
    EXPECT_NEAR(r.axis.norm(), 1, 1e-12) << "row " << k;
  }
}

/// The same bits in every field (only meaningful for finite rows: NaN would differ from itself).
inline bool same_bits(const ToolPosition& a, const ToolPosition& b) {
  const auto eq = [](double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); };
  const auto eq3 = [&](const Vec3& x, const Vec3& y) { return eq(x.x(), y.x()) && eq(x.y(), y.y()) && eq(x.z(), y.z()); };
  const auto eq_opt = [&](const std::optional<Vec3>& x, const std::optional<Vec3>& y) {
    return x.has_value() == y.has_value() && (!x || eq3(*x, *y));
  };
  return a.pass == b.pass && a.index == b.index && a.kind == b.kind && a.status == b.status &&
         eq(a.footprint.x(), b.footprint.x()) && eq(a.footprint.y(), b.footprint.y()) && eq3(a.tip, b.tip) &&
         eq3(a.axis, b.axis) && eq(a.drop_z, b.drop_z) && eq(a.tilt_deg, b.tilt_deg) && eq_opt(a.p1, b.p1) &&
         eq_opt(a.p2, b.p2) && a.p1_face == b.p1_face && a.p2_face == b.p2_face;
}

inline void expect_same_bits(const Toolpath& a, const Toolpath& b, const std::string& what) {
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  for (std::size_t k = 0; k < a.positions.size(); ++k)
    EXPECT_TRUE(same_bits(a.positions[k], b.positions[k])) << what << ": row " << k << " differs";
}

/// The verifier's verdict on `path`: no position or move gouges, no contact is off, and the tool's
/// body, shank or holder meets the part only at a row whose status already says so (BodyCollision: an
/// honest per-position status, not a clean cut). Some cut position was checked.
inline void expect_verified(const VerifyReport& report, const Toolpath& path, const VerifyOptions& vo) {
  EXPECT_EQ(report.gouging, 0) << format_verify_report(report, vo);
  EXPECT_EQ(report.contacts_off, 0) << format_verify_report(report, vo);
  EXPECT_EQ(report.moves_gouging, 0) << format_verify_report(report, vo);
  for (const BodyCollisionCheck& b : report.body_collisions) {
    const bool row_says_so = b.to < 0 && path.positions[b.from].status == ContactStatus::BodyCollision;
    EXPECT_TRUE(row_says_so) << "the " << b.cylinder << " meets the part " << b.depth_mm << " mm deep at row " << b.from
                             << (b.to >= 0 ? " (a move)" : "") << ", which is not marked body-collision";
  }
  EXPECT_GT(report.checked, 0);
}

}  // namespace vcrf::test
