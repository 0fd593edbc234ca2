// Writing output files so that no half-written file is ever left behind, not even when the disk fills
// or the run is interrupted. A file is written to a temporary file beside its target, flushed to the
// disk (fsync) and renamed over the target, every step checked: a failure removes the temporary file,
// leaves an existing target as it was and throws InputError naming the target and the system's reason
// ("no space left on device", "permission denied", "is a directory", ...). SIGINT, SIGTERM and SIGHUP
// remove the temporary files being written and end the process by that signal.
//
// A target that is not a regular file (a character device such as /dev/null, a pipe such as /dev/stdout
// when it is one) is written directly: it cannot be renamed over. "-" names standard output.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace vcrf {

/// Writes `contents` to `target` as described above.
/// @throw InputError "cannot write output file 'TARGET': REASON".
void write_file_atomically(const std::filesystem::path& target, const std::string& contents);

/// The same for contents that `write` streams (an output too large to hold twice: a toolpath, a G-code
/// program): it writes to the stream it is given, straight into the temporary file (or the device or
/// pipe); the first failed write ends it. An exception from `write` removes the temporary file.
/// @throw InputError "cannot write output file 'TARGET': REASON", or what `write` throws.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

/// Checks before any work is done that `target` can be written: not a directory, its directory there and
/// taking a new file (one is created and removed). A full disk shows only when writing.
/// @throw InputError "cannot write output file 'TARGET': REASON".
void require_writable(const std::filesystem::path& target);

/// Several files written all or none: add() writes each to its temporary file, commit() renames them all
/// over their targets (SIGINT, SIGTERM and SIGHUP held back meanwhile, so an interrupt comes after the
/// last rename, never between two; held back for the calling thread: vcrf's worker threads are joined
/// before anything is written). Files not committed (an exception before commit, the object
/// destroyed) are removed; no target is touched before commit().
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Returns where the file is until commit() (to be read meanwhile: by another program), or `target`
  /// itself for a target written directly at commit (a device, a pipe, standard output).
  /// @throw InputError naming `target` when its temporary file cannot be written.
  std::filesystem::path add(const std::filesystem::path& target, const std::string& contents);
  /// A file another program writes (a child process): returns the temporary path, beside `target`, that
  /// it must write; commit() renames it over `target`. Listed for the signal handler from now on.
  /// @throw InputError naming `target` when it cannot be replaced (a directory, an unwritable place).
  [[nodiscard]] std::filesystem::path reserve(const std::filesystem::path& target);
  /// @throw InputError naming the first target that cannot be renamed into place (or that the other
  /// program did not write); the targets renamed before it stay replaced.
  void commit();

 private:
  struct Staged {
    std::filesystem::path target, tmp;
    int slot;              ///< its entry in the signal handler's list, -1 if not listed
    std::string contents;  ///< for a target that is not a regular file: written at commit
    bool direct = false;   ///< written directly at commit (a device, a pipe, standard output)
  };
  void discard(Staged& s);
  std::vector<Staged> staged_;
};

/// Installs the SIGINT/SIGTERM/SIGHUP handlers now (where the signal has its default action) rather than at
/// the first write, so that an interrupt at any time says on standard error which outputs were not
/// written ("vcrf: interrupted by SIGINT: 'FILE' not written") before the process ends by the signal.
void remove_temp_files_on_interrupt();

}  // namespace vcrf
