// Property tests over random parts, cutters, footprints and raster angles (issue 10, item 5): every
// position and every planned move passes the independent verifier, the contacts lie on the part and on
// the tool (closed forms), and the output is the same bits on 1 and N threads and on a rerun. Each case
// comes from one seed (tests/support/random_cases.h); every failure names it, and
// VCRF_PROPERTY_SEED / VCRF_PROPERTY_CASES run other seeds by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "support/random_cases.h"
#include "support/tool_distance.h"
#include "support/toolpath_checks.h"
#include "vcrf/error.h"
#include "vcrf/motion.h"
#include "vcrf/planner.h"
#include "vcrf/planner_surface.h"
#include "vcrf/simulate.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

/// Slopes up to 0.8 in x and in y (up to 48 degrees along the diagonal): the tool tilts up to 60.
constexpr double kMaxSlope = 0.8;
/// The verifier's tolerance (its default, `vcrf verify`'s): a position or move deeper than this gouges.
constexpr double kVerifyTolerance = 1e-3;
/// How far a planned contact may lie off the tool, mm. The planner places the tool by the closed-form
/// touch height of P and turns it by the closed-form turn of Q, so both lie on the tool to rounding
/// (coordinates up to ~300 mm, ~1e-13 each, through a few square roots), except for a tie (below).
constexpr double kOnTool = 1e-7;

/// How far outside the tool a second contact may lie: a separate contact within the tilt tolerance of
/// P's own limit is a tie, counted as two contacts while the tool turns to the (smaller) limit
/// (src/planner/planner.cpp, step 5). A point r from the pivot axis moves r per radian of turn, and
/// every reachable point lies within 2 Ro + Ri of it; so Q may be that much times the tolerance off.
double tie_gap_mm(const Cutter& c) { return PlanOptions{}.tilt_tolerance_deg * std::numbers::pi / 180 * (2 * c.ro + c.ri); }
/// How far a contact may lie off the part vertically, mm: contacts are points the planner evaluated on
/// the part's faces, so the closed-form height at their x, y agrees to rounding.
constexpr double kOnPart = 1e-8;

struct PropertyCase {
  unsigned seed = 0;
  test::RandomPart part;
  Cutter cutter;
  FootprintSpec footprint;
  double raster_angle_deg = 90;
  std::vector<Vec2> boundary;  ///< the motion's boundary polygon
  std::string description;
};

