// Writing output files so that no half-written file is ever left behind, not even when the run is
// interrupted: SIGINT, SIGTERM and SIGHUP remove the temporary files being written before the process
// ends by that signal (a handler installed on the first write, only where the signal had its default
// action).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vcrf {

/// Writes `contents` to a temporary file in the directory of `target`, then renames it over `target`.
/// On any failure the temporary file is removed and InputError is thrown naming `target`.
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

/// Several files written all or none: add() writes each to its temporary file, commit() renames them all
/// over their targets. Files not committed (an exception before commit, the object destroyed) are removed;
/// no target is touched before commit().
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// @throw InputError naming `target` when its temporary file cannot be written.
  void add(const std::filesystem::path& target, const std::string& contents);
  /// @throw InputError naming the first target that cannot be renamed into place.
  void commit();

 private:
  struct Staged {
    std::filesystem::path target, tmp;
    int slot;  ///< its entry in the signal handler's list, -1 if not listed
  };
  void discard(Staged& s);
  std::vector<Staged> staged_;
};

}  // namespace vcrf
