#pragma once
/// @file
/// Random forests (classification and regression) behind a small backend
/// interface, with class probabilities, two kinds of variable importance, and
/// a versioned model file.
///
/// Backends:
/// - `kAgpush` (the default): agpush's own Breiman forest
///   (learning/src/agpush_forest.cc). Bootstrap samples, mtry random features
///   per node, Gini (classification) or variance (regression) splits on
///   features binned once per fit (one bin per distinct value up to 256, else
///   256 quantile bins, so splits on small data are exact), trees grown until
///   their leaves are pure or cannot be split. Trees are grown in parallel on
///   `ForestOptions::threads` threads; tree t draws from its own splitmix64
///   stream seeded from (seed, t), so a forest is bit-identical for any thread
///   count.
/// - `kOpenCvRTrees`: OpenCV's `cv::ml::RTrees`, whose own defaults are wrong
///   for this work (depth 5, at least 10 samples per node, stop after 50 trees
///   or once the out-of-bag error is below 0.1). TrainForest sets every one of
///   them from ForestOptions: a term criterion of exactly `trees` iterations
///   (MAX_ITER only), and no surrogates, priors or pruning. RTrees draws
///   bootstrap samples, per-node feature subsets and importance permutations
///   from `cv::theRNG()`, which is thread-local; TrainForest seeds the calling
///   thread's generator from `seed` (and restores it afterwards), so a fit
///   depends on its inputs and seed only. OpenCV 4.6's tree and forest code
///   calls no `cv::parallel_for_`, so it is single-threaded (`threads` is not
///   used) and `cv::setNumThreads` cannot change a result; forest_test checks
///   both.
///
/// Predict is the argmax of the trees' votes; a tie goes to the lowest class
/// index (both backends). PredictProba gives the vote fractions.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace agpush::learning {

namespace internal {
struct ForestFileHeader;
}  // namespace internal

enum class ForestBackend {
  kAgpush,        ///< agpush's own Breiman forest, the default
  kOpenCvRTrees,  ///< cv::ml::RTrees: Breiman's forest, Gini splits, bootstrap
};
std::string ToString(ForestBackend backend);                  ///< "agpush", "opencv-rtrees"
ForestBackend ForestBackendFromString(const std::string& name);  ///< throws std::invalid_argument

enum class ForestTask {
  kClassification,  ///< labels in 0..n_classes-1; Gini splits; leaves hold a class
  kRegression,      ///< real targets; variance-reduction splits; leaves hold the mean target
};
std::string ToString(ForestTask task);                  ///< "classification", "regression"
ForestTask ForestTaskFromString(const std::string& name);  ///< throws std::invalid_argument

/// What TrainedForest::VariableImportance returns.
enum class ImportanceKind {
  /// Out-of-bag permutation importance. agpush: Breiman's, the mean over
  /// trees of the increase in the tree's OOB error (classification: the
  /// fraction misclassified, i.e. the decrease in accuracy; regression: the
  /// mean squared error) when the feature's values are permuted among the
  /// tree's OOB rows. Raw, not normalised; a useless feature scores about 0
  /// and can be negative. RTrees: OpenCV's own, normalised (see below).
  kPermutation,
  /// Mean decrease in impurity (Gini, or variance for regression), weighted by
  /// the node's bootstrap weight, as scikit-learn computes it: each tree's
  /// decreases normalised to sum 1, averaged over the trees, normalised to sum
  /// 1. agpush only; all zeros if no tree split with a positive decrease.
  kImpurity,
};
std::string ToString(ImportanceKind kind);                      ///< "permutation", "impurity"
ImportanceKind ImportanceKindFromString(const std::string& name);  ///< throws std::invalid_argument

/// OpenCV limits the tree depth to this (DTrees::setMaxDepth clamps to it).
constexpr int kRTreesMaxDepth = 25;

/// The most trees a forest may have, wherever a user types the count (CLI,
/// sweep files, Python): each tree costs memory before any is grown.
constexpr int kMaxTrees = 100000;

struct ForestOptions {
  ForestBackend backend = ForestBackend::kAgpush;
  int trees = 500;                 ///< exactly this many trees, 1..kMaxTrees
  /// 0 = as deep as the data allows (RTrees: its cap, 25); else >= 1
  /// (RTrees: 1..25).
  int max_depth = 0;
  int min_samples_per_node = 1;    ///< a node with fewer (bootstrap) samples is not split, >= 1
  int mtry = 0;                    ///< features tried per split; 0 = floor(sqrt(d)), else 1..d
  /// Computes variable importance during training: agpush both kinds (the
  /// permutation kind costs about 1.1-1.5x a plain fit), RTrees OpenCV's
  /// permutation importance (~10x the fit time).
  bool compute_importance = false;
  /// Threads growing one forest's trees (and predicting); 0 = hardware
  /// threads. Results never depend on it. RTrees: single-threaded, not used.
  int threads = 0;
  void Validate() const;           ///< throws std::invalid_argument naming the bad field
};

/// Shape of a trained forest, for tests and reports.
struct ForestStats {
  int trees = 0;
  long long nodes = 0;  ///< over all trees, leaves included
  int max_depth = 0;    ///< deepest leaf over all trees; a lone root has depth 0
};

