#pragma once
/// @file
/// One descriptor's result for one sample, as the generator hands it to the
/// stored features (feature_packs.h) through the samples writer.

#include <string>
#include <vector>

namespace agpush::pipeline {

struct DescriptorResult {
  std::vector<float> values;
  std::string failure;  ///< "" when described
};

}  // namespace agpush::pipeline
