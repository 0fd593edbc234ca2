// Reading a file with a library we do not control (assimp, OpenCASCADE) in a child process, so that
// the library's crash on a malformed file becomes a refusal naming the file instead of the end of vcrf.
// docs/hostile-inputs.md, "Readers in a child process".
#pragma once

#include <functional>
#include <string>

namespace vcrf {

/// Runs `read` in a forked child process and returns the bytes it produced (its result, serialised;
/// src/io/byte_stream.h). An InputError thrown in the child is thrown here again with its message,
/// any other exception as std::runtime_error. If the child dies of a signal (the library crashed) or
/// exits without an answer, throws ReaderCrashed whose message starts with `what` ("assimp reading
/// part.off"). The child's fatal-signal handlers are reset (a sanitizer's or a fuzzer's included: its
/// crash is the library's, not ours), it writes no core file and it ends with _exit (no atexit
/// handlers, no flushing of the parent's buffered output twice). If the process cannot be forked,
/// `read` runs here, unprotected.
///
/// fork() copies the calling thread only: call it before worker threads start or while none holds a
/// lock the reader needs (the CLI reads its files before planning).
[[nodiscard]] std::string read_in_child_process(const std::string& what, const std::function<std::string()>& read);

}  // namespace vcrf
