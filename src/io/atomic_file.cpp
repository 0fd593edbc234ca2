#include "io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <system_error>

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
  std::array<char, kPathBytes> path{};
};
std::array<Slot, kSlots> g_temp_files;
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void remove_temp_files_and_die(int sig) {
  for (Slot& s : g_temp_files)
    if (s.state.load() == kListed) ::unlink(s.path.data());  // async-signal-safe
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // end by the signal, as without the handler (the exit status says which)
}

void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // someone else's, or ignored
      struct sigaction act {};
      act.sa_handler = remove_temp_files_and_die;
      sigemptyset(&act.sa_mask);
      ::sigaction(sig, &act, nullptr);
    }
  });
}

/// Lists `tmp` for the signal handler; -1 when the list is full or the path too long (then the file is
/// only removed on the ordinary failure paths).
int list_temp_file(const std::filesystem::path& tmp) {
  install_handlers_once();
  const std::string& p = tmp.native();
  if (p.size() + 1 > kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_temp_files[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_temp_files[i].path.data(), p.c_str(), p.size() + 1);
    g_temp_files[i].state.store(kListed);
    return i;
  }
  return -1;
}

void unlist_temp_file(int slot) {
  if (slot >= 0) g_temp_files[slot].state.store(kFree);
}

std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::random_device rd;
  std::string name = target.filename().string();
  name.insert(0, 1, '.');
  name.append(".tmp").append(std::to_string(rd()));
  return dir / name;
}

}  // namespace

void StagedFiles::add(const std::filesystem::path& target, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path tmp = temp_path_for(target);
  // Listed before it exists, so that a signal at any moment after its creation removes it.
  staged_.push_back({target, tmp, list_temp_file(tmp)});
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) {
    unlist_temp_file(staged_.back().slot);
    staged_.pop_back();
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    throw InputError("cannot write output file '" + target.string() + "' (cannot create a file in '" + dir.string() + "')");
  }
  out << contents;
  out.flush();
  if (!out) {
    out.close();
    discard(staged_.back());
    staged_.pop_back();
    throw InputError("cannot write output file '" + target.string() + "' (write failed)");
  }
}

void StagedFiles::commit() {
  for (Staged& s : staged_) {
    std::error_code ec;
    std::filesystem::rename(s.tmp, s.target, ec);
    if (ec) throw InputError("cannot write output file '" + s.target.string() + "': " + ec.message());
    unlist_temp_file(s.slot);
    s.slot = -1;
    s.tmp.clear();
  }
  staged_.clear();
}

void StagedFiles::discard(Staged& s) {
  if (s.tmp.empty()) return;
  std::error_code ignored;
  std::filesystem::remove(s.tmp, ignored);
  unlist_temp_file(s.slot);
  s.tmp.clear();
}

StagedFiles::~StagedFiles() {
  for (Staged& s : staged_) discard(s);
}

void write_file_atomically(const std::filesystem::path& target, const std::string& contents) {
  StagedFiles file;
  file.add(target, contents);
  file.commit();
}

}  // namespace vcrf
