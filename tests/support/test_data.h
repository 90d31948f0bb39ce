#pragma once
/// @file
/// Where test inputs live. CMake passes the locations in; nothing here guesses
/// from the working directory.

#include <string>
#include <vector>

namespace agpush::test {

/// A file under ../shared/data (the read-only data beside the checkout).
std::string SharedDataPath(const std::string& relative);
/// A file under tests/data.
std::string TestDataPath(const std::string& relative);
/// A file under the source tree.
std::string SourcePath(const std::string& relative);
/// The built `agpush` executable.
std::string AgpushExecutable();
/// A fresh empty directory under the build tree, unique to the running test.
std::string MakeScratchDir();

/// The lines of `text`, without their newlines.
std::vector<std::string> Lines(const std::string& text);

/// A fresh empty directory under the build tree with the given name (for
/// fixtures shared by several tests of one binary).
std::string MakeNamedScratchDir(const std::string& name);

/// A full disk, simulated: while it lives, no file can grow past `bytes`
/// (RLIMIT_FSIZE), and writes past it fail with EFBIG instead of raising
/// SIGXFSZ.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(unsigned long bytes);
  ~FileSizeLimit();
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  unsigned long old_soft_ = 0;
  void (*old_handler_)(int) = nullptr;
};

/// Marks the running test as one that expects output on stderr (for example
/// from a child process it does not capture); otherwise any stderr output
/// fails the test as a logged warning.
void AllowStderr();

}  // namespace agpush::test
