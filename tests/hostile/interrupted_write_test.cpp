// Regression tests for the probe's leftovers (issue 10): SIGINT or SIGTERM while an output is being
// written left ".NAME.tmpN" beside the target; a multi-file output failing part way left some files.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

#include "io/atomic_file.h"
#include "vcrf/error.h"

namespace vcrf {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("vcrf_interrupt_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

int entries(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

void killed_while_writing(int sig, const std::string& name) {
  const auto dir = fresh_dir(name);
  std::ofstream(dir / "out.csv") << "the old contents\n";
  EXPECT_EXIT(
      {
        StagedFiles files;
        files.add(dir / "out.csv", "new contents\n");
        files.add(dir / "second.csv", "more\n");
        if (entries(dir) != 3) std::_Exit(3);  // the two temporary files exist beside the old output
        ::raise(sig);
        std::_Exit(4);
      },
      ::testing::KilledBySignal(sig), "");
  // The temporary files are gone, the old output is intact, the second target was never created.
  EXPECT_EQ(entries(dir), 1);
  std::ifstream in(dir / "out.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "the old contents");
  std::filesystem::remove_all(dir);
}

TEST(InterruptedWriteDeathTest, SigtermWhileWritingLeavesNoTemporaryFile) { killed_while_writing(SIGTERM, "term"); }
TEST(InterruptedWriteDeathTest, SigintWhileWritingLeavesNoTemporaryFile) { killed_while_writing(SIGINT, "int"); }

TEST(InterruptedWrite, StagedFilesNotCommittedLeaveNothing) {
  const auto dir = fresh_dir("uncommitted");
  {
    StagedFiles files;
    files.add(dir / "a.vtk", "a");
    files.add(dir / "b.vtk", "b");
    EXPECT_EQ(entries(dir), 2);
  }  // an exception between add and commit ends here
  EXPECT_EQ(entries(dir), 0);
  std::filesystem::remove_all(dir);
}

TEST(InterruptedWrite, StagedFilesCommitWritesThemAll) {
  const auto dir = fresh_dir("committed");
  StagedFiles files;
  files.add(dir / "a.vtk", "a");
  files.add(dir / "b.vtk", "b");
  files.commit();
  EXPECT_EQ(entries(dir), 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "a.vtk"));
  EXPECT_TRUE(std::filesystem::exists(dir / "b.vtk"));
  std::filesystem::remove_all(dir);
}

TEST(InterruptedWrite, UnwritableTargetNamesTheTarget) {
  try {
    write_file_atomically("/no/such/dir/out.csv", "x");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir/out.csv"), std::string::npos) << e.what();
  }
}

std::string contents_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of the InputError that `write` throws ("" if none).
template <class F>
std::string message_of(F&& write) {
  try {
    write();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A link to /dev/full in a fresh directory: a writer that renamed over its target would replace the
/// link, not the device (the old writer, run as root, replaced /dev/full itself with a regular file).
std::filesystem::path full_device_link(const std::string& name) {
  const auto dir = fresh_dir(name);
  std::filesystem::create_symlink("/dev/full", dir / "full");
  return dir / "full";
}

// Issue 10 item 7: a full disk. /dev/full fails every write with ENOSPC; the message names the target and
// the reason (the old writer renamed a temporary file over the name and said nothing).
TEST(FaultWhileWriting, FullDiskNamesTheTargetAndTheReason) {
  const auto full = full_device_link("full_disk");
  const std::string m = message_of([&] { write_file_atomically(full, "a toolpath\n"); });
  EXPECT_NE(m.find("'" + full.string() + "': no space left on device"), std::string::npos) << m;
  EXPECT_TRUE(std::filesystem::is_symlink(full));
  std::filesystem::remove_all(full.parent_path());
}

TEST(FaultWhileWriting, FullDiskStopsAStreamedWriteAtItsFirstFailedWrite) {
  const auto full = full_device_link("full_stream");
  long written = 0;
  const std::string m = message_of([&] {
    write_file_atomically(full, [&](std::ostream& out) {
      for (; written < 10'000'000; ++written) out << "G1 X1.0000 Y2.0000 Z3.0000\n";
    });
  });
  EXPECT_NE(m.find("no space left on device"), std::string::npos) << m;
  EXPECT_LT(written, 10'000'000);  // the writer was stopped, not left to run into a dead stream
  std::filesystem::remove_all(full.parent_path());
}

TEST(FaultWhileWriting, TargetThatIsADirectoryIsRefusedAndUntouched) {
  const auto dir = fresh_dir("is_dir");
  std::filesystem::create_directory(dir / "out.csv");
  const std::string m = message_of([&] { write_file_atomically(dir / "out.csv", "x"); });
  EXPECT_NE(m.find("out.csv': is a directory"), std::string::npos) << m;
  EXPECT_TRUE(std::filesystem::is_directory(dir / "out.csv"));
  EXPECT_EQ(entries(dir), 1);
  std::filesystem::remove_all(dir);
}

TEST(FaultWhileWriting, MissingDirectoryIsNamed) {
  const auto dir = fresh_dir("missing");
  const std::string m = message_of([&] { require_writable(dir / "no" / "out.csv"); });
  EXPECT_NE(m.find("no directory '" + (dir / "no").string() + "': no such file or directory"), std::string::npos) << m;
  EXPECT_EQ(entries(dir), 0);
  std::filesystem::remove_all(dir);
}

TEST(FaultWhileWriting, ExceptionFromAStreamedWriterLeavesTheOldOutputAndNoTemporaryFile) {
  const auto dir = fresh_dir("writer_throws");
  std::ofstream(dir / "out.nc") << "the old program\n";
  const std::string m = message_of([&] {
    write_file_atomically(dir / "out.nc", [](std::ostream& out) {
      out << std::string(1 << 20, 'G');  // part of the new program is in the temporary file
      throw InputError("a position out of the machine's limits");
    });
  });
  EXPECT_EQ(m, "a position out of the machine's limits");
  EXPECT_EQ(entries(dir), 1);
  EXPECT_EQ(contents_of(dir / "out.nc"), "the old program\n");
  std::filesystem::remove_all(dir);
}

TEST(FaultWhileWriting, StreamedWriteReplacesTheTargetWithAllItsContents) {
  const auto dir = fresh_dir("streamed");
  std::ofstream(dir / "out.csv") << "old\n";
  std::string expected;
  for (int k = 0; k < 100'000; ++k) expected += std::to_string(k) + ",1.5,2.5\n";  // several buffers' worth
  write_file_atomically(dir / "out.csv", [&](std::ostream& out) {
    for (int k = 0; k < 100'000; ++k) out << k << ",1.5,2.5\n";
  });
  EXPECT_EQ(contents_of(dir / "out.csv"), expected);
  EXPECT_EQ(entries(dir), 1);
  std::filesystem::remove_all(dir);
}

TEST(FaultWhileWriting, ReplacedFileKeepsItsPermissions) {
  const auto dir = fresh_dir("mode");
  std::ofstream(dir / "out.csv") << "old\n";
  ::chmod((dir / "out.csv").c_str(), 0640);
  write_file_atomically(dir / "out.csv", "new\n");
  struct stat st {};
  ASSERT_EQ(::stat((dir / "out.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vcrf
