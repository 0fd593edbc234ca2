// A reader in a child process (src/io/reader_process.h): its answer, its refusals and its crashes as
// the parent sees them; the bytes it sends back (src/io/byte_stream.h).
#include "io/reader_process.h"

#include <gtest/gtest.h>

#include <array>
#include <csignal>
#include <filesystem>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/byte_stream.h"
#include "vcrf/error.h"
#include "vcrf/geometry.h"

namespace vcrf {
namespace {

constexpr double kLimit = 120;  // s: far more than any reader here takes

/// The ReaderCrashed a child that does `crash` ends in (fails the test if it is not one).
ReaderCrashed crash_of(const std::function<std::string()>& crash) {
  try {
    (void)read_in_child_process("the reader of f.off", kLimit, crash);
  } catch (const ReaderCrashed& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ReaderCrashed: " << e.what();
  }
  ADD_FAILURE() << "the child's crash was not noticed";
  return ReaderCrashed("", -1);
}

TEST(ReaderProcess, ReturnsTheChildsBytesWhole) {
  std::string big(3'000'000, 'x');  // more than a pipe holds: the parent must read while the child writes
  big[1'234'567] = '\0';
  EXPECT_EQ(read_in_child_process("reader", kLimit, [&] { return big; }), big);
  EXPECT_EQ(read_in_child_process("reader", kLimit, [] { return std::string(); }), "");
}

TEST(ReaderProcess, RunsTheReaderInAnotherProcess) {
  const pid_t parent = ::getpid();
  const std::string child = read_in_child_process("reader", kLimit, [] { return std::to_string(::getpid()); });
  EXPECT_NE(child, std::to_string(parent));
}

TEST(ReaderProcess, AnInputErrorInTheChildIsThrownHereWithItsMessage) {
  try {
    (void)read_in_child_process("reader", kLimit, []() -> std::string { throw InputError("f.off: line 3: 2 values, 3 expected"); });
    FAIL() << "no error";
  } catch (const ReaderCrashed& e) {
    FAIL() << "a refusal is not a crash: " << e.what();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.off: line 3: 2 values, 3 expected");
  }
}

TEST(ReaderProcess, AnotherExceptionInTheChildIsARuntimeErrorNamingTheReader) {
  try {
    (void)read_in_child_process("the reader of f.off", kLimit, []() -> std::string { throw std::bad_alloc(); });
    FAIL() << "no error";
  } catch (const InputError& e) {
    FAIL() << "not input: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the reader of f.off: ", 0), 0u) << e.what();
  }
}

TEST(ReaderProcess, ASegfaultInTheChildIsACrashNamingTheReaderAndTheSignal) {
  const ReaderCrashed e = crash_of([]() -> std::string {
    // The library's bad read, on a page nothing may read (a null pointer would be caught by UBSan
    // first in the sanitized build, as an exit rather than a signal).
    void* page = ::mmap(nullptr, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    return std::to_string(*static_cast<volatile int*>(page));
  });
  EXPECT_EQ(e.signal(), SIGSEGV);
  EXPECT_EQ(std::string(e.what()).rfind("the reader of f.off crashed (SIGSEGV", 0), 0u) << e.what();
}

TEST(ReaderProcess, AnAbortInTheChildIsACrash) {
  EXPECT_EQ(crash_of([]() -> std::string { std::abort(); }).signal(), SIGABRT);
}

TEST(ReaderProcess, AChildThatExitsWithoutAnAnswerIsAnInternalErrorNotARefusal) {
  // What a sanitizer's report in our own code in the child looks like: an exit, no signal.
  try {
    (void)read_in_child_process("the reader of f.off", kLimit, []() -> std::string { ::_exit(7); });
    FAIL() << "no error";
  } catch (const InputError& e) {
    FAIL() << "taken for bad input: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exit code 7"), std::string::npos) << e.what();
  }
}

