#include "agpush/learning/forest.h"

#include "agpush/base/enum_names.h"
#include "agpush/base/files.h"

#include "agpush_forest.h"
#include "dataset_checks.h"
#include "forest_file.h"
#include "rtrees_backend.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agpush::learning {
namespace {

int ResolveMtry(const ForestOptions& options, int d) {
  const int mtry = options.mtry == 0 ? std::max(1, static_cast<int>(std::floor(std::sqrt(static_cast<double>(d)))))
                                     : options.mtry;
  if (mtry > d) {
    throw std::invalid_argument("forest: mtry " + std::to_string(mtry) + " exceeds the " + std::to_string(d) +
                                " features");
  }
  return mtry;
}

constexpr base::EnumTable<ForestBackend, 2> kBackendNames = {
    {{ForestBackend::kAgpush, "agpush"}, {ForestBackend::kOpenCvRTrees, "opencv-rtrees"}}};
constexpr base::EnumTable<ForestTask, 2> kTaskNames = {
    {{ForestTask::kClassification, "classification"}, {ForestTask::kRegression, "regression"}}};
constexpr base::EnumTable<ImportanceKind, 2> kImportanceKindNames = {
    {{ImportanceKind::kPermutation, "permutation"}, {ImportanceKind::kImpurity, "impurity"}}};

internal::AgpushFitSettings AgpushSettings(const ForestOptions& options, ForestTask task, int n_classes, int mtry) {
  internal::AgpushFitSettings settings;
  settings.task = task;
  settings.n_classes = n_classes;
  settings.mtry = mtry;
  settings.max_depth = options.max_depth;
  settings.min_samples_per_node = options.min_samples_per_node;
  settings.compute_importance = options.compute_importance;
  settings.trees = options.trees;
  settings.threads = options.threads;
  return settings;
}

}  // namespace

std::string ToString(ForestBackend backend) { return base::EnumToString(kBackendNames, backend); }
ForestBackend ForestBackendFromString(const std::string& name) {
  return base::EnumFromString(kBackendNames, name, "forest backend");
}
std::string ToString(ForestTask task) { return base::EnumToString(kTaskNames, task); }
ForestTask ForestTaskFromString(const std::string& name) { return base::EnumFromString(kTaskNames, name, "forest task"); }
std::string ToString(ImportanceKind kind) { return base::EnumToString(kImportanceKindNames, kind); }
ImportanceKind ImportanceKindFromString(const std::string& name) {
  return base::EnumFromString(kImportanceKindNames, name, "importance kind");
}

void ForestOptions::Validate() const {
  ToString(backend);  // rejects a value outside the enum
  if (trees < 1 || trees > kMaxTrees) {
    throw std::invalid_argument("forest: trees must be in [1, " + std::to_string(kMaxTrees) + "], got " +
                                std::to_string(trees));
  }
  if (backend == ForestBackend::kOpenCvRTrees && (max_depth < 0 || max_depth > kRTreesMaxDepth)) {
    throw std::invalid_argument("forest: max_depth must be 0 (as deep as allowed) or 1.." +
                                std::to_string(kRTreesMaxDepth) + " (OpenCV RTrees' limit), got " +
                                std::to_string(max_depth));
  }
  if (max_depth < 0) {
    throw std::invalid_argument("forest: max_depth must be 0 (unlimited) or >= 1, got " + std::to_string(max_depth));
  }
  if (min_samples_per_node < 1) {
    throw std::invalid_argument("forest: min_samples_per_node must be >= 1, got " +
                                std::to_string(min_samples_per_node));
  }
  if (mtry < 0)
    throw std::invalid_argument("forest: mtry must be >= 0 (0 = floor(sqrt(d))), got " + std::to_string(mtry));
  if (threads < 0) {
    throw std::invalid_argument("forest: threads must be >= 0 (0 = hardware threads), got " + std::to_string(threads));
  }
}

TrainedForest::TrainedForest(std::unique_ptr<ForestModel> model, ForestTask task, int n_features, int n_classes,
                             const ForestOptions& options)
    : model_(std::move(model)), task_(task), n_features_(n_features), n_classes_(n_classes), options_(options) {
  if (!model_) throw std::invalid_argument("TrainedForest: no model");
}
TrainedForest::TrainedForest(TrainedForest&&) noexcept = default;
TrainedForest& TrainedForest::operator=(TrainedForest&&) noexcept = default;
TrainedForest::~TrainedForest() = default;

void TrainedForest::CheckInput(const Eigen::MatrixXf& X, ForestTask wanted, const char* what) const {
  if (task_ != wanted) {
    throw std::logic_error(std::string(what) + ": this is a " + ToString(task_) + " forest" +
                           (task_ == ForestTask::kRegression ? "; use PredictValue" : "; use Predict or PredictProba"));
  }
  if (X.cols() != n_features_) {
    const std::string model = source_.empty() ? "the forest" : "the forest loaded from " + source_;
    throw std::invalid_argument(std::string(what) + ": " + model + " was trained on " + std::to_string(n_features_) +
                                " features, got a matrix with " + std::to_string(X.cols()) + " columns");
  }
  internal::CheckFinite(X, what);
}

std::vector<int> TrainedForest::Predict(const Eigen::MatrixXf& X) const {
  const Eigen::MatrixXd proba = PredictProba(X);
  std::vector<int> labels(static_cast<std::size_t>(proba.rows()));
  for (Eigen::Index i = 0; i < proba.rows(); ++i) {
    Eigen::Index best = 0;
    for (Eigen::Index c = 1; c < proba.cols(); ++c) {
      if (proba(i, c) > proba(i, best)) best = c;  // strict: a tie keeps the lower class
    }
    labels[i] = static_cast<int>(best);
  }
  return labels;
}

