#include "support/test_data.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <sstream>

namespace agpush::test {

std::string SharedDataPath(const std::string& relative) { return std::string(AGPUSH_SHARED_DIR) + "/data/" + relative; }
std::string TestDataPath(const std::string& relative) { return std::string(AGPUSH_TEST_DATA_DIR) + "/" + relative; }
std::string SourcePath(const std::string& relative) { return std::string(AGPUSH_SOURCE_DIR) + "/" + relative; }
std::string AgpushExecutable() { return std::string(AGPUSH_BINARY_DIR) + "/tools/agpush"; }

FileSizeLimit::FileSizeLimit(unsigned long bytes) {
  rlimit limit{};
  getrlimit(RLIMIT_FSIZE, &limit);
  old_soft_ = limit.rlim_cur;
  old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
  limit.rlim_cur = bytes;
  if (setrlimit(RLIMIT_FSIZE, &limit) != 0) ADD_FAILURE() << "setrlimit(RLIMIT_FSIZE) failed";
}

FileSizeLimit::~FileSizeLimit() {
  rlimit limit{};
  getrlimit(RLIMIT_FSIZE, &limit);
  limit.rlim_cur = old_soft_;
  setrlimit(RLIMIT_FSIZE, &limit);
  std::signal(SIGXFSZ, old_handler_);
}

std::string MakeNamedScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(AGPUSH_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string MakeScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  return MakeNamedScratchDir(name);
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace agpush::test
