#include "agpush/learning/forest.h"

#include "dataset_checks.h"
#include "rtrees_backend.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agpush::learning {

std::string ToString(ForestBackend backend) {
  switch (backend) {
    case ForestBackend::kOpenCvRTrees:
      return "opencv-rtrees";
  }
  throw std::invalid_argument("unknown forest backend " + std::to_string(static_cast<int>(backend)));
}

ForestBackend ForestBackendFromString(const std::string& name) {
  if (name == "opencv-rtrees") return ForestBackend::kOpenCvRTrees;
  throw std::invalid_argument("unknown forest backend '" + name + "' (known: opencv-rtrees)");
}

void ForestOptions::Validate() const {
  ToString(backend);  // rejects a value outside the enum
  if (trees < 1) throw std::invalid_argument("forest: trees must be >= 1, got " + std::to_string(trees));
  if (max_depth < 0 || max_depth > kRTreesMaxDepth) {
    throw std::invalid_argument("forest: max_depth must be 0 (as deep as allowed) or 1.." +
                                std::to_string(kRTreesMaxDepth) + " (OpenCV RTrees' limit), got " +
                                std::to_string(max_depth));
  }
  if (min_samples_per_node < 1) {
    throw std::invalid_argument("forest: min_samples_per_node must be >= 1, got " +
                                std::to_string(min_samples_per_node));
  }
  if (mtry < 0) throw std::invalid_argument("forest: mtry must be >= 0 (0 = floor(sqrt(d))), got " + std::to_string(mtry));
}

TrainedForest::TrainedForest(std::unique_ptr<ForestModel> model, int n_features, int n_classes)
    : model_(std::move(model)), n_features_(n_features), n_classes_(n_classes) {
  if (!model_) throw std::invalid_argument("TrainedForest: no model");
}
TrainedForest::TrainedForest(TrainedForest&&) noexcept = default;
TrainedForest& TrainedForest::operator=(TrainedForest&&) noexcept = default;
TrainedForest::~TrainedForest() = default;

std::vector<int> TrainedForest::Predict(const Eigen::MatrixXf& X) const {
  if (X.cols() != n_features_) {
    throw std::invalid_argument("predict: the forest was trained on " + std::to_string(n_features_) +
                                " features, got a matrix with " + std::to_string(X.cols()) + " columns");
  }
  if (X.rows() == 0) return {};
  internal::CheckFinite(X, "predict");
  return model_->Predict(X);
}

Eigen::VectorXf TrainedForest::VariableImportance() const {
  Eigen::VectorXf importance = model_->VariableImportance();
  if (importance.size() == 0) {
    throw std::logic_error("variable importance was not computed: train with ForestOptions::compute_importance");
  }
  return importance;
}

ForestStats TrainedForest::Stats() const { return model_->Stats(); }

TrainedForest TrainForest(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                          const ForestOptions& options, std::uint64_t seed) {
  options.Validate();
  internal::CheckLabelledMatrix(X, y, n_classes, "training set");
  const int d = static_cast<int>(X.cols());
  const int mtry = options.mtry == 0 ? std::max(1, static_cast<int>(std::floor(std::sqrt(static_cast<double>(d)))))
                                     : options.mtry;
  if (mtry > d) {
    throw std::invalid_argument("forest: mtry " + std::to_string(mtry) + " exceeds the " + std::to_string(d) +
                                " features");
  }
  switch (options.backend) {
    case ForestBackend::kOpenCvRTrees:
      return TrainedForest(internal::TrainRTrees(X, y, n_classes, mtry, options, seed), d, n_classes);
  }
  throw std::invalid_argument("unknown forest backend " + std::to_string(static_cast<int>(options.backend)));
}

}  // namespace agpush::learning
