// A toolpath: the tool positions the planner produced, how each was reached, and the moves between
// them. Motion as data (docs/motion.md): cutting segments are runs of consecutive cut rows; links
// (retract, rapid, approach) join them; the paper's own scheme has lift rows instead.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vcrf/cutter.h"
#include "vcrf/geometry.h"

namespace vcrf {

/// What a row is, and so how the tool moves to it from the row before (docs/motion.md).
enum class PositionKind {
  /// A position on the part. From the cut row before it (same segment) the tool cuts at feed; the first
  /// cut of a segment is reached from the approach row before it by a feed move along its own axis.
  Cut,
  /// The paper's lift positions before and after each pass (`--positions-only`): the tool vertical, the
  /// lift clearance above its drop.
  Lift,
  /// Link: the tool backed off along the axis of the cut before it until the whole tool is clear.
  Retract,
  /// Link: a rapid move at the clearance height, to the point above the next segment's first cut on
  /// that cut's axis (the rotaries turn during it).
  Rapid,
  /// Link: down along the next cut's axis, rapid, to the approach distance above it.
  Approach,
};

/// True for the three link kinds (retract, rapid, approach).
[[nodiscard]] constexpr bool is_link(PositionKind kind) {
  return kind == PositionKind::Retract || kind == PositionKind::Rapid || kind == PositionKind::Approach;
}

[[nodiscard]] std::string_view to_string(PositionKind kind);
/// @throw InputError for an unknown name.
[[nodiscard]] PositionKind position_kind_from_string(std::string_view name);

/// How a cut position's orientation was settled.
enum class ContactStatus {
  /// Tilted about the pseudo-insert axis until a separate second point Q touched.
  TwoContacts,
  /// One contact: turning further would cut in at P before any separate contact is reached (the
  /// insert's cross curvature stops exceeding the surface's, or a bull-nose's flat bottom reaches P),
  /// so the tool is tilted to that limit. A convex solid on a convex region ends here.
  LimitedAtP,
  /// One contact and no tilt: neither a separate contact nor a limit at P within the maximum tilt.
  SingleContact,
  /// First contact on the flat bottom of a bull-nose: it has no pseudo-insert to turn about.
  FlatContact,
  /// The tool's shadow holds no surface.
  NoSurface,
  /// A lift position (not cut).
  Lift,
  /// One contact P: the tilt was turned back towards 0 about the pseudo-insert axis (any tilt between 0
  /// and the first-contact tilt is gouge-free) so that the axis turns smoothly; a second contact, if
  /// there was one, is given up.
  Blended,
  /// A link row (retract, rapid, approach): not on the part.
  Link,
  /// Not cut: at the pose the tool's body, shank or holder (vcrf/tool_body.h) would meet the part. The
  /// row keeps the pose found for the cutting edge, to show where.
  BodyCollision,
  /// Not cut: the planner's final interference check (docs/method.md, "Final interference check") found
  /// the part inside the cutting edge at the chosen pose and no correction (re-drop, lower tilt) cleared
  /// it. The row keeps the pose, to show where.
  Interference,
};

/// True for the statuses of cut rows that must never be cut (posts refuse them, the motion skips them).
[[nodiscard]] constexpr bool refused_for_cutting(ContactStatus status) {
  return status == ContactStatus::BodyCollision || status == ContactStatus::Interference;
}

[[nodiscard]] std::string_view to_string(ContactStatus status);

struct ToolPosition {
  int pass = 0;
  int index = 0;
  PositionKind kind = PositionKind::Cut;
  Vec2 footprint{0, 0};
  Vec3 tip{0, 0, 0};        ///< on the axis at the level of the lowest cutting points (tool frame)
  Vec3 axis{0, 0, 1};       ///< unit, from the tip towards the spindle
  double drop_z = 0;        ///< tip z after the vertical drop, before tilting
  double tilt_deg = 0;      ///< signed tilt beta (see docs/method.md for the sign)
  std::optional<Vec3> p1;   ///< first contact, on the surface
  std::optional<Vec3> p2;   ///< second contact, on the surface
  /// Which face of a part of several faces each contact lies on (-1: a part of one face, or not known).
  int p1_face = -1, p2_face = -1;
  ContactStatus status = ContactStatus::SingleContact;
};

/// Where a toolpath came from: what it was planned for, so that a later command can refuse a toolpath
/// used with another cutter (JSON toolpaths carry it; CSV has fixed columns and does not).
struct ToolpathProvenance {
  std::optional<Cutter> cutter;                 ///< the cutter model and radii planned for
  std::string surface;                          ///< the part, as named on the command line
  std::string units = "mm";                     ///< lengths; angles are degrees
  std::map<std::string, std::string> options;   ///< the planner's and the motion's options, by name
};

struct Toolpath {
  std::vector<ToolPosition> positions;
  ToolpathProvenance provenance;
};

}  // namespace vcrf
