#pragma once
// agpush's own random forest (ForestBackend::kAgpush): Breiman's forest on
// quantile-binned features. The pieces are declared here, apart from the
// ForestModel they make up, so that agpush_forest_test can check the binning
// and the split search against brute force. The stages live in files named
// for them: forest_binning.cc, forest_split.{h,cc} (the split kernels),
// forest_grow.{h,cc}, forest_importance.{h,cc} and forest_train.cc;
// agpush_forest.cc holds the model (prediction and its model file payload).
//
// How it is fast (the README's Learning section has the measurements):
// - every feature is binned once per fit into at most 256 bins from the
//   training rows (a feature with <= 256 distinct values gets one bin per
//   value, so its splits are exact); the bins form a column-major uint8
//   matrix that stays in cache;
// - a tree holds its in-bag rows once each with their bootstrap count as a
//   weight (about 63 % of the n draws are distinct), in one array that each
//   split partitions stably in place, so every node is a contiguous range;
// - per node and candidate feature, one pass over the node's rows fills a
//   class histogram over bins and a 256-bit mask of the bins it touched; the
//   scan for the best threshold visits only the touched bins (set bits), so
//   a small node costs O(rows), not O(256);
// - nodes are 12 bytes (threshold, feature, left child; the right child is
//   left + 1);
// - permutation importance re-routes, per feature, only the out-of-bag rows
//   whose path meets a node of that feature, from the first such node down,
//   through a row-major copy of the bins, eight walks interleaved.

#include "agpush/base/random.h"
#include "agpush/learning/forest.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace agpush::learning::internal {

constexpr int kMaxBins = 256;

/// The bins of one feature, from the training rows of one fit. Bin b holds
/// the training values in (upper[b - 1], upper[b]]; lower[b] is the smallest
/// of them. A value is binned by the first upper bound >= it.
struct FeatureBins {
  std::vector<float> upper;  ///< ascending, one per bin, 1..kMaxBins entries
  std::vector<float> lower;
};

/// A training matrix as bins: column-major, one byte per entry.
struct BinnedMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<std::uint8_t> bins;  ///< bins[f * rows + i]
  std::vector<FeatureBins> features;
  const std::uint8_t* Column(int f) const { return bins.data() + static_cast<std::size_t>(f) * rows; }
};

/// Bins every column of X (n × d, finite): one bin per distinct value when a
/// column has at most kMaxBins of them, else kMaxBins quantile bins (edges at
/// the ceil(k n / 256)-th smallest values, merged where ties make them equal).
/// Columns are binned in parallel on `jobs` threads; the result does not
/// depend on it.
BinnedMatrix BinFeatures(const Eigen::MatrixXf& X, int jobs);

/// A float threshold t with a <= t < b for floats a < b: their midpoint, or
/// a where the midpoint rounds to b.
float SplitThreshold(float a, float b);

constexpr std::uint32_t kLeaf = 0xffffffffu;

/// One node of a tree: 12 bytes.
struct Node {
  float threshold = 0;            ///< split: x[feature] <= threshold goes left
  std::uint32_t feature = kLeaf;  ///< split feature, or kLeaf
  /// Split: the left child (the right one is left + 1; children come after
  /// their parent). Leaf: the class (classification) or the index into
  /// Tree::values (regression).
  std::uint32_t child = 0;
};

struct Tree {
  std::vector<Node> nodes;     ///< the root first
  std::vector<double> values;  ///< regression: the leaves' weighted mean targets
};

/// The parts of an agpush model, as a fit or a model file gives them.
struct AgpushModelParts {
  ForestTask task = ForestTask::kClassification;
  int n_features = 0;
  int n_classes = 0;  ///< classification: >= 2; regression: 0
  int threads = 0;    ///< for prediction; 0 = hardware threads
  std::vector<Tree> trees;
  Eigen::VectorXf permutation;  ///< empty when importance was not computed
  Eigen::VectorXf impurity;     ///< likewise
};

/// The model made of `parts` (an AgpushTrees model).
std::unique_ptr<ForestModel> MakeAgpushModel(AgpushModelParts parts);

/// The split of a node that maximises the weighted Gini gain (classification)
/// or variance decrease (regression). `score` is Σ_c L_c²/n_L + Σ_c R_c²/n_R
/// over the class weights left and right (regression: S_L²/n_L + S_R²/n_R over
/// the weighted target sums); gain = score − the parent's Σ_c P_c²/n.
struct Split {
  bool found = false;
  int feature = -1;
  int bin = -1;       ///< rows with bin <= `bin` go left
  int next_bin = -1;  ///< the smallest bin of the node's rows that go right
  double score = 0;
  /// The midpoint of the node's neighbouring values, SplitThreshold(
  /// upper[bin], lower[next_bin]), unless that falls inside a quantile bin
  /// in between: then the gap below that bin, so that every training row
  /// (in the node or not) goes left exactly when its bin is <= some b.
  float threshold = 0;
};

/// The best split of the rows `rows` (with weights `weights` and labels in
/// 0..n_classes-1, or regression targets when n_classes == 0) over the
/// candidate `features`, tried in their order; ties keep the first found
/// (lowest bin of the first feature). For tests: the forest calls the same
/// code on its in-bag rows.
Split BestSplit(const BinnedMatrix& binned, const std::vector<int>& rows, const std::vector<int>& weights,
                const std::vector<int>& labels, const std::vector<double>& targets, int n_classes,
                const std::vector<int>& features);

/// What the agpush forest needs beside the data.
struct AgpushFitSettings {
  ForestTask task = ForestTask::kClassification;
  int n_classes = 0;  ///< classification: >= 2; regression: 0
  int mtry = 1;       ///< resolved, 1..d
  int max_depth = 0;  ///< 0 = unlimited
  int min_samples_per_node = 1;
  bool compute_importance = false;
  int trees = 1;
  int threads = 0;  ///< 0 = hardware threads
};

/// Grows the forest. Tree t draws from a splitmix64 stream seeded with
/// TreeSeed(seed, t); trees are grown in parallel and gathered in order, so
/// the forest does not depend on `threads`. Exactly one of `labels`
/// (classification) and `targets` (regression) is used. Inputs are checked.
std::unique_ptr<ForestModel> TrainAgpush(const Eigen::MatrixXf& X, const std::vector<int>& labels,
                                         const Eigen::VectorXd& targets, const AgpushFitSettings& settings,
                                         std::uint64_t seed);

/// The seed of tree `tree` of a fit seeded with `seed` (base/random.h).
using base::TreeSeed;

/// The trees of an agpush model (for tests), or nullptr for another model.
const std::vector<Tree>* AgpushTrees(const ForestModel& model);

/// The model back from ForestModel::Serialize's bytes. Throws
/// std::runtime_error saying what is wrong (the caller adds the file name).
/// `threads` (0 = hardware) is used for prediction.
std::unique_ptr<ForestModel> ParseAgpush(const std::string& bytes, ForestTask task, int n_features, int n_classes,
                                         int threads);

}  // namespace agpush::learning::internal
