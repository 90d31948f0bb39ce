#include "agpush/pipeline/generation/assets.h"

#include <filesystem>
#include <stdexcept>

#ifndef AGPUSH_ASSETS_DIR
#error "AGPUSH_ASSETS_DIR must name agpush's assets directory"
#endif

namespace agpush::pipeline {
namespace {

std::string& Current() {
  static std::string dir = AGPUSH_ASSETS_DIR;
  return dir;
}

}  // namespace

std::string AssetsDir() { return Current(); }

void SetAssetsDir(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "objects.yaml", ec)) {
    throw std::invalid_argument(dir + ": not an agpush assets folder (no objects.yaml)");
  }
  Current() = dir;
}

}  // namespace agpush::pipeline