PropertyCase property_case(unsigned seed) {
  std::mt19937 rng(seed);
  PropertyCase c;
  c.seed = seed;
  c.part = test::random_part(rng, kMaxSlope);
  c.cutter = test::random_cutter(rng);
  c.footprint = test::random_footprint(rng, c.part);
  c.raster_angle_deg = test::uniform(rng, 0, 180);
  // A convex quadrilateral about a random centre, its corners 0.2 to 0.4 of the square away.
  const Vec2 centre(c.part.x0 + c.part.size * test::uniform(rng, 0.3, 0.7), c.part.y0 + c.part.size * test::uniform(rng, 0.3, 0.7));
  const double turn = test::uniform(rng, 0, std::numbers::pi / 2);
  for (int k = 0; k < 4; ++k) {
    const double a = turn + k * std::numbers::pi / 2, r = c.part.size * test::uniform(rng, 0.2, 0.4);
    c.boundary.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  std::ostringstream s;
  s << test::rerun_hint(seed) << ": " << c.part.description << "; " << test::describe(c.cutter) << "; "
    << test::describe(c.footprint) << "; raster " << c.raster_angle_deg << " deg";
  c.description = s.str();
  return c;
}

/// Contacts on the part (the closed-form height of the random part at their x, y) and on the tool
/// (the closed-form distance to the cutter's surface); every number finite, the axis of unit length.
void expect_rows_sound(const Toolpath& path, const PropertyCase& c) {
  const double max_tilt = PlanOptions{}.max_tilt_deg;
  for (std::size_t k = 0; k < path.positions.size(); ++k) {
    const ToolPosition& r = path.positions[k];
    SCOPED_TRACE("row " + std::to_string(k) + " (pass " + std::to_string(r.pass) + ", index " + std::to_string(r.index) + ")");
    ASSERT_TRUE(test::finite(r));
    EXPECT_NEAR(r.axis.norm(), 1, 1e-12);
    if (r.kind != PositionKind::Cut) continue;
    EXPECT_LE(std::abs(r.tilt_deg), max_tilt + 1e-9);
    if (r.status == ContactStatus::TwoContacts) {
      EXPECT_TRUE(r.p2.has_value());
    } else if (r.status != ContactStatus::BodyCollision) {  // a body collision keeps the cutting edge's pose
      EXPECT_FALSE(r.p2.has_value()) << to_string(r.status);
    }
    EXPECT_EQ(r.p1.has_value(), r.status != ContactStatus::NoSurface) << to_string(r.status);
    if (r.status == ContactStatus::FlatContact) {
      EXPECT_EQ(c.cutter.kind, CutterKind::Bullnose);
    }
    for (const bool second : {false, true}) {
      const std::optional<Vec3>& contact = second ? r.p2 : r.p1;
      if (!contact) continue;
      const double off = test::signed_distance_to_tool(c.cutter, r, *contact);
      EXPECT_GE(off, -kOnTool) << "contact (" << contact->transpose() << ") inside the tool";
      EXPECT_LE(off, second ? kOnTool + tie_gap_mm(c.cutter) : kOnTool)
          << "contact (" << contact->transpose() << ") off the tool, status " << to_string(r.status) << ", tilt " << r.tilt_deg;
      ASSERT_TRUE(c.part.over(contact->head<2>(), 1e-9)) << "contact (" << contact->transpose() << ") off the part's square";
      EXPECT_LE(std::abs(contact->z() - c.part.height(contact->head<2>())), kOnPart * (1 + std::abs(contact->z())))
          << "contact (" << contact->transpose() << ") off the part";
    }
  }
}

std::unique_ptr<PartSurface> surface_of(const PropertyCase& c) {
  return planner_surface(c.part.part, test::sample_spacing_for(c.cutter));
}

class PlanProperty : public ::testing::TestWithParam<unsigned> {};

TEST_P(PlanProperty, EveryPositionPassesTheVerifierWithContactsOnPartAndTool) {
  const PropertyCase c = property_case(GetParam());
  SCOPED_TRACE(c.description);
  const auto surface = surface_of(c);
  const Planner planner(*surface, c.cutter);
  const Toolpath path = planner.plan(make_footprint(c.footprint));
  expect_rows_sound(path, c);
  VerifyOptions vo;
  vo.tolerance_mm = kVerifyTolerance;
  vo.check_motion = false;  // the paper's footprint: the chords between its positions are not planned motion
  const VerifyReport report = verify_toolpath(path, c.part.part, c.cutter, vo);
  test::expect_verified(report, path, vo);
}

TEST_P(PlanProperty, OneAndThreeThreadsAndARerunGiveTheSameBits) {
  const PropertyCase c = property_case(GetParam());
  SCOPED_TRACE(c.description);
  const std::vector<FootprintPoint> footprint = make_footprint(c.footprint);
  const auto surface = surface_of(c);
  const Toolpath one = Planner(*surface, c.cutter).plan(footprint, {1, {}});
  test::expect_same_bits(one, Planner(*surface, c.cutter).plan(footprint, {3, {}}), "3 threads");
  test::expect_same_bits(one, Planner(*surface_of(c), c.cutter).plan(footprint, {1, {}}), "a rerun from a new surface");
}

TEST_P(PlanProperty, EveryMoveOfThePlannedMotionPassesTheVerifierAndTheSimulation) {
  const PropertyCase c = property_case(GetParam());
  SCOPED_TRACE(c.description);
  const auto surface = surface_of(c);
  const Planner planner(*surface, c.cutter);
  MotionOptions mo;
  mo.raster_angle_deg = c.raster_angle_deg;
  mo.side_step_mm = c.part.size / 5;
  mo.forward_step_mm = c.part.size / 12;
  mo.boundary = c.boundary;  // a random quadrilateral over part of the square: test time, and the option
  mo.chord_tolerance_mm = kVerifyTolerance;
  Toolpath path;
  try {
    path = plan_motion(planner, *surface, c.cutter, mo, {2, {}});
  } catch (const InputError& e) {
    // A tool too wide for the part leaves no segment; that is a refusal with its reason, not a fault.
    GTEST_SKIP() << "no motion: " << e.what();
  }
  expect_rows_sound(path, c);
  test::expect_same_bits(path, plan_motion(planner, *surface, c.cutter, mo, {1, {}}), "motion on 1 thread");
  VerifyOptions vo;
  vo.tolerance_mm = kVerifyTolerance;
  vo.sample_spacing_mm = std::min(0.4, c.part.size / 100);  // test time: each move is measured at many poses
  const VerifyReport report = verify_toolpath(path, c.part.part, c.cutter, vo);
  EXPECT_TRUE(report.motion_checked);
  test::expect_verified(report, path, vo);

  SimulateOptions so;
  so.grid_mm = c.part.size / 60;
  const SimulationReport sim = simulate_machining(path, c.part.part, c.cutter, so);
  EXPECT_LE(sim.gouge.mm, kVerifyTolerance) << format_simulation_report(sim, so);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PlanProperty, ::testing::ValuesIn(test::property_seeds(8)), test::SeedName());

}  // namespace
}  // namespace vcrf
