// Reading a file with a library we do not control (assimp, OpenCASCADE) in a child process, so that
// the library's crash on a malformed file becomes a refusal naming the file instead of the end of vcrf.
// docs/hostile-inputs.md, "Readers in a child process".
#pragma once

#include <functional>
#include <string>

namespace vcrf {

/// Runs `read` in a forked child process and returns the bytes it produced (its result, serialised;
/// src/io/byte_stream.h). An InputError thrown in the child is thrown here again with its message,
/// any other exception as std::runtime_error. If the child dies of a signal (the library crashed),
/// throws ReaderCrashed whose message starts with `what` ("assimp reading part.off"); stopped from
/// outside (SIGINT, SIGTERM, SIGHUP, SIGKILL), the message does not blame the file. A child that ends
/// without a whole answer and without a signal (a sanitizer's report, an exit() inside the library) is
/// an internal error: std::runtime_error. The child resets its fatal-signal and interrupt handlers (a
/// sanitizer's, a fuzzer's or vcrf's own), writes no core file, sends what the library prints on
/// stdout to stderr, dies with its parent and ends with _exit (no atexit handlers; stdio is flushed
/// before the fork, so nothing is written twice). If no pipe or process can be made, `read` runs here,
/// unprotected (and without a time limit).
///
/// A child still running `time_limit_s` seconds (wall clock) after the fork is killed and InputError
/// says so ("... took longer than 600 s, the time limit; it was stopped and nothing was read"): a
/// reader that loops on a malformed file must not hang a sweep. 0 or infinity: no limit.
///
/// fork() copies the calling thread only: call it while no other thread holds a lock the reader needs
/// (vcrf's workers are joined after each plan, and no plan runs while a file is read).
[[nodiscard]] std::string read_in_child_process(const std::string& what, double time_limit_s,
                                               const std::function<std::string()>& read);

}  // namespace vcrf
