// Tests of the verifier's motion check (src/verify/motion.*): the planned motion and its movement
// bound, the sub-step rule, and whole toolpaths whose positions are gouge-free but whose motion is not,
// on a patch and on a mesh, against a closed form.
#include "verify/motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/grid_mesh.h"
#include "vcrf/bezier_patch.h"
#include "vcrf/error.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

using verify::PlannedMove;

constexpr double kRo = 6.7, kRi = 6.0;
constexpr double kPi = 3.14159265358979323846;

Cutter torus() { return Cutter{CutterKind::Torus, kRo, kRi}; }
Cutter bullnose() { return Cutter{CutterKind::Bullnose, kRo, kRi}; }

ToolPosition row(const Vec3& tip, const Vec3& axis = Vec3(0, 0, 1), int pass = 0, int index = 0,
                 PositionKind kind = PositionKind::Cut) {
  ToolPosition p;
  p.kind = kind;
  p.pass = pass;
  p.index = index;
  p.tip = tip;
  p.axis = axis.normalized();
  p.footprint = Vec2(tip.x(), tip.y());
  p.drop_z = tip.z();
  p.status = is_link(kind) ? ContactStatus::Link : ContactStatus::SingleContact;
  return p;
}

Toolpath path_of(std::vector<ToolPosition> rows) { return Toolpath{std::move(rows), {}}; }

// ------------------------------------------------------------------------------ the planned motion

