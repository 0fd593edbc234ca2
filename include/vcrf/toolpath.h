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
