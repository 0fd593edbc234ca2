// Exceptions thrown at vcrf's boundaries (file readers, option checks). Expected geometric outcomes,
// such as "no second contact", are values in the result structs, never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace vcrf {

/// Bad user input: a malformed file, an impossible tool, an empty footprint. The message names the
/// problem and, where there is one, the file and the place in it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A library we do not control (assimp, OpenCASCADE) died of a signal while reading a file in its
/// child process (src/io/reader_process.h): the file is refused, vcrf goes on.
class ReaderCrashed : public InputError {
 public:
  ReaderCrashed(const std::string& message, int signal) : InputError(message), signal_(signal) {}
  /// The signal that ended the reader (SIGSEGV, SIGABRT, ...).
  [[nodiscard]] int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace vcrf
