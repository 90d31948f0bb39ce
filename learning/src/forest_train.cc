// Training: the trees of a fit, grown in parallel from one binning of the
// data, and their importances reduced in tree order.

#include "agpush/base/parallel.h"
#include "agpush_forest.h"
#include "forest_grow.h"
#include "forest_importance.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace agpush::learning::internal {
namespace {

// What growing one tree gives.
struct TreeResult {
  Tree tree;
  std::vector<std::pair<int, double>> impurity;     // per feature split on, ascending
  std::vector<std::pair<int, double>> permutation;  // per feature split on, ascending
  bool has_oob = false;
};

// A tree's bootstrap sample: n draws with replacement.
struct Bootstrap {
  std::vector<std::uint32_t> counts;  // per training row, how often drawn
  std::vector<Sample> samples;        // the rows drawn, ascending, with their counts
};

void CheckTrainingSize(std::size_t n, const AgpushFitSettings& settings) {
  // ClassKernel's exact score comparison needs weights below 2^24.
  if (n >= (std::size_t{1} << 24)) {
    throw std::invalid_argument("agpush forest: at most 16777215 training rows, got " + std::to_string(n));
  }
  if (settings.task != ForestTask::kRegression && settings.n_classes > 65536) {
    throw std::invalid_argument("agpush forest: at most 65536 classes, got " + std::to_string(settings.n_classes));
  }
}

// Permutation importance walks out-of-bag rows through the bins; row-major,
// a row's bins are contiguous (an extra n × d bytes, only with importance).
std::vector<std::uint8_t> RowMajorBins(const BinnedMatrix& binned) {
  const std::size_t n = static_cast<std::size_t>(binned.rows);
  const std::size_t d = static_cast<std::size_t>(binned.cols);
  std::vector<std::uint8_t> row_bins(binned.bins.size());
  for (std::size_t f = 0; f < d; ++f) {
    const std::uint8_t* column = binned.Column(static_cast<int>(f));
    for (std::size_t i = 0; i < n; ++i) row_bins[i * d + f] = column[i];
  }
  return row_bins;
}

Bootstrap DrawBootstrap(const ImportanceData& data, TreeRng& rng) {
  const std::size_t n = static_cast<std::size_t>(data.binned.rows);
  Bootstrap bag;
  bag.counts.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++bag.counts[rng.Below(static_cast<std::uint32_t>(n))];
  bag.samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (bag.counts[i] > 0) {
      AppendSample(&bag.samples, static_cast<std::uint32_t>(i),
                   static_cast<std::uint16_t>(data.regression ? 0 : data.labels[i]), bag.counts[i]);
    }
  }
  return bag;
}

// Merges (feature, value) pairs into one per feature, ascending, summing in
// the order given.
std::vector<std::pair<int, double>> MergeByFeature(std::vector<std::pair<int, double>> pairs) {
  std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<int, double>> merged;
  for (const auto& [feature, value] : pairs) {
    if (!merged.empty() && merged.back().first == feature) {
      merged.back().second += value;
    } else {
      merged.emplace_back(feature, value);
    }
  }
  return merged;
}

// One tree, from its own random stream: its bootstrap, its growth and, if
// asked, its importances.
TreeResult TrainTree(const ImportanceData& data, const GrowParams& params, bool compute_importance, TreeRng rng) {
  Bootstrap bag = DrawBootstrap(data, rng);
  GrownTree grown = GrowTree(data.binned, params, std::move(bag.samples), rng);
  TreeResult result;
  if (compute_importance) {
    // Drawn after the tree is grown, so importance does not change the trees.
    result.impurity = MergeByFeature(std::move(grown.impurity));
    TreeImportance permutation = TreePermutationImportance(data, grown, bag.counts, rng);
    result.permutation = std::move(permutation.per_feature);
    result.has_oob = permutation.has_oob;
  }
  result.tree = std::move(grown.tree);
  return result;
}

// The forest's importances: permutation averaged over the trees with OOB
// rows, impurity normalised per tree and then overall. Reduced in tree
// order, so the sums do not depend on the threads.
void ReduceImportance(const std::vector<TreeResult>& results, int d, std::size_t n, AgpushModelParts* parts) {
  Eigen::VectorXd permutation_sum = Eigen::VectorXd::Zero(d), impurity_sum = Eigen::VectorXd::Zero(d);
  int with_oob = 0, with_splits = 0;
  for (const TreeResult& result : results) {
    if (result.has_oob) {
      ++with_oob;
      for (const auto& [feature, value] : result.permutation) permutation_sum[feature] += value;
    }
    double total = 0;
    for (const auto& entry : result.impurity) total += entry.second;
    if (total > 0) {
      ++with_splits;
      for (const auto& [feature, value] : result.impurity) impurity_sum[feature] += value / total;
    }
  }
  if (with_oob == 0) {
    throw std::invalid_argument("agpush forest: no tree has out-of-bag rows (" + std::to_string(n) +
                                " training rows), so permutation importance cannot be computed");
  }
  parts->permutation = (permutation_sum / with_oob).cast<float>();
  if (with_splits > 0) impurity_sum /= impurity_sum.sum();
  parts->impurity = impurity_sum.cast<float>();
}

}  // namespace

std::unique_ptr<ForestModel> TrainAgpush(const Eigen::MatrixXf& X, const std::vector<int>& labels,
                                         const Eigen::VectorXd& targets, const AgpushFitSettings& settings,
                                         std::uint64_t seed) {
  const bool regression = settings.task == ForestTask::kRegression;
  const std::size_t n = static_cast<std::size_t>(X.rows());
  CheckTrainingSize(n, settings);
  const BinnedMatrix binned = BinFeatures(X, settings.threads);
  const std::vector<std::uint8_t> row_bins =
      settings.compute_importance ? RowMajorBins(binned) : std::vector<std::uint8_t>();
  const ImportanceData data{binned, row_bins, labels, targets, regression};
  GrowParams params;
  params.mtry = settings.mtry;
  params.max_depth = settings.max_depth;
  params.min_samples_per_node = settings.min_samples_per_node;
  params.n_classes = regression ? 0 : settings.n_classes;
  params.targets = targets.data();

  std::vector<TreeResult> results(static_cast<std::size_t>(settings.trees));
  base::ParallelFor(settings.trees, base::ResolveJobs(settings.threads, settings.trees), [&](std::int64_t task) {
    const int t = static_cast<int>(task);
    results[t] = TrainTree(data, params, settings.compute_importance, TreeRng(TreeSeed(seed, t)));
  });

  AgpushModelParts parts;
  parts.task = settings.task;
  parts.n_features = static_cast<int>(X.cols());
  parts.n_classes = regression ? 0 : settings.n_classes;
  parts.threads = settings.threads;
  if (settings.compute_importance) ReduceImportance(results, parts.n_features, n, &parts);
  parts.trees.reserve(results.size());
  for (TreeResult& result : results) parts.trees.push_back(std::move(result.tree));
  return MakeAgpushModel(std::move(parts));
}

}  // namespace agpush::learning::internal
