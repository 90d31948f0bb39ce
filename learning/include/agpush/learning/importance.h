#pragma once
/// @file
/// Ranking variable importances by feature name, as in the paper's Fig. 4.

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace agpush::learning {

/// The k largest importances with their feature names, largest first; ties
/// keep the feature order. Fewer than k if there are fewer features. Throws
/// std::invalid_argument if `names` and `importance` differ in size, k < 0,
/// or a value is not finite.
std::vector<std::pair<std::string, float>> TopImportances(const Eigen::VectorXf& importance,
                                                          const std::vector<std::string>& names, int k = 20);

}  // namespace agpush::learning
