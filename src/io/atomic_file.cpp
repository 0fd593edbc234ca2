#include "io/atomic_file.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <mutex>
#include <optional>
#include <random>
#include <system_error>

#include "io/file_reading.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

// The temporary files being written, for the signal handler to remove. A signal handler can reach
// nothing but static storage, so this list is the one piece of global state of the library: fixed slots
// of plain characters, claimed and released with lock-free atomics (async-signal-safe).
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kListed = 2 };
struct Slot {
  std::atomic<int> state{kFree};
  std::array<char, kPathBytes> tmp{};
  std::array<char, kPathBytes> target{};
};
std::array<Slot, kSlots> g_temp_files;
static_assert(std::atomic<int>::is_always_lock_free);

constexpr std::array<int, 3> kInterrupts = {SIGINT, SIGTERM, SIGHUP};

void say(const char* text) {  // async-signal-safe
  const std::size_t n = std::strlen(text);
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, text, n);
}

extern "C" void remove_temp_files_and_die(int sig) {
  const char* name = sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP";
  bool any = false;
  for (Slot& s : g_temp_files) {
    if (s.state.load() != kListed) continue;
    ::unlink(s.tmp.data());  // async-signal-safe
    say("vcrf: interrupted by "), say(name), say(": '"), say(s.target.data()), say("' not written\n");
    any = true;
  }
  if (!any) say("vcrf: interrupted by "), say(name), say("\n");
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // end by the signal, as without the handler (the exit status says which)
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kInterrupts) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // someone else's, or ignored
      struct sigaction act {};
      act.sa_handler = remove_temp_files_and_die;
      sigemptyset(&act.sa_mask);
      for (int other : kInterrupts) sigaddset(&act.sa_mask, other);  // one handler at a time
      ::sigaction(sig, &act, nullptr);
    }
  });
}

void copy_path(std::array<char, kPathBytes>& to, const std::string& p) {
  const std::size_t n = std::min(p.size(), kPathBytes - 1);
  std::memcpy(to.data(), p.data(), n);
  to[n] = '\0';
}

/// Lists `tmp` for the signal handler; -1 when the list is full or the path too long (then the file is
/// only removed on the ordinary failure paths).
int list_temp_file(const std::filesystem::path& tmp, const std::filesystem::path& target) {
  install_handlers_once();
  if (tmp.native().size() + 1 > kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_temp_files[i].state.compare_exchange_strong(expected, kFilling)) continue;
    copy_path(g_temp_files[i].tmp, tmp.native());
    copy_path(g_temp_files[i].target, target.native());
    g_temp_files[i].state.store(kListed);
    return i;
  }
  return -1;
}

void unlist_temp_file(int slot) {
  if (slot >= 0) g_temp_files[slot].state.store(kFree);
}

/// SIGINT, SIGTERM and SIGHUP held back for this thread while it lives (delivered when it ends).
class InterruptsHeld {
 public:
  InterruptsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : kInterrupts) sigaddset(&set, sig);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~InterruptsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  InterruptsHeld(const InterruptsHeld&) = delete;
  InterruptsHeld& operator=(const InterruptsHeld&) = delete;

 private:
  sigset_t old_;
};

std::string reason(int error) { return describe_file_error(std::error_code(error, std::generic_category())); }

std::string shown(const std::filesystem::path& target) {
  return target == "-" ? "'-' (standard output)" : "'" + target.string() + "'";
}

[[noreturn]] void fail(const std::filesystem::path& target, const std::string& why) {
  throw InputError("cannot write output file " + shown(target) + ": " + why);
}