Eigen::MatrixXd TrainedForest::PredictProba(const Eigen::MatrixXf& X) const {
  CheckInput(X, ForestTask::kClassification, "predict");
  if (X.rows() == 0) return Eigen::MatrixXd(0, n_classes_);
  return model_->PredictProba(X);
}

Eigen::VectorXd TrainedForest::PredictValue(const Eigen::MatrixXf& X) const {
  CheckInput(X, ForestTask::kRegression, "predict");
  if (X.rows() == 0) return Eigen::VectorXd(0);
  return model_->PredictValue(X);
}

Eigen::VectorXf TrainedForest::VariableImportance(ImportanceKind kind) const {
  ToString(kind);  // rejects a value outside the enum
  Eigen::VectorXf importance = model_->VariableImportance(kind);
  if (importance.size() == 0) {
    throw std::logic_error("variable importance was not computed: train with ForestOptions::compute_importance");
  }
  return importance;
}

ForestStats TrainedForest::Stats() const { return model_->Stats(); }

std::string TrainedForest::ToBytes() const {
  internal::ForestFileHeader header;
  header.task = task_;
  header.n_features = n_features_;
  header.n_classes = n_classes_;
  header.options = options_;
  return internal::EncodeForestFile(header, model_->Serialize());
}

void TrainedForest::Save(const std::string& path) const { base::WriteFileAtomically(path, ToBytes()); }

TrainedForest TrainedForest::Load(const std::string& path) {
  std::string payload;
  const internal::ForestFileHeader header = internal::ReadForestFile(path, &payload);
  return FromParts(header, payload, path);
}

TrainedForest TrainedForest::FromBytes(const std::string& bytes, const std::string& what) {
  std::string payload;
  const internal::ForestFileHeader header = internal::DecodeForestFile(bytes, what, &payload);
  return FromParts(header, payload, what);
}

TrainedForest TrainedForest::FromParts(const internal::ForestFileHeader& header, const std::string& payload,
                                       const std::string& path) {
  std::unique_ptr<ForestModel> model;
  try {
    switch (header.options.backend) {
      case ForestBackend::kAgpush:
        model = internal::ParseAgpush(payload, header.task, header.n_features, header.n_classes, 0);
        break;
      case ForestBackend::kOpenCvRTrees:
        model = internal::ParseRTrees(payload, header.task, header.n_features, header.n_classes);
        break;
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const int trees = model->Stats().trees;
  if (trees != header.options.trees) {
    throw std::runtime_error(path + ": corrupt: the header says " + std::to_string(header.options.trees) +
                             " trees, the model has " + std::to_string(trees));
  }
  TrainedForest forest(std::move(model), header.task, header.n_features, header.n_classes, header.options);
  forest.source_ = path;
  return forest;
}

TrainedForest TrainedForest::Load(const std::string& path, ForestBackend expected) {
  TrainedForest forest = Load(path);
  if (forest.backend() != expected) {
    throw std::runtime_error(path + ": holds an " + ToString(forest.backend()) + " forest, expected " +
                             ToString(expected));
  }
  return forest;
}

TrainedForest TrainForest(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                          const ForestOptions& options, std::uint64_t seed) {
  options.Validate();
  internal::CheckLabelledMatrix(X, y, n_classes, "training set");
  internal::CheckTwoClasses(internal::ClassCounts(y, n_classes), "training set");
  const int d = static_cast<int>(X.cols());
  const int mtry = ResolveMtry(options, d);
  std::unique_ptr<ForestModel> model;
  switch (options.backend) {
    case ForestBackend::kAgpush:
      model = internal::TrainAgpush(X, y, Eigen::VectorXd(),
                                    AgpushSettings(options, ForestTask::kClassification, n_classes, mtry), seed);
      break;
    case ForestBackend::kOpenCvRTrees:
      model = internal::TrainRTrees(X, y, n_classes, mtry, options, seed);
      break;
  }
  return TrainedForest(std::move(model), ForestTask::kClassification, d, n_classes, options);
}

TrainedForest TrainRegressionForest(const Eigen::MatrixXf& X, const Eigen::VectorXd& y, const ForestOptions& options,
                                    std::uint64_t seed) {
  options.Validate();
  if (y.size() == 0) throw std::invalid_argument("training set: the regression target is empty");
  if (X.rows() == 0 || X.cols() == 0) {
    throw std::invalid_argument("training set: the feature matrix is empty (" + std::to_string(X.rows()) + "x" +
                                std::to_string(X.cols()) + ")");
  }
  if (X.rows() != y.size()) {
    throw std::invalid_argument("training set: the feature matrix has " + std::to_string(X.rows()) +
                                " rows but there are " + std::to_string(y.size()) + " targets");
  }
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw std::invalid_argument("training set: target at row " + std::to_string(i) + " is " + std::to_string(y[i]) +
                                  "; targets must be finite");
    }
  }
  internal::CheckFinite(X, "training set");
  const int d = static_cast<int>(X.cols());
  const int mtry = ResolveMtry(options, d);
  std::unique_ptr<ForestModel> model;
  switch (options.backend) {
    case ForestBackend::kAgpush:
      model = internal::TrainAgpush(X, {}, y, AgpushSettings(options, ForestTask::kRegression, 0, mtry), seed);
      break;
    case ForestBackend::kOpenCvRTrees:
      model = internal::TrainRTreesRegression(X, y, mtry, options, seed);
      break;
  }
  return TrainedForest(std::move(model), ForestTask::kRegression, d, 0, options);
}

}  // namespace agpush::learning