TEST(PlannedMotion, TipLinearAxisNlerp) {
  const PlannedMove move(row(Vec3(0, 0, 0), Vec3(0, 0, 1)), row(Vec3(10, 4, -2), Vec3(1, 0, 0)), 0);
  EXPECT_NEAR((move.tip(0.25) - Vec3(2.5, 1, -0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((move.axis(0.5) - Vec3(1, 0, 1).normalized()).norm(), 0, 1e-15);
  // nlerp at s = 0.25: (0.25, 0, 0.75) normalised, not the slerp's 22.5 degrees.
  EXPECT_NEAR((move.axis(0.25) - Vec3(0.25, 0, 0.75).normalized()).norm(), 0, 1e-15);
  // Movement: the tip's distance plus sqrt(Ri^2 + Ro^2) times the angle turned.
  const double r = verify::core_radius(torus());
  EXPECT_NEAR(r, std::hypot(6.0, 6.7), 1e-15);
  EXPECT_NEAR(move.movement(0, 1, r), std::sqrt(120.0) + r * kPi / 2, 1e-12);
  EXPECT_NEAR(move.movement(0, 0.5, r), std::sqrt(120.0) / 2 + r * kPi / 4, 1e-12);
}

TEST(PlannedMotion, OppositeAxesAreRefused) {
  try {
    (void)PlannedMove(row(Vec3(0, 0, 0), Vec3(0, 0, 1), 2, 7), row(Vec3(1, 0, 0), Vec3(0, 0, -1), 2, 8), 12);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rows 12 (pass 2, index 7) and 13"), std::string::npos) << e.what();
  }
}

TEST(PlannedMotion, EveryCoreSetPointMovesAtMostTheBound) {
  // Points of the major circle, followed by the rotation that takes one axis to the other about the
  // tip: no point moves farther than the bound between two poses.
  const PlannedMove move(row(Vec3(0, 0, 0), Vec3(0.3, 0.1, 1)), row(Vec3(3, -1, 0.5), Vec3(-0.4, 0.5, 0.8)), 0);
  const double r = verify::core_radius(torus());
  for (double s : {0.0, 0.3, 0.7})
    for (double t : {0.1, 0.5, 1.0}) {
      const Vec3 a0 = move.axis(s), a1 = move.axis(t);
      const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(a0, a1);
      const Vec3 e1 = a0.unitOrthogonal(), e2 = a0.cross(e1);
      double farthest = 0;
      for (int k = 0; k < 64; ++k) {
        const double phi = 2 * kPi * k / 64;
        const Vec3 offset = kRi * a0 + kRo * (std::cos(phi) * e1 + std::sin(phi) * e2);
        farthest = std::max(farthest, (move.tip(t) + turn * offset - (move.tip(s) + offset)).norm());
      }
      EXPECT_LE(farthest, move.movement(s, t, r) + 1e-12) << s << " " << t;
    }
}

TEST(PlannedMotion, SubStepsMoveTheCutterAtMostTheStep) {
  // 40 mm and a 70 degree turn: the axis turns faster mid-move under nlerp, the uniform steps are split.
  const PlannedMove move(row(Vec3(0, 0, 0), Vec3(0, 0, 1)), row(Vec3(40, 0, 0), Vec3(std::sin(1.22), 0, std::cos(1.22))), 0);
  const double r = verify::core_radius(torus());
  const std::vector<double> s = verify::sub_step_parameters(move, r, 0.1, 20000);
  ASSERT_GE(s.size(), 2u);
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), 1.0);
  for (size_t k = 1; k < s.size(); ++k) {
    EXPECT_LT(s[k - 1], s[k]);
    EXPECT_LE(move.movement(s[k - 1], s[k], r), 0.1 + 1e-12) << k;
  }
  EXPECT_LE(static_cast<double>(s.size()), 1.1 * move.movement(0, 1, r) / 0.1 + 64);  // not wastefully many
  // Bounded: at most max_poses sub-steps, the steps then longer.
  EXPECT_LE(verify::sub_step_parameters(move, r, 0.1, 50).size(), 51u);
  // No movement at all: one step.
  const PlannedMove still(row(Vec3(1, 2, 3)), row(Vec3(1, 2, 3)), 0);
  EXPECT_EQ(verify::sub_step_parameters(still, r, 0.1, 100).size(), 2u);
}

TEST(PlannedMotion, TentPeakBoundsALipschitzFunction) {
  EXPECT_DOUBLE_EQ(verify::tent_peak(0, 0, 0.2), 0.1);
  EXPECT_DOUBLE_EQ(verify::tent_peak(0.05, -0.05, 0.2), 0.1);
  EXPECT_DOUBLE_EQ(verify::tent_peak(0.3, 0, 0.2), 0.3);  // the ends differ by more than the movement
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(verify::tent_peak(-inf, -0.4, 0.2), -0.4);
}

TEST(PlannedMotion, LowestToolPoint) {
  // Vertical: the tip is the lowest point. Horizontal axis: C is at the tip's height, the circle reaches
  // Ro below it and the tube Ri more.
  EXPECT_NEAR(verify::lowest_tool_z(torus(), Vec3(0, 0, 5), Vec3(0, 0, 1)), 5, 1e-12);
  EXPECT_NEAR(verify::lowest_tool_z(bullnose(), Vec3(0, 0, 5), Vec3(1, 0, 0)), 5 - kRo - kRi, 1e-12);
  const Vec3 tilted(std::sin(0.5), 0, std::cos(0.5));
  EXPECT_NEAR(verify::lowest_tool_z(torus(), Vec3(0, 0, 0), tilted), kRi * std::cos(0.5) - kRo * std::sin(0.5) - kRi,
              1e-12);
}

TEST(PlannedMotion, WhichMovesAreChecked) {
  using K = PositionKind;
  EXPECT_TRUE(verify::is_checked_move(row(Vec3::Zero(), Vec3::UnitZ(), 3), row(Vec3::Zero(), Vec3::UnitZ(), 3)));
  EXPECT_FALSE(verify::is_checked_move(row(Vec3::Zero(), Vec3::UnitZ(), 3, 9, K::Lift),
                                       row(Vec3::Zero(), Vec3::UnitZ(), 4, 0, K::Lift)));
  EXPECT_TRUE(verify::is_checked_move(row(Vec3::Zero(), Vec3::UnitZ(), 3, 9, K::Retract),
                                      row(Vec3::Zero(), Vec3::UnitZ(), 4, 0, K::Rapid)));
  EXPECT_TRUE(verify::is_checked_move(row(Vec3::Zero(), Vec3::UnitZ(), 3, 9, K::Cut),
                                      row(Vec3::Zero(), Vec3::UnitZ(), 4, 0, K::Approach)));
}

// ------------------------------------------------------------------------------- a convex dome

// The dome z = h - k (x^2 + y^2). A bull-nose whose axis is the dome's normal at P and whose tip is P
// has its flat bottom in the tangent plane at P; the dome is concave, so it lies below that plane:
// the position touches at P and gouges nowhere. Two such positions at x = -a and x = a (y = 0): at
// s = 1/2 the tip is at (0, 0, h - k a^2) and the axis, the normalised sum of two mirror normals, is
// vertical. Under the flat bottom (rho <= Ro) the depth of a point is its height above the tip (while
// below C), so the deepest point is the dome's top, at depth exactly k a^2.
constexpr double kDomeTop = 10, kDomeK = 0.02, kDomeHalf = 30;

double dome_z(double x, double y) { return kDomeTop - kDomeK * (x * x + y * y); }
Vec3 dome_point(double x) { return Vec3(x, 0, dome_z(x, 0)); }
Vec3 dome_normal(double x) { return Vec3(2 * kDomeK * x, 0, 1).normalized(); }

/// The dome exactly, as a biquadratic patch: z is a sum of a quadratic in x and one in y, each a
/// quadratic Bézier curve whose middle control value is where its end tangents meet.
BezierPatch dome_patch() {
  const double a = kDomeHalf, ends = -kDomeK * a * a, middle = kDomeK * a * a;
  const double c[3] = {ends, middle, ends}, x[3] = {-a, 0, a};
  std::vector<std::vector<Vec3>> net(3, std::vector<Vec3>(3));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) net[i][j] = Vec3(x[i], x[j], kDomeTop + c[i] + c[j]);
  return BezierPatch(std::move(net));
}

