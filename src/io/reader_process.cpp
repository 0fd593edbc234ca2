#include "io/reader_process.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "vcrf/error.h"

namespace vcrf {
namespace {

// The answer's first byte says what follows.
constexpr char kResult = 'R';      // the result's bytes
constexpr char kInputError = 'I';  // an InputError's message
constexpr char kOtherError = 'E';  // another exception's message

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

[[noreturn]] void run_child(int fd, const std::function<std::string()>& read) {
  for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGTRAP, SIGSYS}) std::signal(s, SIG_DFL);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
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
  const bool sent = write_all(fd, &tag, 1) && write_all(fd, body.data(), body.size());
  ::_exit(sent ? 0 : 3);
}

std::string signal_name(int s) {
  switch (s) {
    case SIGSEGV: return "SIGSEGV, a bad memory access";
    case SIGBUS: return "SIGBUS, a bad memory access";
    case SIGABRT: return "SIGABRT, an abort";
    case SIGFPE: return "SIGFPE, an arithmetic fault";
    case SIGILL: return "SIGILL, an illegal instruction";
    case SIGKILL: return "SIGKILL, killed (out of memory?)";
    default: return "signal " + std::to_string(s);
  }
}

}  // namespace

std::string read_in_child_process(const std::string& what, const std::function<std::string()>& read) {
  int fds[2];
  if (::pipe(fds) != 0) return read();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return read();
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], read);
  }
  ::close(fds[1]);
  std::string answer;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw ReaderCrashed(what + " crashed (" + signal_name(WTERMSIG(status)) +
                            "): the file is malformed in a way the reader does not check; nothing was read from it",
                        WTERMSIG(status));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty())
    throw ReaderCrashed(what + " ended without an answer (exit code " +
                            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "); nothing was read from it",
                        0);
  const char tag = answer.front();
  answer.erase(0, 1);
  if (tag == kInputError) throw InputError(answer);
  if (tag == kOtherError) throw std::runtime_error(what + ": " + answer);
  return answer;
}

}  // namespace vcrf
