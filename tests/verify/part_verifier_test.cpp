// The verifier on parts of several faces and on trimmed faces: a Bézier patch cut into four sub-patches
// is the same surface, so it must give the same verdicts and depths as the patch; a gouge is named by
// the face it is on; a trimmed hole is not part of the surface (closed forms on a trimmed plane).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/nurbs_shapes.h"
#include "support/part_shapes.h"
#include "vcrf/footprint.h"
#include "vcrf/nurbs_patch.h"
#include "vcrf/patch_surface.h"
#include "vcrf/planner.h"
#include "vcrf/verifier.h"

namespace vcrf {
namespace {

constexpr double kSplitU = 0.47, kSplitV = 0.53;  // uneven, so that no pass runs along a seam

const Cutter kTorus{CutterKind::Torus, 6.7, 6.0};

/// Three passes about the seam x = 150 kSplitU = 70.5 (the tool reaches 12.7 mm), running across the
/// seam y = 150 kSplitV = 79.5.
Toolpath planned_on_convex() {
  const PatchSurface surface(paper_surface("convex"), 1.0);
  const Planner planner(surface, kTorus);
  FootprintSpec spec;
  spec.across_start = 62, spec.across_end = 82, spec.side_step = 10;
  spec.along_start = 60, spec.along_end = 100, spec.forward_step = 3;
  return planner.plan(make_footprint(spec));
}

Part single_part(const BezierPatch& patch) {
  return Part::of_faces("single", {PartFace{std::make_shared<BezierPatch>(patch), {}, "patch"}});
}

VerifyOptions positions_and_motion() {
  VerifyOptions vo;
  vo.tolerance_mm = 1e-3;
  vo.sample_spacing_mm = 0.4;  // test time; the grids are still each face's own
  return vo;
}

void expect_same_reports(const VerifyReport& one, const VerifyReport& four) {
  EXPECT_EQ(four.faces, 4);
  EXPECT_EQ(one.passed, four.passed);
  EXPECT_EQ(one.checked, four.checked);
  EXPECT_EQ(one.gouging, four.gouging);
  EXPECT_EQ(one.contacts_off, four.contacts_off);
  EXPECT_NEAR(one.worst_gouge_mm, four.worst_gouge_mm, 1e-6);
  EXPECT_NEAR(one.worst_contact_error_mm, four.worst_contact_error_mm, 1e-6);
  ASSERT_EQ(one.checks.size(), four.checks.size());
  for (std::size_t k = 0; k < one.checks.size(); ++k) {
    EXPECT_NEAR(one.checks[k].max_penetration_mm, four.checks[k].max_penetration_mm, 1e-6) << "position " << k;
    EXPECT_NEAR(one.checks[k].p1_surface_mm, four.checks[k].p1_surface_mm, 1e-6) << "position " << k;
    EXPECT_NEAR(one.checks[k].p2_surface_mm, four.checks[k].p2_surface_mm, 1e-6) << "position " << k;
  }
  EXPECT_EQ(one.moves_checked, four.moves_checked);
  EXPECT_EQ(one.moves_gouging, four.moves_gouging);
  EXPECT_NEAR(one.worst_motion_gouge_mm, four.worst_motion_gouge_mm, 1e-6);
}

TEST(PartVerifier, APatchSplitInFourVerifiesLikeThePatch) {
  const BezierPatch patch = paper_surface("convex");
  const Toolpath path = planned_on_convex();
  const VerifyOptions vo = positions_and_motion();
  const VerifyReport one = verify_toolpath(path, single_part(patch), kTorus, vo);
  const VerifyReport four = verify_toolpath(path, test::part_of_patches(test::split_bezier(patch, kSplitU, kSplitV)),
                                            kTorus, vo);
  // The positions are gouge-free; the motion between them may cut its chord into this convex part
  // (the planner's forward step is not refined here): the point is that both parts say the same.
  EXPECT_EQ(one.gouging, 0) << format_verify_report(one, vo);
  EXPECT_GT(one.with_p1, 40);
  expect_same_reports(one, four);
  // The Part overload on one patch is the BezierPatch overload.
  const VerifyReport direct = verify_toolpath(path, patch, kTorus, vo);
  EXPECT_EQ(direct.grid_u, one.grid_u);
  EXPECT_EQ(direct.worst_gouge_mm, one.worst_gouge_mm);
}

TEST(PartVerifier, AGougePlantedOnTheSecondSubPatchIsFoundAndNamed) {
  const BezierPatch patch = paper_surface("convex");
  Toolpath path = planned_on_convex();
  // Sink one position whose contact lies well inside sub-patch 2, [0, kSplitU] x [kSplitV, 1]
  // (split_bezier's order), x < 70.5, y > 79.5.
  int sunk = -1;
  for (int k = 0; k < static_cast<int>(path.positions.size()) && sunk < 0; ++k) {
    const ToolPosition& p = path.positions[k];
    if (p.kind == PositionKind::Cut && p.p1 && p.p1->x() < 150 * kSplitU - 3 && p.p1->y() > 150 * kSplitV + 8) sunk = k;
  }
  ASSERT_GE(sunk, 0);
  path.positions[sunk].tip.z() -= 0.05;
  const VerifyOptions vo = positions_and_motion();
  const VerifyReport one = verify_toolpath(path, single_part(patch), kTorus, vo);
  const VerifyReport four = verify_toolpath(path, test::part_of_patches(test::split_bezier(patch, kSplitU, kSplitV)),
                                            kTorus, vo);
  EXPECT_FALSE(four.passed);
  EXPECT_EQ(four.gouging, 1);
  EXPECT_EQ(four.worst_gouge_position, sunk);
  EXPECT_GT(four.worst_gouge_mm, 0.03);
  EXPECT_EQ(four.worst_gouge_face, 1);
  EXPECT_NE(format_verify_report(four, vo).find("on sub-patch 2"), std::string::npos) << format_verify_report(four, vo);
  expect_same_reports(one, four);
}

TEST(PartVerifier, APartOfBezierAndNurbsPiecesVerifiesLikeThePatch) {
  // The four pieces as faces of two kinds: pieces 2 and 4 written as B-splines, piece 4 with a knot
  // inserted in each direction (the same surface, another net).
  const BezierPatch patch = paper_surface("convex");
  const std::vector<BezierPatch> pieces = test::split_bezier(patch, kSplitU, kSplitV);
  std::vector<PartFace> faces;
  faces.push_back(PartFace{std::make_shared<BezierPatch>(pieces[0]), {}, "piece 1"});
  faces.push_back(PartFace{std::make_shared<NurbsPatch>(test::bezier_as_bspline(pieces[1])), {}, "piece 2"});
  faces.push_back(PartFace{std::make_shared<BezierPatch>(pieces[2]), {}, "piece 3"});
  const NurbsData refined = test::insert_knot_v(test::insert_knot_u(test::bezier_as_bspline(pieces[3]), 0.3), 0.6);
  faces.push_back(PartFace{std::make_shared<NurbsPatch>(refined), {}, "piece 4"});
  const Part mixed = Part::of_faces("mixed", std::move(faces));
  const Toolpath path = planned_on_convex();
  const VerifyOptions vo = positions_and_motion();
  expect_same_reports(verify_toolpath(path, single_part(patch), kTorus, vo), verify_toolpath(path, mixed, kTorus, vo));
}

TEST(PartVerifier, AFlatBottomSunkIntoAnExactNurbsCylinderByItsClosedForm) {
  // The half cylinder x^2 + z^2 = 20^2, z >= 0, 0 <= y <= 40, and a vertical bull-nose whose flat
  // bottom (radius 1 about x = 0) lies 0.3 below the crest z = 20: the crest (0, y, 20) is the deepest
  // point, 0.3 inside (D = Ri - 0.3 under the disk), and nothing else is deeper.
  const Part cylinder =
      Part::of_faces("cylinder", {PartFace{std::make_shared<NurbsPatch>(test::half_cylinder(20, 40)), {}, "cylinder"}});
  const Cutter bullnose{CutterKind::Bullnose, 1.0, 1.0};
  ToolPosition pos;
  pos.kind = PositionKind::Cut, pos.axis = Vec3(0, 0, 1), pos.tip = Vec3(0, 20, 19.7);
  pos.p1 = Vec3(20 * std::sin(0.4), 13, 20 * std::cos(0.4));  // on the cylinder
  Toolpath path;
  path.positions = {pos};
  const VerifyReport r = verify_toolpath(path, cylinder, bullnose);
  EXPECT_NEAR(r.checks[0].max_penetration_mm, 0.3, 1e-9);
  EXPECT_NEAR(r.checks[0].worst_point.z(), 20, 1e-9);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 0, 1e-9);
}

// ------------------------------------------------------------------------------- a trimmed plane

/// z = 0 over [0, 40]^2: x = 40 u, y = 40 v.
BezierPatch plane40() { return BezierPatch({{Vec3(0, 0, 0), Vec3(0, 40, 0)}, {Vec3(40, 0, 0), Vec3(40, 40, 0)}}); }

/// The plane with the square hole x, y in [16, 24] (u, v in [0.4, 0.6]); the outer loop lies beyond
/// the parameter rectangle so that the whole rectangle is inside it.
Part plane_with_square_hole() {
  return test::trimmed_part(plane40(), {{Vec2(-0.1, -0.1), Vec2(1.1, -0.1), Vec2(1.1, 1.1), Vec2(-0.1, 1.1)},
                                        {Vec2(0.4, 0.4), Vec2(0.6, 0.4), Vec2(0.6, 0.6), Vec2(0.4, 0.6)}});
}

const Cutter kSmallBullnose{CutterKind::Bullnose, 1.0, 1.0};  // reaches 2 mm from its axis

ToolPosition vertical_cut_at(const Vec3& tip) {
  ToolPosition p;
  p.kind = PositionKind::Cut;
  p.tip = tip;
  p.axis = Vec3(0, 0, 1);
  p.footprint = Vec2(tip.x(), tip.y());
  p.drop_z = tip.z();
  return p;
}

Toolpath path_of(std::vector<ToolPosition> positions) {
  Toolpath path;
  path.positions = std::move(positions);
  return path;
}

TEST(PartVerifier, AToolDippingIntoATrimmedHoleIsNoGouge) {
  // Tip 0.5 mm below the plane at the hole's centre: the tool reaches 2 mm, the rim is 4 mm away.
  const Toolpath path = path_of({vertical_cut_at(Vec3(20, 20, -0.5))});
  const VerifyReport untrimmed = verify_toolpath(path, plane40(), kSmallBullnose);
  EXPECT_TRUE(untrimmed.checks[0].gouge);
  EXPECT_NEAR(untrimmed.checks[0].max_penetration_mm, 0.5, 1e-9);  // the flat bottom 0.5 below the plane
  const VerifyReport trimmed = verify_toolpath(path, plane_with_square_hole(), kSmallBullnose);
  EXPECT_FALSE(trimmed.checks[0].gouge);
  EXPECT_EQ(trimmed.checks[0].max_penetration_mm, -std::numeric_limits<double>::infinity()) << "no surface in reach";
  EXPECT_EQ(trimmed.gouging, 0);
}

TEST(PartVerifier, OverTheRimTheDeepestPointIsOnTheTrim) {
  // Tip at (17.5, 20, -0.5), C = tip + Ri z: the plane is there only for x <= 16, whose nearest point to
  // the disk of radius 1 about C is the rim point (16, 20, 0): rho = 1.5, h = -0.5, D = sqrt(0.5).
  const Toolpath path = path_of({vertical_cut_at(Vec3(17.5, 20, -0.5))});
  const VerifyReport r = verify_toolpath(path, plane_with_square_hole(), kSmallBullnose);
  EXPECT_NEAR(r.checks[0].max_penetration_mm, 1 - std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(r.checks[0].worst_point.x(), 16, 1e-5);
  EXPECT_NEAR(r.checks[0].worst_point.y(), 20, 1e-3);
  const VerifyReport untrimmed = verify_toolpath(path, plane40(), kSmallBullnose);
  EXPECT_NEAR(untrimmed.checks[0].max_penetration_mm, 0.5, 1e-9);
}

TEST(PartVerifier, AContactInTheHoleIsMeasuredToTheRim) {
  ToolPosition pos = vertical_cut_at(Vec3(20, 20, 3));  // clear of everything
  pos.p1 = Vec3(19, 20, 0);                            // in the hole: the nearest face point is (16, 20, 0)
  const VerifyReport r = verify_toolpath(path_of({pos}), plane_with_square_hole(), kSmallBullnose);
  EXPECT_NEAR(r.checks[0].p1_surface_mm, 3, 1e-9);
  EXPECT_TRUE(r.checks[0].contact_off);
  const VerifyReport untrimmed = verify_toolpath(path_of({pos}), plane40(), kSmallBullnose);
  EXPECT_NEAR(untrimmed.checks[0].p1_surface_mm, 0, 1e-9);
}

TEST(PartVerifier, AMoveAcrossTheHoleGougesOnlyAtTheRims) {
  // From the hole's centre to outside it, 0.5 mm below the plane: the motion gouges once the tool
  // reaches the rim, never while it is wholly over the hole.
  ToolPosition a = vertical_cut_at(Vec3(20, 20, -0.5)), b = vertical_cut_at(Vec3(20, 20, -0.5));
  b.tip.x() = 13, b.index = 1;
  const VerifyReport r = verify_toolpath(path_of({a, b}), plane_with_square_hole(), kSmallBullnose);
  ASSERT_EQ(r.moves_checked, 1);
  EXPECT_TRUE(r.moves[0].gouge);
  EXPECT_LE(r.moves[0].worst_point.x(), 16 + 1e-6) << "the gouge is on the face, not in the hole";
  EXPECT_NEAR(r.moves[0].max_penetration_mm, 0.5, 1e-6);  // the flat bottom over the plane at x <= 16
}

TEST(PartVerifier, AMeshPartIsVerifiedOnItsTriangles) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(40, 40, 0), Vec3(0, 40, 0)};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Toolpath path = path_of({vertical_cut_at(Vec3(20, 20, -0.25))});
  const VerifyReport r = verify_toolpath(path, Part::of_mesh("m", mesh), kSmallBullnose);
  EXPECT_EQ(r.faces, 0);
  EXPECT_EQ(r.grid_u, 2) << "the mesh verifier's report: its triangles";
  EXPECT_NEAR(r.checks[0].max_penetration_mm, 0.25, 1e-9);
}

}  // namespace
}  // namespace vcrf
