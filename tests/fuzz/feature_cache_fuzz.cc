// libFuzzer target: evaluate's feature-cache files (.feat), read as for a 12-sample dataset
// and a 308-column descriptor (agvfh of tests/data/real).
#include "fuzz_input.h"
#include "agpush/pipeline/evaluation/feature_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::int64_t> kIds = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  agpush::fuzz::RunParser([&] { agpush::pipeline::ParseFeatureCache(agpush::fuzz::AsText(data, size), "agvfh", kIds, 308); });
  return 0;
}
