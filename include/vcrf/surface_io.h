// Reading one Bézier patch from its JSON text (format in docs/file-formats.md). Whole parts, of any
// kind, are loaded by load_part (vcrf/part_io.h).
#pragma once

#include <filesystem>
#include <string>

#include "vcrf/bezier_patch.h"

namespace vcrf {

/// Parses the JSON text of a patch file; `origin` names it in messages.
[[nodiscard]] BezierPatch parse_bezier_json(const std::string& text, const std::string& origin);

}  // namespace vcrf
