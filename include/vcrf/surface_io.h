// Loading part surfaces: a built-in paper surface by name, or a Bézier patch from a JSON file
// (format in docs/file-formats.md).
#pragma once

#include <filesystem>
#include <string>

#include "vcrf/bezier_patch.h"

namespace vcrf {

/// A surface named on the command line.
struct NamedSurface {
  BezierPatch patch;
  std::string name;      ///< "convex", or the file name
  bool built_in = false;  ///< one of the paper's surfaces
};

/// `spec` is a paper surface name or a path to a JSON patch file.
/// @throw InputError naming the file and the problem (unreadable, malformed, non-finite values).
[[nodiscard]] NamedSurface load_surface(const std::string& spec);

/// Parses the JSON text of a patch file; `origin` names it in messages.
[[nodiscard]] BezierPatch parse_bezier_json(const std::string& text, const std::string& origin);

}  // namespace vcrf
