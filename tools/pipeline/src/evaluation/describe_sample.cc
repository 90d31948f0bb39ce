#include "agpush/pipeline/evaluation/describe_sample.h"

#include "agpush/base/hash.h"
#include "agpush/features/descriptor_input.h"

namespace agpush::pipeline {

std::string DescriptorOptionsKey(const features::DescriptorOptions& options) {
  return "v" + std::to_string(features::kDescriptorVersion) + "-" +
         base::ContentHash(features::OptionsFingerprint(options));
}

std::vector<DescriptorResult> DescribeSample(const features::ObjectCloud& cloud, const features::Trajectory& trajectory,
                                             const std::vector<features::DescriptorSpec>& specs,
                                             const features::DescriptorOptions& options) {
  std::vector<DescriptorResult> results(specs.size());
  try {
    const auto input = features::PrepareDescriptorInput(cloud, trajectory, std::nullopt, options.normals, options.push);
    const auto outcomes = features::ComputeDescriptors(input, specs, options);
    for (std::size_t s = 0; s < specs.size(); ++s) {
      const Eigen::VectorXf& v = outcomes[s].values;
      results[s].values.assign(v.data(), v.data() + v.size());
      results[s].failure = outcomes[s].failure;
    }
  } catch (const std::exception& e) {
    for (auto& r : results) r.failure = e.what();
  }
  return results;
}

std::vector<FeatureStore> FeatureStoresOf(const std::vector<features::DescriptorSpec>& specs) {
  std::vector<FeatureStore> stores;
  for (const auto& spec : specs) stores.push_back({spec.name, features::FeatureNames(spec)});
  return stores;
}

}  // namespace agpush::pipeline
