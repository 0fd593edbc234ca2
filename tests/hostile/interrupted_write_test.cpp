// Regression tests for the probe's leftovers (issue 10): SIGINT or SIGTERM while an output is being
// written left ".NAME.tmpN" beside the target; a multi-file output failing part way left some files.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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

}  // namespace
}  // namespace vcrf
