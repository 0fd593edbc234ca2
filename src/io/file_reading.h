// Reading an input file so that a failure says why: every file vcrf reads (surfaces, meshes, machine
// files, toolpaths, grids, sweep CSVs) goes through here, so every message names the file and the
// system's reason ("no such file", "permission denied", "is a directory", ...).
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace vcrf {

/// The reason in words for an error code from the file system: "no such file or directory",
/// "permission denied", ... (the system's message, lower case first letter).
[[nodiscard]] std::string describe_file_error(const std::error_code& error);

/// Why `file` cannot be read, or "" if it can be opened for reading: checks that it exists, is not a
/// directory, and opens it (errno from open(2)).
[[nodiscard]] std::string why_unreadable(const std::filesystem::path& file);

/// The whole contents of `file`; `what` says what it is for the message ("machine file").
/// @throw InputError "cannot read WHAT 'FILE': REASON".
[[nodiscard]] std::string read_whole_file(const std::filesystem::path& file, const std::string& what);

/// @throw InputError "cannot read WHAT 'FILE': REASON" unless `file` can be opened for reading (for
/// readers that open the file themselves, such as assimp's).
void require_readable(const std::filesystem::path& file, const std::string& what);

}  // namespace vcrf
