// libFuzzer target: evaluate's feature-cache files (.npy matrix, .ids.npy,
// .failed.csv), read as for a 12-sample dataset and a 308-column descriptor
// (agvfh of tests/data/real): the input stands in for each of the three in
// turn, the other two valid.
#include "fuzz_input.h"
#include "agpush/pipeline/evaluation/feature_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using agpush::pipeline::FeatureCacheFiles;
  static const std::vector<std::int64_t> kIds = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  static const FeatureCacheFiles kValid = [] {
    agpush::pipeline::CachedDescriptor c;
    c.X = Eigen::MatrixXf::Zero(12, 308);
    return agpush::pipeline::FormatFeatureCache(kIds, c);
  }();
  const std::string input = agpush::fuzz::AsText(data, size);
  for (int part = 0; part < 3; ++part) {
    FeatureCacheFiles files = kValid;
    (part == 0 ? files.matrix : part == 1 ? files.ids : files.failed) = input;
    agpush::fuzz::RunParser([&] { agpush::pipeline::ParseFeatureCache(files, kIds, 308); });
  }
  return 0;
}
