#include "dataset_checks.h"

#include <cmath>
#include <stdexcept>

namespace agpush::learning::internal {

void CheckFinite(const Eigen::MatrixXf& X, const std::string& what) {
  if (X.allFinite()) return;
  // Row-major search so that the message names the first bad sample.
  for (Eigen::Index r = 0; r < X.rows(); ++r) {
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      if (!std::isfinite(X(r, c))) {
        throw std::invalid_argument(what + ": feature at row " + std::to_string(r) + ", column " + std::to_string(c) +
                                    " is " + std::to_string(X(r, c)) + "; features must be finite");
      }
    }
  }
}

void CheckLabelledMatrix(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes, const std::string& what) {
  if (n_classes < 2) throw std::invalid_argument(what + ": n_classes must be >= 2, got " + std::to_string(n_classes));
  if (X.rows() == 0 || X.cols() == 0) {
    throw std::invalid_argument(what + ": the feature matrix is empty (" + std::to_string(X.rows()) + "x" +
                                std::to_string(X.cols()) + ")");
  }
  if (static_cast<std::size_t>(X.rows()) != y.size()) {
    throw std::invalid_argument(what + ": the feature matrix has " + std::to_string(X.rows()) + " rows but there are " +
                                std::to_string(y.size()) + " labels");
  }
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < 0 || y[i] >= n_classes) {
      throw std::invalid_argument(what + ": label " + std::to_string(y[i]) + " at row " + std::to_string(i) +
                                  " is outside 0.." + std::to_string(n_classes - 1));
    }
  }
  CheckFinite(X, what);
}

std::vector<int> ClassCounts(const std::vector<int>& y, int n_classes) {
  std::vector<int> counts(n_classes, 0);
  for (int label : y) ++counts[label];
  return counts;
}

void CheckTwoClasses(const std::vector<int>& counts, const std::string& what) {
  int present = 0, last = -1;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] > 0) {
      ++present;
      last = static_cast<int>(c);
    }
  }
  if (present < 2) {
    throw std::invalid_argument(what + ": only one class (" + std::to_string(last) +
                                ") has samples; a classifier needs at least two");
  }
}

}  // namespace agpush::learning::internal
