// Metamorphic properties over random parts and cutters (issue 10, item 5): rotating the part about z,
// translating it or scaling it (the tool and the planner's lengths with it) moves the toolpath the same
// way. The part is moved by vcrf::moved (include/vcrf/part.h), the footprint by the same similarity.
//
// Tolerance. Each run meets the planner's own accuracy: tip height within drop_tolerance_mm of the
// exact drop, tilt within tilt_tolerance_deg of the exact tilt. The tilted tip is the dropped tip turned
// by beta about the pseudo-insert axis through O1 (the insert centre over P), |tip - O1| =
// sqrt(Ro^2 + Ri^2); so two runs' tips differ by at most 2 drop_tol + 2 tilt_tol sqrt(Ro^2 + Ri^2)
// (tilt in radians) and their axes by at most 2 tilt_tol. At scale s the part, the tool and the drop
// tolerance are s times larger, so the mapped tips are compared to s times that bound.
//
// The contacts are not compared point to point: where tool and part nearly conform the contact slides
// far along the valley for a tiny change of the pose (the pose is well conditioned, its contact point
// is not). Instead each run's contacts, mapped into the other's frame, must lie on the other run's
// tool: within the pose bound (every tool point within Ro + 2 Ri of the tip moves by at most the tip's
// change plus that distance times the axis's), plus, for a second contact, the tie the planner allows
// (tests/property/plan_properties_test.cpp, tie_gap_mm).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "support/random_cases.h"
#include "support/tool_distance.h"
#include "vcrf/planner.h"
#include "vcrf/planner_surface.h"

