// A toolpath: the tool positions the planner produced, and how each was reached.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "vcrf/geometry.h"

namespace vcrf {

enum class PositionKind { Cut, Lift };

/// How a cut position's orientation was settled.
enum class ContactStatus {
  /// Tilted about the pseudo-insert axis until a separate second point Q touched.
  TwoContacts,
  /// A separate contact exists further round, but tilting that far would cut in at P (the insert's
  /// curvature stops matching the surface, or a bull-nose's flat bottom reaches P): tilted to that limit.
  LimitedAtP,
  /// No second contact within the tilt range (e.g. a convex solid on a convex region): left as dropped.
  SingleContact,
  /// First contact on the flat bottom of a bull-nose: it has no pseudo-insert to turn about.
  FlatContact,
  /// The tool's shadow holds no surface.
  NoSurface,
  /// A lift position (not cut).
  Lift,
};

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
  ContactStatus status = ContactStatus::SingleContact;
};

struct Toolpath {
  std::vector<ToolPosition> positions;
};

}  // namespace vcrf
