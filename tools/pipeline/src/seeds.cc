#include "agpush/pipeline/seeds.h"

#include <cstdio>

namespace agpush::pipeline {

std::string ContentHash(const std::string& bytes) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(learning::FitKey(bytes)));
  return buf;
}

}  // namespace agpush::pipeline
