// TreePermutationImportance (learning/src/forest_importance.h) against brute
// force: every out-of-bag row walked from the root with the feature's bins
// permuted, drawn as the function documents it.

#include "forest_importance.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace agpush::learning::internal {
namespace {

float Uniform(std::mt19937_64& rng) { return static_cast<float>(rng() >> 40) / static_cast<float>(1 << 24); }

// A fit's data and one tree grown on a bootstrap of it.
struct Fixture {
  Eigen::MatrixXf X;
  std::vector<int> labels;
  Eigen::VectorXd targets;
  BinnedMatrix binned;
  std::vector<std::uint8_t> row_bins;
  std::vector<std::uint32_t> counts;
  GrownTree grown;
};

Fixture MakeFixture(bool regression, std::uint64_t seed) {
  const int n = 300, d = 6;
  std::mt19937_64 rng(seed);
  Fixture f;
  f.X.resize(n, d);
  f.labels.resize(n);
  f.targets.resize(n);
  f.counts.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) f.X(i, j) = j == 5 ? static_cast<float>(rng() % 7) : Uniform(rng);
    f.labels[i] = (f.X(i, 0) > 0.5f) != (rng() % 5 == 0) ? 1 : 0;  // a fifth flipped
    f.targets[i] = f.X(i, 0) + 0.5 * f.X(i, 1) + 0.1 * Uniform(rng);
  }
  f.binned = BinFeatures(f.X, 1);
  f.row_bins.resize(f.binned.bins.size());
  for (int j = 0; j < d; ++j) {
    for (int i = 0; i < n; ++i) f.row_bins[static_cast<std::size_t>(i) * d + j] = f.binned.Column(j)[i];
  }
  for (int k = 0; k < n; ++k) ++f.counts[rng() % n];
  std::vector<Sample> samples;
  for (int i = 0; i < n; ++i) {
    if (f.counts[i] > 0) {
      AppendSample(&samples, i, static_cast<std::uint16_t>(regression ? 0 : f.labels[i]), f.counts[i]);
    }
  }
  GrowParams params;
  params.mtry = 3;
  params.max_depth = 6;
  params.n_classes = regression ? 0 : 2;
  params.targets = f.targets.data();
  TreeRng tree_rng(seed + 1);
  f.grown = GrowTree(f.binned, params, samples, tree_rng);
  return f;
}

// The leaf row `row` reaches through the bins, with feature `permuted_feature`
// (or none: -1) reading `permuted_bin` instead.
std::uint32_t LeafByBins(const Fixture& f, int row, int permuted_feature, std::uint8_t permuted_bin) {
  std::uint32_t u = 0;
  while (f.grown.tree.nodes[u].feature != kLeaf) {
    const Node& node = f.grown.tree.nodes[u];
    const int feature = static_cast<int>(node.feature);
    const std::uint8_t b = feature == permuted_feature ? permuted_bin : f.binned.Column(feature)[row];
    u = node.child + (b > f.grown.node_bins[u] ? 1u : 0u);
  }
  return u;
}

bool PathMeets(const Fixture& f, int row, int feature) {
  std::uint32_t u = 0;
  while (f.grown.tree.nodes[u].feature != kLeaf) {
    if (static_cast<int>(f.grown.tree.nodes[u].feature) == feature) return true;
    const Node& node = f.grown.tree.nodes[u];
    u = node.child + (f.binned.Column(static_cast<int>(node.feature))[row] > f.grown.node_bins[u] ? 1u : 0u);
  }
  return false;
}

double Loss(const Fixture& f, bool regression, int row, std::uint32_t leaf) {
  const Tree& tree = f.grown.tree;
  if (!regression) return static_cast<int>(tree.nodes[leaf].child) == f.labels[row] ? 0.0 : 1.0;
  const double error = f.targets[row] - tree.values[tree.nodes[leaf].child];
  return error * error;
}

// Per feature in ascending order, the OOB rows whose path meets it take, in
// row order, the bins of the first entries of a partial Fisher-Yates shuffle
// of the OOB rows; every OOB row is then walked from the root.
std::vector<std::pair<int, double>> BruteForce(const Fixture& f, bool regression, TreeRng rng) {
  std::vector<int> oob;
  for (int i = 0; i < f.binned.rows; ++i) {
    if (f.counts[i] == 0) oob.push_back(i);
  }
  const std::uint32_t n_oob = static_cast<std::uint32_t>(oob.size());
  std::vector<std::pair<int, double>> importance;
  for (int feature = 0; feature < f.binned.cols; ++feature) {
    std::vector<std::uint32_t> meeting;  // OOB positions
    for (std::uint32_t k = 0; k < n_oob; ++k) {
      if (PathMeets(f, oob[k], feature)) meeting.push_back(k);
    }
    if (meeting.empty()) continue;
    std::vector<std::uint32_t> donors(n_oob);
    std::iota(donors.begin(), donors.end(), 0u);
    double delta = 0;
    for (std::uint32_t i = 0; i < meeting.size(); ++i) {
      std::swap(donors[i], donors[i + rng.Below(n_oob - i)]);
      const std::uint8_t bin = f.binned.Column(feature)[oob[donors[i]]];
      const int row = oob[meeting[i]];
      delta += Loss(f, regression, row, LeafByBins(f, row, feature, bin)) -
               Loss(f, regression, row, LeafByBins(f, row, -1, 0));
    }
    importance.emplace_back(feature, delta / n_oob);
  }
  return importance;
}

void ExpectMatchesBruteForce(bool regression, std::uint64_t seed) {
  const Fixture f = MakeFixture(regression, seed);
  const ImportanceData data{f.binned, f.row_bins, f.labels, f.targets, regression};
  TreeRng rng(seed + 2);
  const std::vector<std::pair<int, double>> brute = BruteForce(f, regression, rng);
  const TreeImportance importance = TreePermutationImportance(data, f.grown, f.counts, rng);
  ASSERT_TRUE(importance.has_oob);
  ASSERT_EQ(importance.per_feature.size(), brute.size());
  ASSERT_GE(brute.size(), 2u) << "a tree that splits on several features";
  for (std::size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(importance.per_feature[k].first, brute[k].first);
    // Losses are summed in another order: 0/1 sums are exact, squares not.
    EXPECT_NEAR(importance.per_feature[k].second, brute[k].second, regression ? 1e-12 : 0.0)
        << "feature " << brute[k].first;
  }
}

TEST(TreePermutationImportance, MatchesBruteForceForClassification) {
  for (std::uint64_t seed : {1, 2, 3}) ExpectMatchesBruteForce(false, seed);
}

TEST(TreePermutationImportance, MatchesBruteForceForRegression) {
  for (std::uint64_t seed : {4, 5, 6}) ExpectMatchesBruteForce(true, seed);
}

TEST(TreePermutationImportance, SaysSoWhenNoRowIsOutOfBag) {
  Fixture f = MakeFixture(false, 7);
  std::fill(f.counts.begin(), f.counts.end(), 1u);
  const ImportanceData data{f.binned, f.row_bins, f.labels, f.targets, false};
  TreeRng rng(8);
  const TreeImportance importance = TreePermutationImportance(data, f.grown, f.counts, rng);
  EXPECT_FALSE(importance.has_oob);
  EXPECT_TRUE(importance.per_feature.empty());
}

}  // namespace
}  // namespace agpush::learning::internal