namespace vcrf {
namespace {

constexpr double kMaxSlope = 0.8;
constexpr double kDeg = std::numbers::pi / 180;

struct MetamorphicCase {
  test::RandomPart part;
  Cutter cutter;
  std::vector<FootprintPoint> footprint;
  Similarity placement;
  std::string description;
};

/// One random part, cutter and footprint, and a similarity of the kind asked for.
enum class Motion { Rotate, Translate, Scale };

MetamorphicCase metamorphic_case(unsigned seed, Motion motion) {
  std::mt19937 rng(seed);
  MetamorphicCase c;
  c.part = test::random_part(rng, kMaxSlope);
  c.cutter = test::random_cutter(rng);
  c.footprint = make_footprint(test::random_footprint(rng, c.part));
  std::ostringstream s;
  s.precision(6);
  s << test::rerun_hint(seed) << ": " << c.part.description << "; " << test::describe(c.cutter) << "; ";
  if (motion == Motion::Rotate) {
    c.placement.rotate_z_rad = test::uniform(rng, -std::numbers::pi, std::numbers::pi);
    s << "rotated " << c.placement.rotate_z_rad / kDeg << " deg about z";
  } else if (motion == Motion::Translate) {
    c.placement.translation = Vec3(test::uniform(rng, -300, 300), test::uniform(rng, -300, 300), test::uniform(rng, -100, 100));
    s << "translated by (" << c.placement.translation.transpose() << ")";
  } else {
    c.placement.scale = std::exp(test::uniform(rng, std::log(0.2), std::log(5.0)));
    s << "scaled by " << c.placement.scale;
  }
  c.description = s.str();
  return c;
}

/// The point that `m` moves to `q`.
Vec3 unmoved(const Similarity& m, const Vec3& q) {
  const Vec3 d = (q - m.translation) / m.scale;
  const double c = std::cos(m.rotate_z_rad), s = std::sin(m.rotate_z_rad);
  return Vec3(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
}

/// Plans the footprint on the part as given and on the moved part (footprint moved with it).
void expect_toolpath_moves_with_the_part(const MetamorphicCase& c) {
  SCOPED_TRACE(c.description);
  const Similarity& m = c.placement;
  const double s = m.scale;
  const Part moved_part = moved(c.part.part, m);
  Cutter moved_cutter = c.cutter;
  moved_cutter.ro *= s, moved_cutter.ri *= s;
  const PlanOptions options;
  PlanOptions moved_options = options;
  moved_options.drop_tolerance_mm *= s;
  moved_options.lift_clearance_mm *= s;
  const double spacing = test::sample_spacing_for(c.cutter);
  const auto surface = planner_surface(c.part.part, spacing);
  const auto moved_surface = planner_surface(moved_part, s * spacing);
  std::vector<FootprintPoint> moved_footprint = c.footprint;
  for (FootprintPoint& f : moved_footprint) f.xy = m.apply(Vec3(f.xy.x(), f.xy.y(), 0)).head<2>();

  const Toolpath a = Planner(*surface, c.cutter, options).plan(c.footprint);
  const Toolpath b = Planner(*moved_surface, moved_cutter, moved_options).plan(moved_footprint);
  ASSERT_EQ(a.positions.size(), b.positions.size());

  const double tilt_tol = options.tilt_tolerance_deg * kDeg;
  const double tip_tol = s * (2 * options.drop_tolerance_mm + 2 * tilt_tol * std::hypot(c.cutter.ro, c.cutter.ri));
  const double axis_tol = 2 * tilt_tol;
  const double contact_tol = tip_tol + s * axis_tol * (c.cutter.ro + 2 * c.cutter.ri);
  const double tie_gap = s * tilt_tol * (2 * c.cutter.ro + c.cutter.ri);
  double worst_tip = 0, worst_axis = 0;
  for (std::size_t k = 0; k < a.positions.size(); ++k) {
    const ToolPosition& pa = a.positions[k];
    const ToolPosition& pb = b.positions[k];
    SCOPED_TRACE("row " + std::to_string(k) + " at footprint (" + std::to_string(pa.footprint.x()) + ", " +
                 std::to_string(pa.footprint.y()) + ")");
    // A tie: a separate contact within the tilt tolerance of P's own limit (the planner's rule, step 5
    // of src/planner/planner.cpp) can fall on either side of it in two runs; the pose is the same, one
    // run says two-contacts and keeps Q, the other limited-at-p. Q must then touch both poses.
    const auto is = [](const ToolPosition& p, ContactStatus st) { return p.status == st; };
    const bool tie = (is(pa, ContactStatus::TwoContacts) && is(pb, ContactStatus::LimitedAtP)) ||
                     (is(pa, ContactStatus::LimitedAtP) && is(pb, ContactStatus::TwoContacts));
    if (!tie) {
      EXPECT_EQ(to_string(pa.status), to_string(pb.status));
    }
    const double tip_error = (m.apply(pa.tip) - pb.tip).norm();
    const double axis_error = (m.linear(pa.axis) / s - pb.axis).norm();
    worst_tip = std::max(worst_tip, tip_error), worst_axis = std::max(worst_axis, axis_error);
    EXPECT_LE(tip_error, tip_tol) << "tip (" << pa.tip.transpose() << ") maps to (" << m.apply(pa.tip).transpose()
                                  << "), planned (" << pb.tip.transpose() << ")";
    EXPECT_LE(axis_error, axis_tol);
    EXPECT_NEAR(pa.tilt_deg, pb.tilt_deg, 2 * options.tilt_tolerance_deg);
    ASSERT_EQ(pa.p1.has_value(), pb.p1.has_value());
    if (!tie) {
      ASSERT_EQ(pa.p2.has_value(), pb.p2.has_value());
    }
    for (const bool second : {false, true}) {
      const double allowed = contact_tol + (second ? tie_gap : 0);
      if (const std::optional<Vec3>& qa = second ? pa.p2 : pa.p1) {
        EXPECT_LE(std::abs(test::signed_distance_to_tool(moved_cutter, pb, m.apply(*qa))), allowed)
            << (second ? "p2" : "p1") << " of the part as given is off the moved run's tool";
      }
      if (const std::optional<Vec3>& qb = second ? pb.p2 : pb.p1) {
        EXPECT_LE(std::abs(test::signed_distance_to_tool(c.cutter, pa, unmoved(m, *qb))), allowed / s)
            << (second ? "p2" : "p1") << " of the moved run is off the given run's tool";
      }
    }
  }
  ::testing::Test::RecordProperty("worst_tip_error_mm", std::to_string(worst_tip));
  ::testing::Test::RecordProperty("worst_axis_error", std::to_string(worst_axis));
}

class Metamorphic : public ::testing::TestWithParam<unsigned> {};

TEST_P(Metamorphic, RotatingThePartAboutZRotatesTheToolpath) {
  expect_toolpath_moves_with_the_part(metamorphic_case(GetParam(), Motion::Rotate));
}

TEST_P(Metamorphic, TranslatingThePartTranslatesTheToolpath) {
  expect_toolpath_moves_with_the_part(metamorphic_case(GetParam(), Motion::Translate));
}

TEST_P(Metamorphic, ScalingThePartAndTheToolScalesTheToolpath) {
  expect_toolpath_moves_with_the_part(metamorphic_case(GetParam(), Motion::Scale));
}

INSTANTIATE_TEST_SUITE_P(Seeds, Metamorphic, ::testing::ValuesIn(test::property_seeds(6)), test::SeedName());

}  // namespace
}  // namespace vcrf
