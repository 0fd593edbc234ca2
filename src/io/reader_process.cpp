#include "io/reader_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "vcrf/error.h"

namespace vcrf {
namespace {

// The answer: a tag byte saying what follows, the body's length (8 bytes), the body.
constexpr char kResult = 'R';      // the result's bytes
constexpr char kInputError = 'I';  // an InputError's message
constexpr char kOtherError = 'E';  // another exception's message
constexpr std::size_t kHeader = 1 + sizeof(std::uint64_t);

/// Writes all of `bytes`; false if the pipe broke.
bool write_all(int fd, const char* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The child: never returns, never lets an exception out (it would run the parent's code on).
[[noreturn]] void run_child(int fd, pid_t parent, const std::function<std::string()>& read) noexcept {
  try {
    // Gone with the parent (a fuzzer's timeout, a killed vcrf): an orphaned reader would loop on.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(5);
    // The library's crash ends the child by its signal: no sanitizer's, fuzzer's or vcrf's own
    // handler (vcrf's removes the parent's temporary files and prints "interrupted").
    for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGINT, SIGTERM, SIGHUP})
      std::signal(s, SIG_DFL);
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);
    ::dup2(STDERR_FILENO, STDOUT_FILENO);  // whatever the library prints stays out of the parent's output
    char tag = kResult;
    std::string body;
    try {
      body = read();
    } catch (const InputError& e) {
      tag = kInputError;
      body = e.what();
    } catch (const std::exception& e) {
      tag = kOtherError;
      body = e.what();
    } catch (...) {
      tag = kOtherError;
      body = "an unknown exception";
    }
    const std::uint64_t size = body.size();
    char header[kHeader];
    header[0] = tag;
    std::memcpy(header + 1, &size, sizeof size);
    const bool sent = write_all(fd, header, kHeader) && write_all(fd, body.data(), body.size());
    ::_exit(sent ? 0 : 3);
  } catch (...) {
    ::_exit(4);
  }
}

std::string signal_name(int s) {
  switch (s) {
    case SIGSEGV: return "SIGSEGV, a bad memory access";
    case SIGBUS: return "SIGBUS, a bad memory access";
    case SIGABRT: return "SIGABRT, an abort";
    case SIGFPE: return "SIGFPE, an arithmetic fault";
    case SIGILL: return "SIGILL, an illegal instruction";
    default: return "signal " + std::to_string(s);
  }
}

/// Signals that stop a reader from outside (the user, the system), not because of the file.
bool stopped_from_outside(int s) { return s == SIGINT || s == SIGTERM || s == SIGHUP || s == SIGKILL; }

/// Waits for the child; its status, or -1 if it cannot be known (SIGCHLD ignored by the program).
int wait_for(pid_t pid) {
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, 0) >= 0) return status;
    if (errno != EINTR) return -1;
  }
}

/// Waits until `fd` can be read or `deadline` passes; false once it has passed with nothing to read
/// (after the deadline, what is already in the pipe is still read: an answer sent in time is taken).
bool readable_before(int fd, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::clamp<long long>(left.count(), 0, 1 << 30)));
    if (n > 0) return true;  // data, end of file or an error: read() says which
    if (n < 0 && errno != EINTR) return true;
    if (left.count() <= 0) return false;  // nothing there at the deadline (or interrupted after it)
  }
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

std::string read_in_child_process(const std::string& what, double time_limit_s,
                                  const std::function<std::string()>& read) {
  if (std::isnan(time_limit_s) || time_limit_s < 0)
    throw InputError(what + ": the time limit must be a number of seconds, 0 or more");
  const bool limited = time_limit_s > 0 && time_limit_s < 1e9;  // beyond 30 years: no limit
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limited ? time_limit_s : 0.0));
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return read();
  std::fflush(nullptr);  // nothing buffered twice
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return read();
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], parent, read);
  }
  ::close(fds[1]);
  std::string answer;
  bool timed_out = false;
  try {
    char buffer[1 << 16];
    bool reserved = false;
    for (;;) {
      if (limited && !readable_before(fds[0], deadline)) {
        timed_out = true;
        break;
      }
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      answer.append(buffer, static_cast<std::size_t>(n));
      if (!reserved && answer.size() >= kHeader) {  // the length is known: room for all of it at once
        reserved = true;
        std::uint64_t size = 0;
        std::memcpy(&size, answer.data() + 1, sizeof size);
        if (size < answer.max_size() - kHeader) answer.reserve(kHeader + size);
      }
    }
  } catch (...) {  // out of memory for the answer: the child must not be left blocked on the pipe
    ::close(fds[0]);
    ::kill(pid, SIGKILL);
    wait_for(pid);
    throw;
  }
  ::close(fds[0]);
  if (timed_out) {
    ::kill(pid, SIGKILL);
    wait_for(pid);
    throw InputError(what + " took longer than " + seconds_text(time_limit_s) +
                     " s, the time limit for reading a file; it was stopped and nothing was read from it");
  }
  const int status = wait_for(pid);
  if (status != -1 && WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    if (stopped_from_outside(s))
      throw ReaderCrashed(what + " was stopped (" + signal_name(s) + "); nothing was read from the file", s);
    throw ReaderCrashed(what + " crashed (" + signal_name(s) +
                            "): the file is malformed in a way the reader does not check; nothing was read from it",
                        s);
  }
  std::uint64_t size = 0;
  if (answer.size() >= kHeader) std::memcpy(&size, answer.data() + 1, sizeof size);
  const bool whole = answer.size() >= kHeader && answer.size() - kHeader == size;
  const char tag = whole ? answer.front() : '\0';
  if (!whole || (tag != kResult && tag != kInputError && tag != kOtherError) ||
      (status != -1 && (!WIFEXITED(status) || WEXITSTATUS(status) != 0))) {
    // Not the library's crash (that is a signal): a sanitizer's report or an exit() inside the child.
    const int code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw std::runtime_error(what + ": the reader's process ended without an answer (exit code " + std::to_string(code) +
                             "); an internal error, nothing was read from the file");
  }
  answer.erase(0, kHeader);  // in place: no second copy of a large answer
  if (tag == kInputError) throw InputError(answer);
  if (tag == kOtherError) throw std::runtime_error(what + ": " + answer);
  return answer;
}

}  // namespace vcrf
