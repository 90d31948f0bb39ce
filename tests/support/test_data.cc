#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::test {

std::string SharedDataPath(const std::string& relative) { return std::string(AGPUSH_SHARED_DIR) + "/data/" + relative; }
std::string TestDataPath(const std::string& relative) { return std::string(AGPUSH_TEST_DATA_DIR) + "/" + relative; }
std::string SourcePath(const std::string& relative) { return std::string(AGPUSH_SOURCE_DIR) + "/" + relative; }
std::string AgpushExecutable() { return std::string(AGPUSH_BINARY_DIR) + "/tools/agpush"; }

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
  const std::filesystem::path dir = std::filesystem::path(AGPUSH_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace agpush::test
