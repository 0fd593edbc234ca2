// Independent gouge verifier: checks a finished toolpath against the surface with its own sampling and
// its own exact point-in-cutter depth, sharing no code with the planner's rays.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "vcrf/bezier_patch.h"
#include "vcrf/cutter.h"
#include "vcrf/geometry.h"
#include "vcrf/part.h"
#include "vcrf/tool_body.h"
#include "vcrf/toolpath.h"
#include "vcrf/triangle_mesh.h"

namespace vcrf {

/// Called with the work done so far and the total: the positions, then (with check_motion) the moves.
using VerifyProgress = std::function<void(std::size_t done, std::size_t total)>;

struct VerifyOptions {
  double tolerance_mm = 1e-3;      ///< a position gouges if penetration > tolerance; contacts must be within it
  double sample_spacing_mm = 0.2;  ///< dense sampling spacing on the surface around each position
  /// Contacts must lie within this of the surface and the tool; negative: tolerance_mm. Plans on a mesh's
  /// smooth model touch the mesh exactly at one contact and within its deviation from the smooth
  /// surface at the other (docs/meshes.md).
  double contact_tolerance_mm = -1;
  VerifyProgress progress;  ///< may be empty
  /// Also check the planned motion between consecutive rows (docs/verifier.md, "Motion"): tip linear,
  /// axis interpolated linearly and renormalised. false: positions only, as before.
  bool check_motion = true;
  /// The tool's body, shank and holder: every row and move is checked against them too, with the
  /// verifier's own samples (docs/cutters.md, "The tool body"); a part point deeper than tolerance_mm
  /// inside one fails the verdict.
  ToolBody body;
  /// The exhaustive search of each position (docs/verifier.md, "Exhaustive search") discards a cell of a
  /// face's parameters only when a proved bound shows that no point in it is deeper than the deepest
  /// found plus this (mm); negative: a tenth of tolerance_mm. PositionCheck::depth_bound_mm is then
  /// within it of the depth found, unless a position's cell budget ran out first.
  double depth_bound_slack_mm = -1;
};

/// A row or a move where the tool's body, shank or holder meets the part.
struct BodyCollisionCheck {
  int from = 0;             ///< index into Toolpath::positions: the row, or the move's first row
  int to = -1;              ///< the move's second row; -1: the row `from` itself
  double s = 0;             ///< where along the move
  int pass = 0, index = 0;  ///< of row `from`
  std::string cylinder;     ///< ToolCylinder::name: "body face", "body", "shank" or "holder"
  Vec3 point{0, 0, 0};      ///< the part point deepest inside it
  double depth_mm = 0;      ///< how deep (distance to the cylinder's nearest wall or end)
};

/// The verdict on one cut position.
struct PositionCheck {
  int position = 0;  ///< index into Toolpath::positions
  int pass = 0;      ///< ToolPosition::pass, copied for the report
  int index = 0;     ///< ToolPosition::index, copied for the report
  /// Deepest point of the surface inside the cutter, after refinement; negative = clearance everywhere
  /// in reach; -infinity when no surface lies within reach of the tool (Ro + Ri from C).
  double max_penetration_mm = -std::numeric_limits<double>::infinity();
  Vec3 worst_point{0, 0, 0};                 ///< surface point of max penetration
  int worst_face = -1;                       ///< index into Part::faces() of worst_point; -1: a mesh, or none
  /// Proved upper bound of the depth at this pose (parts of faces: the exhaustive search's; meshes: the
  /// depth found, their search already being exact on every triangle it cannot rule out).
  double depth_bound_mm = -std::numeric_limits<double>::infinity();
  long long bound_cells = 0;                 ///< cells the exhaustive search bounded
  double p1_surface_mm = 0, p1_tool_mm = 0;  ///< distance of p1 to the surface / to the tool surface (0 if absent)
  double p2_surface_mm = 0, p2_tool_mm = 0;  ///< same for p2
  bool has_p1 = false, has_p2 = false;
  bool gouge = false;        ///< max_penetration_mm > tolerance
  bool contact_off = false;  ///< some given contact is farther than tolerance from the surface or the tool
  /// No gouge found, but the exhaustive search's bound is above the tolerance (its cell budget ran out):
  /// neither proved clear nor found gouging; fails the verdict.
  bool undecided = false;
};

/// The verdict on one move: the planned motion between two consecutive rows (tip linear, axis nlerp,
/// s in [0, 1] from row `from` to row `to` = from + 1), checked at sub-steps and refined in s.
struct MoveCheck {
  int from = 0, to = 0;            ///< indices into Toolpath::positions (file order)
  int from_pass = 0, from_index = 0;
  int to_pass = 0, to_index = 0;
  /// Deepest point of the surface inside the moving cutter over s in [0, 1] (ends included); negative =
  /// clearance; -infinity when no surface is ever within reach.
  double max_penetration_mm = -std::numeric_limits<double>::infinity();
  double s = 0;                    ///< where along the move the deepest pose is
  Vec3 worst_point{0, 0, 0};       ///< surface point of max penetration
  int worst_face = -1;             ///< index into Part::faces() of worst_point; -1: a mesh, or none
  int poses = 0;                   ///< poses measured (sub-steps and refinement)
  double largest_sub_step_mm = 0;  ///< bound of how far any cutter point moves between sub-steps
  bool gouge = false;              ///< max_penetration_mm > tolerance
};

struct VerifyReport {
  int positions = 0;      ///< all positions, lifts included
  int cut_positions = 0;  ///< positions of kind Cut (lifts are skipped)
  int checked = 0;        ///< cut positions with some surface within reach of the tool
  int with_p1 = 0, with_p2 = 0;
  int gouging = 0, contacts_off = 0;
  double worst_gouge_mm = -std::numeric_limits<double>::infinity();
  int worst_gouge_position = -1;  ///< index into Toolpath::positions, -1 if nothing was checked
  Vec3 worst_gouge_point{0, 0, 0};
  int worst_gouge_face = -1;  ///< index into Part::faces() (face_labels) of the worst gouge point; -1: none or a mesh
  double worst_contact_error_mm = 0;  ///< largest distance of a given contact to the surface or the tool
  /// The exhaustive search (parts of faces): the largest of depth_bound_mm - max_penetration_mm over the
  /// positions (how far the proof leaves a position's true depth above the one reported), the cells it
  /// bounded, and the positions whose bound is above the tolerance while their depth found is not
  /// (undecided: the budget ran out; never counted as passed).
  double worst_bound_gap_mm = 0;
  long long bound_cells = 0;
  int undecided = 0;
  bool second_order_bound = false;  ///< every face gave second-derivative bounds: the exhaustive search ran (else not proved)
  int worst_contact_position = -1;
  int grid_u = 0, grid_v = 0;  ///< the first face's sample grid: grid_u x grid_v parameter samples
  int faces = 0;               ///< faces of the part (0: a mesh)
  long long samples = 0;       ///< samples over all faces (trimmed faces: inside the trim and along it)
  std::vector<std::string> face_labels;  ///< PartFace::label of each face, for naming where a gouge is
  /// No gouge, no undecided position, no contact off and no body collision (positions and, if checked, motion), and some cut
  /// position checked.
  bool passed = true;
  /// The toolpath has no cut row at all (empty, or only lifts and links): nothing to check, not passed.
  bool nothing_to_check = false;
  std::vector<PositionCheck> checks;  ///< one per cut position, in toolpath order

