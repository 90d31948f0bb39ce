#pragma once
/// @file
/// Random-forest classification behind a small backend interface.
///
/// The default (and so far only) backend is OpenCV's `cv::ml::RTrees`, whose
/// own defaults are wrong for this work (depth 5, at least 10 samples per
/// node, stop after 50 trees or once the out-of-bag error is below 0.1).
/// TrainForest sets every one of them from ForestOptions: a term criterion of
/// exactly `trees` iterations (MAX_ITER only), and no surrogates, priors or
/// pruning.
///
/// Determinism: RTrees draws bootstrap samples, per-node feature subsets and
/// importance permutations from `cv::theRNG()`, which is thread-local.
/// TrainForest seeds the calling thread's generator from `seed` (and restores
/// it afterwards), so a fit depends on its inputs and seed only, never on
/// which thread runs it. OpenCV 4.6's tree and forest code calls no
/// `cv::parallel_for_` (rtrees.cpp and tree.cpp reference none), so
/// `cv::setNumThreads` cannot change a result either; forest_test checks both.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace agpush::learning {

enum class ForestBackend {
  kOpenCvRTrees,  ///< cv::ml::RTrees: Breiman's forest, Gini splits, bootstrap
};
std::string ToString(ForestBackend backend);                  ///< "opencv-rtrees"
ForestBackend ForestBackendFromString(const std::string& name);  ///< throws std::invalid_argument

/// OpenCV limits the tree depth to this (DTrees::setMaxDepth clamps to it).
constexpr int kRTreesMaxDepth = 25;

struct ForestOptions {
  ForestBackend backend = ForestBackend::kOpenCvRTrees;
  int trees = 500;                 ///< exactly this many trees, >= 1
  int max_depth = 0;               ///< 0 = as deep as the backend allows (RTrees: 25), else 1..25
  int min_samples_per_node = 1;    ///< a node with fewer samples is not split, >= 1
  int mtry = 0;                    ///< features tried per split; 0 = floor(sqrt(d)), else 1..d
  bool compute_importance = false; ///< out-of-bag permutation importance (RTrees: ~10x the fit time)
  void Validate() const;           ///< throws std::invalid_argument naming the bad field
};

/// Shape of a trained forest, for tests and reports.
struct ForestStats {
  int trees = 0;
  long long nodes = 0;  ///< over all trees, leaves included
  int max_depth = 0;    ///< deepest leaf over all trees; a lone root has depth 0
};

/// What a backend's trained model provides. TrainedForest owns one; a new
/// backend implements this and a branch in TrainForest.
class ForestModel {
 public:
  virtual ~ForestModel() = default;
  /// One class index per row of X (n × d, finite, d as trained).
  virtual std::vector<int> Predict(const Eigen::MatrixXf& X) const = 0;
  /// One value per feature, or an empty vector when it was not computed.
  virtual Eigen::VectorXf VariableImportance() const = 0;
  virtual ForestStats Stats() const = 0;
};

/// A trained forest; owns the backend's model. Move-only.
class TrainedForest {
 public:
  TrainedForest(std::unique_ptr<ForestModel> model, int n_features, int n_classes);
  TrainedForest(TrainedForest&&) noexcept;
  TrainedForest& operator=(TrainedForest&&) noexcept;
  TrainedForest(const TrainedForest&) = delete;
  TrainedForest& operator=(const TrainedForest&) = delete;
  ~TrainedForest();

  /// A class index in 0..n_classes-1 per row of X. Throws
  /// std::invalid_argument if X has the wrong number of columns or a
  /// non-finite value (naming its row and column).
  std::vector<int> Predict(const Eigen::MatrixXf& X) const;

  /// RTrees: OpenCV's out-of-bag permutation importance per feature, clamped
  /// at 0 and normalised to sum 1. Throws std::logic_error when the forest
  /// was trained without ForestOptions::compute_importance.
  ///
  /// OpenCV 4.6 adds, per tree, (OOB samples the forest grown so far gets
  /// right) − (OOB samples this one tree gets right with the feature
  /// permuted). The first term is an ensemble count and the second a single
  /// tree's, so even a feature no split uses scores the ensemble's margin
  /// over one tree: every value sits on a common floor (above 0.02 for each
  /// of 20 noise features beside 4 informative ones, forest_test). The
  /// ranking is meaningful; the values are not Breiman's mean decrease in
  /// accuracy.
  Eigen::VectorXf VariableImportance() const;

  ForestStats Stats() const;
  int n_features() const { return n_features_; }
  int n_classes() const { return n_classes_; }

 private:
  std::unique_ptr<ForestModel> model_;
  int n_features_ = 0;
  int n_classes_ = 0;
};

/// Trains a forest on X (n × d, finite) with labels y (n, each in
/// 0..n_classes-1). Classes absent from y are never predicted. Throws
/// std::invalid_argument for bad options, X rows ≠ y size, an empty X, a
/// non-finite feature (naming its row and column), a label out of range
/// (naming its row), or mtry > d.
TrainedForest TrainForest(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                          const ForestOptions& options, std::uint64_t seed);

}  // namespace agpush::learning