/// Writes all of `data` to `fd`: 0, or the errno of the write that failed.
int write_all(int fd, const char* data, std::size_t size) {
  constexpr std::size_t kChunk = std::size_t(1) << 30;  // below what one write(2) may transfer
  while (size > 0) {
    const ssize_t n = ::write(fd, data, std::min(size, kChunk));
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

/// Thrown by FileBuffer when a write fails, with its errno; caught where the file is written.
struct WriteFailed {
  int error;
};

/// A stream buffer over a file descriptor that reports a failed write (by WriteFailed, which the stream
/// passes on when badbit is in its exceptions mask): no half of a failure is lost in a stream's state.
class FileBuffer : public std::streambuf {
 public:
  explicit FileBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  void flush_all() { drain(); }

 protected:
  int_type overflow(int_type c) override {
    drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n < static_cast<std::streamsize>(buffer_.size())) return std::streambuf::xsputn(s, n);
    drain();
    if (const int error = write_all(fd_, s, static_cast<std::size_t>(n))) throw WriteFailed{error};
    return n;
  }
  int sync() override {
    drain();
    return 0;
  }

 private:
  void drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    if (const int error = write_all(fd_, buffer_.data(), n)) throw WriteFailed{error};
  }
  int fd_;
  std::array<char, std::size_t(1) << 16> buffer_{};
};

/// Runs `write` on a stream into `fd`, all of it flushed: 0, or the errno of the write that failed.
int stream_into(int fd, const std::function<void(std::ostream&)>& write) {
  FileBuffer buffer(fd);
  std::ostream out(&buffer);
  out.exceptions(std::ios::badbit);
  try {
    write(out);
    buffer.flush_all();
  } catch (const WriteFailed& failed) {
    return failed.error;
  } catch (const std::ios_base::failure&) {
    return EIO;  // the stream failed by itself (a formatting error)
  }
  return 0;
}

/// Where `target` is written: through a temporary file in `dir` (renamed over it; `mode` its present
/// permissions, if it exists), or directly (`direct`: a device, a pipe, standard output).
struct Destination {
  bool direct = false;
  std::filesystem::path dir;
  std::optional<mode_t> mode;
};

Destination destination(const std::filesystem::path& target) {
  Destination d;
  if (target == "-") {
    d.direct = true;
    return d;
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(target, reason(EISDIR));
    if (!S_ISREG(st.st_mode)) {
      d.direct = true;
      return d;
    }
    d.mode = st.st_mode & 07777;
  } else if (errno != ENOENT) {
    fail(target, reason(errno));  // not a directory on the way, permission denied, a loop of links
  }
  d.dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (::stat(d.dir.c_str(), &st) != 0) fail(target, "no directory '" + d.dir.string() + "': " + reason(errno));
  if (!S_ISDIR(st.st_mode)) fail(target, "'" + d.dir.string() + "' is not a directory");
  return d;
}

std::filesystem::path temp_path_for(const std::filesystem::path& target, const std::filesystem::path& dir) {
  std::random_device rd;
  std::string name = target.filename().string();
  name.insert(0, 1, '.');
  name.append(".tmp").append(std::to_string(rd()));
  return dir / name;
}

/// Writes the new file `tmp` by `write(fd)` (0 or an errno), flushed to the disk; on failure (or an
/// exception from `write`) removes it and throws.
template <class Write>
void write_temp_file(const std::filesystem::path& target, const std::filesystem::path& tmp, const Destination& d,
                     Write&& write) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, d.mode.value_or(0666));
  if (fd < 0) fail(target, reason(errno) + " (cannot create a file in '" + d.dir.string() + "')");
  if (d.mode) (void)::fchmod(fd, *d.mode);  // the replaced file's permissions, not the umask's
  int error = 0;
  try {
    error = write(fd);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;  // a full disk may only say so here
  if (::close(fd) != 0 && error == 0) error = errno;  // ... or here (NFS)
  if (error != 0) {
    ::unlink(tmp.c_str());
    fail(target, reason(error));
  }
}

