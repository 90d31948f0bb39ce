#pragma once
// The OpenCV cv::ml::RTrees backend of TrainForest.

#include "agpush/learning/forest.h"

#include <memory>

namespace agpush::learning::internal {

/// Inputs already checked by TrainForest; mtry already resolved (>= 1).
std::unique_ptr<ForestModel> TrainRTrees(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes, int mtry,
                                         const ForestOptions& options, std::uint64_t seed);

}  // namespace agpush::learning::internal