  // Motion (VerifyOptions::check_motion): the moves between consecutive rows of one pass, and every move
  // to or from a link row.
  bool motion_checked = false;
  int moves_checked = 0, moves_gouging = 0;
  long long motion_poses = 0;                ///< poses measured over all moves
  double largest_sub_step_mm = 0;            ///< the largest sub-step bound over all moves
  double worst_motion_gouge_mm = -std::numeric_limits<double>::infinity();
  int worst_move = -1;                       ///< index into `moves`, -1 if no move had surface in reach
  std::vector<MoveCheck> moves;              ///< one per move checked, in toolpath order

  // The tool's body (VerifyOptions::body): rows and moves where it meets the part, in toolpath order,
  // each at its deepest point.
  std::vector<BodyCollisionCheck> body_collisions;
};

/// Checks every cut position of `path` against the part: the deepest surface point inside the cutter
/// and how far the given contacts p1, p2 lie from the surface and from the tool; with
/// options.check_motion, also every move (see MoveCheck) with the same depth measure at sub-steps along
/// it, refined in s. A part of faces: every face sampled on its own grid at options.sample_spacing_mm
/// (guaranteed through Face::speed_bound; samples outside a face's trim dropped, samples along the trim
/// added), all faces' samples around the tool measured, the deepest refined by a local search in their
/// face's parameters that stays inside the trim (docs/verifier.md, "Parts of faces"); contacts measured to
/// the nearest point of any face inside its trim. A mesh part: the mesh overload below.
/// @throw InputError for an invalid cutter or options, or a position whose axis is not unit or whose
/// values are not finite.
[[nodiscard]] VerifyReport verify_toolpath(const Toolpath& path, const Part& part, const Cutter& cutter,
                                           const VerifyOptions& options = {});

/// verify_toolpath on a part of this one patch (kept for the callers that hold a patch).
[[nodiscard]] VerifyReport verify_toolpath(const Toolpath& path, const BezierPatch& patch, const Cutter& cutter,
                                           const VerifyOptions& options = {});

/// The same checks against a triangle mesh, exactly on its triangles: the triangles within reach of
/// the tool (Ro + Ri from C) are sampled at options.sample_spacing_mm on a barycentric grid and their
/// deepest samples refined by a local search on the triangle, edges and corners included (triangles
/// that provably cannot hold a deeper point are skipped); p1 and p2 are measured to the mesh by the
/// exact point-triangle distance. Same report and semantics; its grid_u is the number of triangles
/// and grid_v is 0 (there is no parameter grid).
/// @throw InputError as above, and for a mesh without triangles, with a non-finite vertex or with a
/// vertex index out of range.
[[nodiscard]] VerifyReport verify_toolpath(const Toolpath& path, const TriangleMesh& mesh, const Cutter& cutter,
                                           const VerifyOptions& options = {});

/// One screen of text: the verdict, the counts, the worst gouge and the worst contact with their
/// pass/index, the motion's counts and worst move, and the first few failing positions and moves.
[[nodiscard]] std::string format_verify_report(const VerifyReport& report, const VerifyOptions& options);

}  // namespace vcrf