/// The dome's grid mesh, 0.25 mm cells: its vertices lie on the dome and it lies below the dome.
TriangleMesh dome_mesh() { return test::grid_mesh(dome_z, -25, 25, -25, 25, 200); }

/// Bull-nose positions on the dome at x = x0, x0 + step, ..., x1 (one pass), tangent at the dome.
Toolpath tangent_positions(double x0, double x1, double step) {
  Toolpath path = path_of({});
  const int n = static_cast<int>(std::lround((x1 - x0) / step));
  for (int k = 0; k <= n; ++k) {
    const double x = x0 + (x1 - x0) * k / n;
    path.positions.push_back(row(dome_point(x), dome_normal(x), 3, 17 + k));
  }
  return path;
}

/// `smooth`: the part is the dome itself (a mesh's edges are the tip's chords, it has no sag under them).
template <class Part>
void expect_the_chord_across_the_top_gouges(const Part& part, bool smooth) {
  const double a = 5;
  const Toolpath coarse = tangent_positions(-a, a, 2 * a);
  VerifyOptions positions_only;
  positions_only.check_motion = false;
  const VerifyReport old = verify_toolpath(coarse, part, bullnose(), positions_only);
  EXPECT_TRUE(old.passed) << format_verify_report(old, positions_only);  // both positions are fine
  EXPECT_LT(old.worst_gouge_mm, 1e-9);
  EXPECT_FALSE(old.motion_checked);
  EXPECT_EQ(old.moves_checked, 0);

  const VerifyOptions options;
  const VerifyReport r = verify_toolpath(coarse, part, bullnose(), options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.gouging, 0);
  EXPECT_TRUE(r.motion_checked);
  EXPECT_EQ(r.moves_checked, 1);
  EXPECT_EQ(r.moves_gouging, 1);
  ASSERT_EQ(r.worst_move, 0);
  const MoveCheck& m = r.moves[0];
  EXPECT_NEAR(m.max_penetration_mm, kDomeK * a * a, 1e-6);  // 0.5 mm, the closed form above
  EXPECT_NEAR(r.worst_motion_gouge_mm, m.max_penetration_mm, 0);
  EXPECT_NEAR(m.s, 0.5, 1e-3);
  EXPECT_NEAR((m.worst_point - Vec3(0, 0, kDomeTop)).norm(), 0, 1e-2);
  EXPECT_EQ(m.from, 0);
  EXPECT_EQ(m.to, 1);
  EXPECT_EQ(m.from_pass, 3);
  EXPECT_EQ(m.from_index, 17);
  EXPECT_EQ(m.to_index, 18);
  EXPECT_LE(m.largest_sub_step_mm, 0.5 * options.sample_spacing_mm + 1e-12);
  const std::string text = format_verify_report(r, options);
  EXPECT_NE(text.find("FAILED"), std::string::npos) << text;
  EXPECT_NE(text.find("motion: 1 moves checked, 1 gouge; worst 0."), std::string::npos) << text;
  EXPECT_NE(text.find("between pass 3 index 17 and index 18 (rows 0 and 1) at s = 0.5"), std::string::npos) << text;

  // The same motion planned finely: the tip's chord between neighbours 0.25 mm apart sags by
  // k (0.125)^2 = 3e-4 mm, within the tolerance.
  const Toolpath fine = tangent_positions(-a, a, 0.25);
  const VerifyReport f = verify_toolpath(fine, part, bullnose(), options);
  EXPECT_TRUE(f.passed) << format_verify_report(f, options);
  EXPECT_EQ(f.moves_checked, 40);
  EXPECT_EQ(f.moves_gouging, 0);
  if (smooth) {
    EXPECT_GT(f.worst_motion_gouge_mm, 0.5 * kDomeK * 0.125 * 0.125);  // the sag is seen
  }
  EXPECT_LT(f.worst_motion_gouge_mm, 1.01 * kDomeK * 0.125 * 0.125);
}

