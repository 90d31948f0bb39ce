// GoogleTest main for every agpush suite. Each test's stderr is captured; a
// test that writes to it (a logged warning, PCL's console output, ...) fails,
// unless it called AllowStderr(). The captured text is replayed either way.

#include "support/test_data.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

namespace agpush::test {
namespace {

bool g_allow_stderr = false;
bool g_any_logged = false;

class StderrGuard : public ::testing::EmptyTestEventListener {
 public:
  void OnTestStart(const ::testing::TestInfo&) override {
    g_allow_stderr = false;
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    capture_ = std::tmpfile();
    if (saved_ < 0 || !capture_) return;
    ::dup2(::fileno(capture_), STDERR_FILENO);
  }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (saved_ < 0 || !capture_) return;
    std::fflush(stderr);
    std::cerr.flush();
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
    std::string text;
    std::rewind(capture_);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), capture_)) > 0) text.append(buf, n);
    std::fclose(capture_);
    capture_ = nullptr;
    if (text.empty()) return;
    std::fputs(text.c_str(), stderr);
    if (!g_allow_stderr) {
      g_any_logged = true;
      std::printf("[  LOGGED  ] %s.%s wrote to stderr (a logged warning fails the test):\n%s\n", info.test_suite_name(),
                  info.name(), text.c_str());
    }
  }

 private:
  int saved_ = -1;
  std::FILE* capture_ = nullptr;
};

}  // namespace

void AllowStderr() { g_allow_stderr = true; }

}  // namespace agpush::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::UnitTest::GetInstance()->listeners().Append(new agpush::test::StderrGuard);
  const int rc = RUN_ALL_TESTS();
  if (agpush::test::g_any_logged) {
    std::printf("FAILED: a test wrote to stderr\n");
    return 1;
  }
  return rc;
}
