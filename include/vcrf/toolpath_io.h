// Reading and writing toolpaths as CSV and JSON (formats in docs/file-formats.md).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "vcrf/toolpath.h"

namespace vcrf {

enum class ToolpathFormat { Csv, Json };

/// The exact CSV header line (without newline).
[[nodiscard]] const std::string& toolpath_csv_header();

/// @throw InputError for a toolpath with cut positions of status body-collision: CSV has no status
/// column, so they would read back as cuts (JSON keeps them).
[[nodiscard]] std::string toolpath_to_csv(const Toolpath& path);
[[nodiscard]] std::string toolpath_to_json(const Toolpath& path);

/// The same texts written to `out` a row (a position) at a time: a toolpath of gigabytes is never held
/// twice. The JSON is byte for byte toolpath_to_json's.
void write_toolpath_csv(const Toolpath& path, std::ostream& out);
void write_toolpath_json(const Toolpath& path, std::ostream& out);

/// Writes atomically, streamed: a temporary file beside `file`, renamed over it once complete.
/// @throw InputError if the file cannot be written.
void write_toolpath(const Toolpath& path, const std::filesystem::path& file, ToolpathFormat format);

/// Reads CSV or JSON (chosen by content: JSON starts with '{').
/// @throw InputError naming the file and line/field on any malformed content.
[[nodiscard]] Toolpath read_toolpath(const std::filesystem::path& file);

/// Refuses a toolpath planned for another cutter: when its provenance names a cutter (JSON toolpaths
/// do), the model and both radii must be `cutter`'s. `origin` names the file in the message.
/// @throw InputError naming both cutters.
void check_planned_cutter(const Toolpath& path, const Cutter& cutter, const std::string& origin);

/// Parses a format name ("csv", "json"). @throw InputError otherwise.
[[nodiscard]] ToolpathFormat toolpath_format_from_string(const std::string& name);

}  // namespace vcrf