TEST(MotionCheck, ChordAcrossTheTopOfADomePatchGougesThoughBothPositionsTouch) {
  expect_the_chord_across_the_top_gouges(dome_patch(), true);
}

TEST(MotionCheck, ChordAcrossTheTopOfADomeMeshGougesThoughBothPositionsTouch) {
  expect_the_chord_across_the_top_gouges(dome_mesh(), false);
}

// A torus whose axis is tilted by t about y touches the plane z = 0 with its tip at height
// g(t) = Ro sin t + Ri (1 - cos t) (its lowest point is Ro sin t + Ri - Ri cos t below the tip), and at
// tip height z its depth into the half-space below the plane is g(t) - z. Tilting from 45 to 85 degrees
// about a fixed tip x, y: g is concave there (g'' = Ri cos t - Ro sin t < 0 for tan t > Ri / Ro), so the
// straight motion between two touching positions dips into the plane. The expected depth is the largest
// g(t(s)) - z(s) along the nlerp, by a dense scan in s.
double tilting_torus_depth(double t0, double t1) {
  auto g = [](double t) { return kRo * std::sin(t) + kRi * (1 - std::cos(t)); };
  const Vec3 a0(std::sin(t0), 0, std::cos(t0)), a1(std::sin(t1), 0, std::cos(t1));
  double deepest = -1e300;
  for (int k = 0; k <= 100000; ++k) {
    const double s = k / 100000.0;
    const Vec3 a = ((1 - s) * a0 + s * a1).normalized();
    deepest = std::max(deepest, g(std::atan2(a.x(), a.z())) - ((1 - s) * g(t0) + s * g(t1)));
  }
  return deepest;
}

template <class Part>
void expect_tilting_torus_dips(const Part& plane) {
  const double t0 = 45 * kPi / 180, t1 = 85 * kPi / 180;
  auto touching = [](double t) {
    return Vec3(0, 0, kRo * std::sin(t) + kRi * (1 - std::cos(t)));
  };
  const Toolpath path = path_of({row(touching(t0), Vec3(std::sin(t0), 0, std::cos(t0)), 1, 4),
                                 row(touching(t1), Vec3(std::sin(t1), 0, std::cos(t1)), 1, 5)});
  const VerifyReport r = verify_toolpath(path, plane, torus());
  EXPECT_LT(r.worst_gouge_mm, 1e-9);
  EXPECT_GT(r.worst_gouge_mm, -1e-9);
  ASSERT_EQ(r.moves.size(), 1u);
  const double expected = tilting_torus_depth(t0, t1);
  EXPECT_GT(expected, 0.2);
  EXPECT_NEAR(r.moves[0].max_penetration_mm, expected, 1e-6);
  EXPECT_NEAR(r.moves[0].worst_point.z(), 0, 1e-9);
  EXPECT_FALSE(r.passed);
}