/// What a backend's trained model provides. TrainedForest owns one and checks
/// the inputs before calling it; a new backend implements this, a branch in
/// TrainForest / TrainRegressionForest and one in TrainedForest::Load.
class ForestModel {
 public:
  virtual ~ForestModel() = default;
  /// Classification: n × n_classes, the fraction of trees voting for each class.
  virtual Eigen::MatrixXd PredictProba(const Eigen::MatrixXf& X) const = 0;
  /// Regression: the mean of the trees' predictions, one per row.
  virtual Eigen::VectorXd PredictValue(const Eigen::MatrixXf& X) const = 0;
  /// One value per feature, or an empty vector when it was not computed.
  /// Throws std::invalid_argument if the backend cannot compute `kind`.
  virtual Eigen::VectorXf VariableImportance(ImportanceKind kind) const = 0;
  virtual ForestStats Stats() const = 0;
  /// The backend's part of the model file (TrainedForest::Save).
  virtual std::string Serialize() const = 0;
};

/// A trained forest; owns the backend's model. Move-only.
class TrainedForest {
 public:
  /// `options` as trained (their backend is the model's); n_classes is 0 for
  /// regression.
  TrainedForest(std::unique_ptr<ForestModel> model, ForestTask task, int n_features, int n_classes,
                const ForestOptions& options);
  TrainedForest(TrainedForest&&) noexcept;
  TrainedForest& operator=(TrainedForest&&) noexcept;
  TrainedForest(const TrainedForest&) = delete;
  TrainedForest& operator=(const TrainedForest&) = delete;
  ~TrainedForest();

  /// Classification: a class index in 0..n_classes-1 per row of X, the
  /// argmax of the votes, ties to the lowest class index. Throws
  /// std::invalid_argument if X has the wrong number of columns (naming the
  /// model file for a loaded forest) or a non-finite value (naming its row
  /// and column), std::logic_error for a regression forest.
  std::vector<int> Predict(const Eigen::MatrixXf& X) const;

  /// Classification: n × n_classes vote fractions (each row sums to 1;
  /// classes absent from training get 0). Errors as Predict.
  Eigen::MatrixXd PredictProba(const Eigen::MatrixXf& X) const;

  /// Regression: the mean of the trees' predictions per row (RTrees: OpenCV's,
  /// in float precision). Errors as Predict; std::logic_error for a
  /// classification forest.
  Eigen::VectorXd PredictValue(const Eigen::MatrixXf& X) const;

  /// Per feature, see ImportanceKind. Throws std::logic_error when the forest
  /// was trained without ForestOptions::compute_importance, and
  /// std::invalid_argument for kImpurity on RTrees (OpenCV keeps no node
  /// sample counts, so the decrease cannot be recovered).
  ///
  /// RTrees' kPermutation is OpenCV's out-of-bag permutation importance,
  /// clamped at 0 and normalised to sum 1. OpenCV 4.6 adds, per tree, (OOB
  /// samples the forest grown so far gets right) − (OOB samples this one tree
  /// gets right with the feature permuted). The first term is an ensemble
  /// count and the second a single tree's, so even a feature no split uses
  /// scores the ensemble's margin over one tree: every value sits on a common
  /// floor (above 0.02 for each of 20 noise features beside 4 informative
  /// ones, forest_test). The ranking is meaningful; the values are not
  /// Breiman's mean decrease in accuracy.
  Eigen::VectorXf VariableImportance(ImportanceKind kind) const;

  ForestStats Stats() const;
  ForestTask task() const { return task_; }
  ForestBackend backend() const { return options_.backend; }
  const ForestOptions& options() const { return options_; }
  int n_features() const { return n_features_; }
  int n_classes() const { return n_classes_; }  ///< 0 for regression

  /// Writes the model to `path` (the README's "Model files" gives the format) through
  /// a temporary file and a rename, so a failed write leaves an earlier file
  /// intact. Throws std::runtime_error naming the path.
  void Save(const std::string& path) const;

  /// Reads a model Save wrote. Throws std::runtime_error naming the file and
  /// what is wrong: unreadable, not a forest file, a newer format version, an
  /// unknown backend, truncated, or corrupt (checksum). A loaded forest's
  /// predictions and probabilities are bit-identical to the saved one's.
  static TrainedForest Load(const std::string& path);
  /// As Load, and also throws std::runtime_error if the file holds another
  /// backend's forest.
  static TrainedForest Load(const std::string& path, ForestBackend expected);

  /// The bytes Save writes, for a forest embedded in a larger file (the model
  /// files of `agpush train`).
  std::string ToBytes() const;
  /// As Load, from bytes ToBytes gave; `what` names their file in errors.
  static TrainedForest FromBytes(const std::string& bytes, const std::string& what);

 private:
  static TrainedForest FromParts(const internal::ForestFileHeader& header, const std::string& payload,
                                 const std::string& path);
  void CheckInput(const Eigen::MatrixXf& X, ForestTask wanted, const char* what) const;

  std::unique_ptr<ForestModel> model_;
  ForestTask task_ = ForestTask::kClassification;
  int n_features_ = 0;
  int n_classes_ = 0;
  ForestOptions options_;
  std::string source_;  ///< the file it was loaded from; empty if trained
};

/// Trains a classification forest on X (n × d, finite) with labels y (n, each
/// in 0..n_classes-1). Classes absent from y are never predicted. Throws
/// std::invalid_argument for bad options, X rows ≠ y size, an empty X, a
/// non-finite feature (naming its row and column), a label out of range
/// (naming its row), only one class with samples, or mtry > d.
TrainedForest TrainForest(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                          const ForestOptions& options, std::uint64_t seed);

/// Trains a regression forest on X (n × d, finite) with targets y (n,
/// finite): the same trees with variance-reduction splits, leaves holding the
/// mean target of their bootstrap rows, mtry = floor(sqrt(d)) by default.
/// Throws std::invalid_argument as TrainForest, for an empty target, or a
/// non-finite target (naming its row).
TrainedForest TrainRegressionForest(const Eigen::MatrixXf& X, const Eigen::VectorXd& y, const ForestOptions& options,
                                    std::uint64_t seed);

}  // namespace agpush::learning