TEST(ReaderProcess, AReaderStoppedFromOutsideDoesNotBlameTheFile) {
  const ReaderCrashed e = crash_of([]() -> std::string {
    ::raise(SIGTERM);
    return "";
  });
  EXPECT_EQ(e.signal(), SIGTERM);
  EXPECT_NE(std::string(e.what()).find("was stopped"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("malformed"), std::string::npos) << e.what();
}

/// The file descriptors this process has open.
int open_descriptors() {
  int n = 0;
  for ([[maybe_unused]] const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

TEST(ReaderProcess, LeavesNoDescriptorOpenAndNoChildBehind) {
  (void)read_in_child_process("reader", kLimit, [] { return std::string("warm-up"); });
  const int before = open_descriptors();
  for (int k = 0; k < 20; ++k) {
    (void)read_in_child_process("reader", kLimit, [] { return std::string("x"); });
    (void)crash_of([]() -> std::string { std::abort(); });
    EXPECT_THROW((void)read_in_child_process("reader", kLimit, []() -> std::string { throw InputError("no"); }), InputError);
  }
  EXPECT_EQ(open_descriptors(), before);
  int status = 0;
  EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1) << "a child left to reap";  // ECHILD: none at all
}

TEST(ReaderProcess, AReaderPastItsTimeLimitIsStoppedAndTheFileRefused) {
  const int before = open_descriptors();
  try {
    (void)read_in_child_process("the reader of f.step", 0.2, []() -> std::string {
      for (;;) ::pause();  // a reader looping on a malformed file
    });
    FAIL() << "no error";
  } catch (const ReaderCrashed& e) {
    FAIL() << "not a crash: " << e.what();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the reader of f.step took longer than 0.2 s", 0), 0u) << e.what();
  }
  EXPECT_EQ(open_descriptors(), before);
  int status = 0;
  EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1) << "the stopped child was not reaped";
  // A limit that is not reached changes nothing; 0 is no limit.
  EXPECT_EQ(read_in_child_process("reader", 0.0, [] {
              ::usleep(300'000);
              return std::string("late");
            }),
            "late");
  EXPECT_THROW((void)read_in_child_process("reader", -1.0, [] { return std::string(); }), InputError);
  EXPECT_THROW((void)read_in_child_process("reader", std::nan(""), [] { return std::string(); }), InputError);
}

TEST(ReaderProcess, TheParentGoesOnAfterTheChildsCrash) {
  (void)crash_of([]() -> std::string { std::abort(); });
  EXPECT_EQ(read_in_child_process("reader", kLimit, [] { return std::string("after"); }), "after");
}

TEST(ByteStream, ValuesVectorsStringsAndNestedVectorsComeBackInOrder) {
  ByteWriter out;
  out.put(42);
  out.put(std::vector<Vec3>{Vec3(1, 2, 3), Vec3(-0.1, 1e-300, 7)});
  out.put(std::vector<std::array<int, 3>>{{0, 1, 2}, {2, 1, 3}});
  out.put(std::string("face 7 (bspline)"));
  out.put(std::vector<std::vector<Vec2>>{{Vec2(0, 0), Vec2(1, 0)}, {}, {Vec2(0.5, 0.25)}});
  out.put(std::vector<std::string>{"a", "", "notes"});
  out.put(std::vector<double>{});  // no data pointer to copy from or to (the fuzzer's finding)
  const std::string bytes = out.take();

  ByteReader in(bytes);
  EXPECT_EQ(in.get<int>(), 42);
  const auto points = in.get<std::vector<Vec3>>();
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], Vec3(-0.1, 1e-300, 7));  // bit for bit
  EXPECT_EQ((in.get<std::vector<std::array<int, 3>>>()[1]), (std::array<int, 3>{2, 1, 3}));
  EXPECT_EQ(in.get<std::string>(), "face 7 (bspline)");
  const auto loops = in.get<std::vector<std::vector<Vec2>>>();
  ASSERT_EQ(loops.size(), 3u);
  EXPECT_TRUE(loops[1].empty());
  EXPECT_EQ(loops[2][0], Vec2(0.5, 0.25));
  EXPECT_EQ(in.get<std::vector<std::string>>(), (std::vector<std::string>{"a", "", "notes"}));
  EXPECT_TRUE(in.get<std::vector<double>>().empty());
  EXPECT_TRUE(in.at_end());
  EXPECT_THROW((void)in.get<int>(), std::runtime_error);  // nothing left
}

TEST(ByteStream, ACountBeyondTheBytesLeftIsRefusedBeforeAnythingIsAllocated) {
  for (const std::size_t count : {std::size_t{1} << 60, std::size_t{1000}}) {
    ByteWriter out;
    out.put(count);  // a vector of that many strings, or doubles, with nothing after the count
    const std::string bytes = out.take();
    EXPECT_THROW((void)ByteReader(bytes).get<std::vector<std::string>>(), std::runtime_error);
    EXPECT_THROW((void)ByteReader(bytes).get<std::vector<double>>(), std::runtime_error);
    EXPECT_THROW((void)ByteReader(bytes).get<std::vector<Vec3>>(), std::runtime_error);
  }
}

TEST(ByteStream, ACutShortAnswerIsRefusedNotReadPastItsEnd) {
  ByteWriter out;
  out.put(std::vector<double>(1000, 1.0));
  std::string bytes = out.take();
  bytes.resize(bytes.size() / 2);
  ByteReader in(bytes);
  EXPECT_THROW((void)in.get<std::vector<double>>(), std::runtime_error);
}

}  // namespace
}  // namespace vcrf