TEST(MotionCheck, TorusTiltingOnAPlanePatchDipsIntoIt) {
  auto p = [](double x, double y) { return Vec3(x, y, 0); };
  expect_tilting_torus_dips(BezierPatch({{p(-60, -60), p(-60, 60)}, {p(60, -60), p(60, 60)}}));
}

TEST(MotionCheck, TorusTiltingOnAPlaneMeshDipsIntoIt) {
  expect_tilting_torus_dips(TriangleMesh{{Vec3(-60, -60, 0), Vec3(60, -60, 0), Vec3(60, 60, 0), Vec3(-60, 60, 0)},
                                         {{0, 1, 2}, {0, 2, 3}}});
}

TEST(MotionCheck, LinksAreCheckedAcrossPassesAndLiftsBetweenPassesAreNot) {
  const BezierPatch dome = dome_patch();
  const double clear = kDomeTop + 20;
  const VerifyOptions options;
  // Pass 0 ends at x = -5, retracts, moves rapidly above the part, approaches and plunges at x = 5
  // (pass 1): every link move is clear, so the path passes.
  const Vec3 up(0, 0, 1);
  std::vector<ToolPosition> rows{
      row(dome_point(-5), dome_normal(-5), 0, 0),
      row(dome_point(-5) + 22 * dome_normal(-5), dome_normal(-5), 0, 1, PositionKind::Retract),
      row(dome_point(5) + 22 * dome_normal(5), dome_normal(5), 1, 0, PositionKind::Rapid),
      row(dome_point(5) + 2 * dome_normal(5), dome_normal(5), 1, 1, PositionKind::Approach),
      row(dome_point(5), dome_normal(5), 1, 2),
  };
  const VerifyReport linked = verify_toolpath(path_of(rows), dome, bullnose(), options);
  EXPECT_TRUE(linked.passed) << format_verify_report(linked, options);
  EXPECT_EQ(linked.moves_checked, 4);
  EXPECT_LT(linked.worst_motion_gouge_mm, 1e-9);
  // The rapid skimming the top instead: it goes through the dome, and it is a link, so it is checked.
  rows[1].tip = dome_point(-5) + 0.2 * dome_normal(-5);
  rows[2].tip = dome_point(5) + 0.2 * dome_normal(5);
  const VerifyReport skimming = verify_toolpath(path_of(rows), dome, bullnose(), options);
  EXPECT_FALSE(skimming.passed);
  ASSERT_GE(skimming.worst_move, 0);
  EXPECT_EQ(skimming.moves[skimming.worst_move].from, 1);
  EXPECT_EQ(skimming.moves[skimming.worst_move].to_pass, 1);
  EXPECT_NEAR(skimming.worst_motion_gouge_mm, kDomeK * 25 - 0.2 * dome_normal(5).z(), 1e-6);  // as above
  // Lifts of the paper's scheme: the move from one pass's last lift to the next's first is not planned
  // motion, so it is not checked, even straight through the part.
  std::vector<ToolPosition> lifts{row(dome_point(-5), dome_normal(-5), 0, 0),
                                  row(Vec3(-5, 0, kDomeTop - 3), up, 0, 1, PositionKind::Lift),
                                  row(Vec3(5, 0, kDomeTop - 3), up, 1, 0, PositionKind::Lift),
                                  row(Vec3(5, 0, clear), up, 1, 1, PositionKind::Lift)};
  const VerifyReport paper = verify_toolpath(path_of(lifts), dome, bullnose(), options);
  EXPECT_EQ(paper.moves_checked, 2);  // cut -> lift in pass 0, lift -> lift in pass 1
  for (const MoveCheck& m : paper.moves) EXPECT_NE(m.from, 1);
}

