#include "agpush/base/files.h"

#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace agpush::base {
namespace {

TEST(WriteFileAtomically, WritesExactBytesAndLeavesNoTemporary) {
  const std::string dir = test::MakeScratchDir();
  const std::string path = dir + "/out.csv";
  const std::string content = std::string("a,b\n1,2\n") + std::string(1, '\0') + "tail";
  WriteFileAtomically(path, content);
  EXPECT_EQ(ReadTextFile(path, "test"), content);
  WriteFileAtomically(path, "replaced\n");
  EXPECT_EQ(ReadTextFile(path, "test"), "replaced\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomically, MissingDirectoryIsAnErrorNamingThePath) {
  EXPECT_THROW_MESSAGE(WriteFileAtomically("/nonexistent-agpush-dir/out.csv", "x"), std::runtime_error,
                       "/nonexistent-agpush-dir/out.csv: cannot write: No such file or directory");
}

// A full disk, simulated with RLIMIT_FSIZE: the old file must survive intact.
TEST(WriteFileAtomically, FailedWriteKeepsTheExistingFile) {
  const std::string dir = test::MakeScratchDir();
  const std::string path = dir + "/keep.csv";
  WriteFileAtomically(path, "original\n");
  std::string error;
  {
    const test::FileSizeLimit full_disk(1024);
    try {
      WriteFileAtomically(path, std::string(1 << 20, 'x'));
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  EXPECT_EQ(error, path + ": cannot write: File too large");
  EXPECT_EQ(ReadTextFile(path, "test"), "original\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(ReadTextFile, NamesAMissingFile) {
  EXPECT_THROW_MESSAGE(ReadTextFile("/nonexistent/file.csv", "trajectory"), std::runtime_error,
                       "/nonexistent/file.csv: cannot read trajectory file: No such file or directory");
}

TEST(ReadTextFile, SaysAFolderIsNotAFile) {
  const std::string dir = ::testing::TempDir() + "/read_text_folder";
  std::filesystem::create_directories(dir);
  EXPECT_THROW_MESSAGE(ReadTextFile(dir, "trajectory"), std::runtime_error,
                       dir + ": is a folder, expected a trajectory file");
}

TEST(TemporaryPathFor, SitsBesideTheDestination) {
  EXPECT_EQ(TemporaryPathFor("/a/b.csv"), "/a/b.csv.tmp." + std::to_string(::getpid()));
}

TEST(RemoveOrphanedTemporaries, RemovesOnlyWhatDeadProcessesLeft) {
  const std::string dir = test::MakeScratchDir();
  for (const std::string& name : std::vector<std::string>{"a.csv.tmp.999999999", "b.pcd.tmp.999999998.140234", "c.csv", "d.csv.tmp." + std::to_string(::getpid())}) {
    WriteFileAtomically(dir + "/" + name, "x");
  }
  RemoveOrphanedTemporaries(dir);
  int left = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "c.csv" || n == "d.csv.tmp." + std::to_string(::getpid())) << n;
    ++left;
  }
  EXPECT_EQ(left, 2);
}

// The crash hook's count: the temporary file, then the rename. (The kill
// itself is exercised end to end, tests/e2e/crash_resume_test.cc.)
TEST(NoteFileWrite, EveryAtomicWriteCountsTwice) {
  const std::string dir = test::MakeScratchDir();
  const long before = FileWritesSoFar();
  WriteFileAtomically(dir + "/a", "x");
  EXPECT_EQ(FileWritesSoFar(), before + 2);
  EXPECT_THROW(WriteFileAtomically(dir + "/missing/b", "x"), std::runtime_error);
  EXPECT_EQ(FileWritesSoFar(), before + 2);  // a failed write reaches no crash point
  NoteFileWrite();
  EXPECT_EQ(FileWritesSoFar(), before + 3);
}

}  // namespace
}  // namespace agpush::base
