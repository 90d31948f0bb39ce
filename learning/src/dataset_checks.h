#pragma once
// Input checks shared by training, cross-validation and train/test
// evaluation, so that every entry point words its errors the same way.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::learning::internal {

/// Throws std::invalid_argument, prefixed by `what` (e.g. "training set"),
/// unless X is non-empty and finite, y has one label per row of X and every
/// label is in 0..n_classes-1.
void CheckLabelledMatrix(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes, const std::string& what);

/// Throws std::invalid_argument naming the first non-finite entry's row and
/// column.
void CheckFinite(const Eigen::MatrixXf& X, const std::string& what);

/// Samples per class (labels already checked).
std::vector<int> ClassCounts(const std::vector<int>& y, int n_classes);

/// Throws std::invalid_argument unless at least two classes have samples.
void CheckTwoClasses(const std::vector<int>& counts, const std::string& what);

}  // namespace agpush::learning::internal