TEST(MotionCheck, NothingToCheckDoesNotPass) {
  const BezierPatch dome = dome_patch();
  for (const bool motion : {true, false}) {
    VerifyOptions options;
    options.check_motion = motion;
    const VerifyReport empty = verify_toolpath(Toolpath{}, dome, torus(), options);
    EXPECT_FALSE(empty.passed);
    EXPECT_TRUE(empty.nothing_to_check);
    EXPECT_NE(format_verify_report(empty, options).find("nothing to check"), std::string::npos);
    const Toolpath links = path_of({row(Vec3(0, 0, 40), Vec3::UnitZ(), 0, 0, PositionKind::Rapid),
                                    row(Vec3(0, 0, 30), Vec3::UnitZ(), 0, 1, PositionKind::Approach)});
    const VerifyReport only_links = verify_toolpath(links, dome_mesh(), torus(), options);
    EXPECT_FALSE(only_links.passed);
    EXPECT_TRUE(only_links.nothing_to_check);
  }
}

TEST(MotionCheck, ProgressCountsPositionsThenMoves) {
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  VerifyOptions options;
  options.progress = [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
  (void)verify_toolpath(tangent_positions(-5, 5, 2.5), dome_patch(), bullnose(), options);  // 5 rows, 4 moves
  ASSERT_FALSE(calls.empty());
  for (const auto& c : calls) EXPECT_EQ(c.second, 9u);
  EXPECT_EQ(calls.back().first, 9u);
  for (size_t k = 1; k < calls.size(); ++k) EXPECT_LE(calls[k - 1].first, calls[k].first);
}

TEST(MotionCheck, ToolHighAboveThePartIsNotMeasured) {
  // A long rapid 20 mm above the dome: thousands of sub-steps, each decided by the early-out.
  const Toolpath path = path_of({row(dome_point(0), Vec3::UnitZ(), 0, 0),
                                 row(dome_point(0) + Vec3(0, 0, 20), Vec3::UnitZ(), 0, 1, PositionKind::Retract),
                                 row(Vec3(-400, 0, kDomeTop + 20), Vec3::UnitZ(), 1, 0, PositionKind::Rapid)});
  const VerifyReport r = verify_toolpath(path, dome_patch(), torus());
  EXPECT_TRUE(r.passed) << format_verify_report(r, VerifyOptions{});
  ASSERT_EQ(r.moves.size(), 2u);
  EXPECT_GT(r.moves[1].poses, 3000);
  // The bound top - lowest at the move's start, the top known to within the sample spacing.
  EXPECT_LT(r.moves[1].max_penetration_mm, -20 + 0.2 + 1e-9);
  EXPECT_GT(r.moves[1].max_penetration_mm, -20 - 1e-9);
}

// Issue 10 item 8, a loop that steps in floating point: the golden-section refinement of a move ran
// `while ((hi - lo) * per_unit > final_movement)`; on a bracket a few spacings of doubles wide (1e9 up)
// whose movement per unit is large, the midpoints round onto the ends and the bracket stops shrinking:
// for ever. It now ends after at most kMaxGoldenSectionSteps, at the best point doubles can hold.
TEST(GoldenSectionMaximum, EndsOnABracketThatDoublesCannotSplit) {
  const double lo = 1e9, hi = 1e9 + 1e-6, peak = lo + 3e-7;  // the spacing of doubles at 1e9 is 1.19e-7
  int calls = 0;
  double best_x = lo, best_f = -std::numeric_limits<double>::infinity();
  verify::golden_section_maximum(lo, hi, /*movement=*/1.0, /*final_movement=*/1e-4, [&](double x) {
    ++calls;
    const double f = -std::abs(x - peak);
    if (f > best_f) best_f = f, best_x = x;
    return f;
  });
  EXPECT_LE(calls, kMaxGoldenSectionSteps + 2);
  EXPECT_LE(std::abs(best_x - peak), 2 * 1.2e-7);  // within two spacings of doubles of the peak
}

}  // namespace
}  // namespace vcrf