/// Writes `target` (a device, a pipe, "-" for standard output) directly by `write(fd)` (0 or an errno).
template <class Write>
void write_direct(const std::filesystem::path& target, Write&& write) {
  const bool stdout_ = target == "-";
  if (stdout_) {
    std::cout.flush();  // what was printed before comes before
    std::fflush(stdout);
  }
  const int fd = stdout_ ? STDOUT_FILENO : ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(target, reason(errno));
  int error = 0;
  try {
    error = write(fd);
  } catch (...) {
    if (!stdout_) ::close(fd);
    throw;
  }
  if (!stdout_ && ::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(target, reason(error));
}

auto writing(const std::string& contents) {
  return [&contents](int fd) { return write_all(fd, contents.data(), contents.size()); };
}

void sync_directory(const std::filesystem::path& dir) {  // the renames on the disk too; best effort
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::filesystem::path StagedFiles::add(const std::filesystem::path& target, const std::string& contents) {
  const Destination d = destination(target);
  if (d.direct) {
    staged_.push_back({target, {}, -1, contents, true});
    return target;
  }
  const std::filesystem::path tmp = temp_path_for(target, d.dir);
  // Listed before it exists, so that a signal at any moment after its creation removes it.
  staged_.push_back({target, tmp, list_temp_file(tmp, target), {}, false});
  try {
    write_temp_file(target, tmp, d, writing(contents));
  } catch (...) {
    unlist_temp_file(staged_.back().slot);
    staged_.pop_back();
    throw;
  }
  return tmp;
}

std::filesystem::path StagedFiles::reserve(const std::filesystem::path& target) {
  const Destination d = destination(target);
  if (d.direct) fail(target, "not a regular file (another program writes it through a temporary file)");
  const std::filesystem::path tmp = temp_path_for(target, d.dir);
  staged_.push_back({target, tmp, list_temp_file(tmp, target), {}, false});
  return tmp;
}

void StagedFiles::commit() {
  {
    const InterruptsHeld held;  // every rename or none: an interrupt waits for the last one
    std::vector<std::filesystem::path> dirs;
    for (Staged& s : staged_) {
      if (s.direct) continue;
      if (::rename(s.tmp.c_str(), s.target.c_str()) != 0) {
        const int error = errno;
        fail(s.target, error == ENOENT ? "it was not written" : reason(error));
      }
      unlist_temp_file(s.slot);
      s.slot = -1;
      s.tmp.clear();
      dirs.push_back(s.target.has_parent_path() ? s.target.parent_path() : std::filesystem::path("."));
    }
    for (const std::filesystem::path& dir : dirs) sync_directory(dir);
  }
  for (Staged& s : staged_)
    if (s.direct) {
      s.direct = false;
      write_direct(s.target, writing(s.contents));
    }
  staged_.clear();
}

void StagedFiles::discard(Staged& s) {
  if (s.tmp.empty()) return;
  ::unlink(s.tmp.c_str());
  unlist_temp_file(s.slot);
  s.tmp.clear();
}

StagedFiles::~StagedFiles() {
  for (Staged& s : staged_) discard(s);
}

void write_file_atomically(const std::filesystem::path& target, const std::string& contents) {
  if (destination(target).direct) return write_direct(target, writing(contents));  // no copy of the contents
  StagedFiles file;
  (void)file.add(target, contents);
  file.commit();
}

void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write) {
  const auto streamed = [&write](int fd) { return stream_into(fd, write); };
  const Destination d = destination(target);
  if (d.direct) return write_direct(target, streamed);
  const std::filesystem::path tmp = temp_path_for(target, d.dir);
  const int slot = list_temp_file(tmp, target);
  try {
    write_temp_file(target, tmp, d, streamed);
  } catch (...) {
    unlist_temp_file(slot);
    throw;
  }
  {
    const InterruptsHeld held;  // renamed and unlisted together
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
      const int error = errno;
      ::unlink(tmp.c_str());
      unlist_temp_file(slot);
      fail(target, reason(error));
    }
    unlist_temp_file(slot);
  }
  sync_directory(d.dir);
}

void require_writable(const std::filesystem::path& target) {
  const Destination d = destination(target);
  if (d.direct) return;  // opening a pipe now could wait for its reader
  const std::filesystem::path tmp = temp_path_for(target, d.dir);
  const int slot = list_temp_file(tmp, target);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int error = errno;
  if (fd >= 0) ::close(fd), ::unlink(tmp.c_str());
  unlist_temp_file(slot);
  if (fd < 0) fail(target, reason(error) + " (cannot create a file in '" + d.dir.string() + "')");
}

void remove_temp_files_on_interrupt() { install_handlers_once(); }

}  // namespace vcrf
