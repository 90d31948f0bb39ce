// GrowTree (learning/src/forest_grow.h) on small matrices: leaves against
// the rows they hold, and split thresholds against the bins they stand for.

#include "forest_grow.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace agpush::learning::internal {
namespace {

float Uniform(std::mt19937_64& rng) { return static_cast<float>(rng() >> 40) / static_cast<float>(1 << 24); }

// n rows of d continuous features (more than kMaxBins distinct values, so
// the bins are quantiles); the label depends on the first two features.
struct Data {
  Eigen::MatrixXf X;
  std::vector<int> labels;
  Eigen::VectorXd targets;
};

Data MakeData(int n, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Data data{Eigen::MatrixXf(n, d), std::vector<int>(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) data.X(i, j) = Uniform(rng);
    data.labels[i] = (data.X(i, 0) > 0.5f ? 1 : 0) + (data.X(i, 1) > 0.3f ? 1 : 0);
    data.targets[i] = 2.0 * data.X(i, 0) + (data.X(i, 1) > 0.5f ? 1.0 : 0.0);
  }
  return data;
}

std::vector<Sample> AllRows(const std::vector<int>& labels, bool regression) {
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    AppendSample(&samples, static_cast<std::uint32_t>(i), static_cast<std::uint16_t>(regression ? 0 : labels[i]),
                 1 + static_cast<std::uint32_t>(i % 3));
  }
  return samples;
}

// The leaf a row of X reaches through the float thresholds, as prediction
// walks it.
std::uint32_t LeafOf(const Tree& tree, const Eigen::MatrixXf& X, int row) {
  std::uint32_t u = 0;
  while (tree.nodes[u].feature != kLeaf) {
    const Node& node = tree.nodes[u];
    u = node.child + (X(row, static_cast<int>(node.feature)) > node.threshold ? 1u : 0u);
  }
  return u;
}

TEST(GrowTree, GrowsPureLeavesThatHoldEachRowsLabel) {
  const Data data = MakeData(400, 4, 3);
  const BinnedMatrix binned = BinFeatures(data.X, 1);
  GrowParams params;
  params.mtry = 2;
  params.n_classes = 3;
  TreeRng rng(11);
  const GrownTree grown = GrowTree(binned, params, AllRows(data.labels, false), rng);
  for (int i = 0; i < data.X.rows(); ++i) {
    EXPECT_EQ(grown.tree.nodes[LeafOf(grown.tree, data.X, i)].child, static_cast<std::uint32_t>(data.labels[i]))
        << "row " << i;
  }
}

TEST(GrowTree, SplitsEveryTrainingRowByItsBinAsByItsValue) {
  const Data data = MakeData(600, 3, 4);
  const BinnedMatrix binned = BinFeatures(data.X, 1);
  GrowParams params;
  params.mtry = 1;
  params.n_classes = 3;
  TreeRng rng(12);
  // Half the rows in the bag: the others must be routed the same way too.
  std::vector<Sample> samples;
  for (std::uint32_t i = 0; i < 600; i += 2) AppendSample(&samples, i, static_cast<std::uint16_t>(data.labels[i]), 1);
  const GrownTree grown = GrowTree(binned, params, samples, rng);
  ASSERT_EQ(grown.node_bins.size(), grown.tree.nodes.size());
  int splits = 0;
  for (std::size_t u = 0; u < grown.tree.nodes.size(); ++u) {
    const Node& node = grown.tree.nodes[u];
    if (node.feature == kLeaf) continue;
    ++splits;
    EXPECT_GT(node.child, u) << "children come after their parent";
    const int f = static_cast<int>(node.feature);
    for (int i = 0; i < data.X.rows(); ++i) {
      ASSERT_EQ(data.X(i, f) <= node.threshold, binned.Column(f)[i] <= grown.node_bins[u])
          << "node " << u << " row " << i;
    }
  }
  EXPECT_GT(splits, 1);
  ASSERT_EQ(grown.impurity.size(), static_cast<std::size_t>(splits)) << "one impurity decrease per split";
  for (const auto& [feature, decrease] : grown.impurity) {
    EXPECT_GE(decrease, 0.0);
    EXPECT_LT(feature, 3);
  }
}

TEST(GrowTree, RegressionLeavesHoldTheWeightedMeanOfTheirRows) {
  const Data data = MakeData(300, 2, 5);
  const BinnedMatrix binned = BinFeatures(data.X, 1);
  GrowParams params;
  params.mtry = 2;
  params.max_depth = 2;
  params.targets = data.targets.data();
  TreeRng rng(13);
  const std::vector<Sample> samples = AllRows(data.labels, true);
  const GrownTree grown = GrowTree(binned, params, samples, rng);
  const std::size_t leaves = grown.tree.values.size();
  ASSERT_EQ(leaves, 4u) << "depth 2 on a continuous target";
  std::vector<double> sum(leaves, 0.0), weight(leaves, 0.0);
  for (const Sample& s : samples) {
    const std::uint32_t value = grown.tree.nodes[LeafOf(grown.tree, data.X, static_cast<int>(s.row))].child;
    sum[value] += s.weight * data.targets[s.row];
    weight[value] += s.weight;
  }
  for (std::size_t v = 0; v < leaves; ++v) EXPECT_NEAR(grown.tree.values[v], sum[v] / weight[v], 1e-12) << "leaf " << v;
}

TEST(GrowTree, StopsAtTheDepthAndNodeSizeLimits) {
  const Data data = MakeData(200, 3, 6);
  const BinnedMatrix binned = BinFeatures(data.X, 1);
  GrowParams params;
  params.mtry = 3;
  params.n_classes = 3;
  params.max_depth = 1;
  TreeRng rng(14);
  EXPECT_EQ(GrowTree(binned, params, AllRows(data.labels, false), rng).tree.nodes.size(), 3u);
  params.max_depth = 0;
  params.min_samples_per_node = 1000000;  // more than the root's weight
  EXPECT_EQ(GrowTree(binned, params, AllRows(data.labels, false), rng).tree.nodes.size(), 1u);
}

}  // namespace
}  // namespace agpush::learning::internal
