// Writing an output file so that no half-written file is ever left behind.
#pragma once

#include <filesystem>
#include <string>

namespace vcrf {

/// Writes `contents` to a temporary file in the directory of `target`, then renames it over `target`.
/// On any failure the temporary file is removed and InputError is thrown naming `target`.
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

}  // namespace vcrf
