// Growing: depth-first, one node at a time, each node's rows a contiguous
// range of the tree's samples (agpush_forest.h says why).

#include "forest_grow.h"

#include <algorithm>
#include <numeric>
#include <type_traits>

namespace agpush::learning::internal {
namespace {

// A node waiting to be grown, with its rows samples[begin, end).
struct Pending {
  std::uint32_t node, begin, end;
  int depth;
};

// What the steps of one tree's growth share.
template <typename Kernel>
struct Growth {
  const BinnedMatrix& binned;
  const GrowParams& params;
  Kernel& kernel;
  TreeRng& rng;
  std::vector<int> features;       // a permutation of 0..d-1, reshuffled in part at each node
  std::vector<Sample> right_side;  // the partition's buffer
};

// The best split of the node whose rows are s[0, m) (the kernel has begun
// it), or one not found if the node is to be a leaf.
template <typename Kernel>
Split FindSplit(Growth<Kernel>& growth, Sample* s, std::size_t m, int depth) {
  const GrowParams& params = growth.params;
  Kernel& kernel = growth.kernel;
  Split best;
  const bool splittable = m > 1 && !kernel.Pure() && kernel.Weight() >= params.min_samples_per_node &&
                          (params.max_depth == 0 || depth < params.max_depth);
  if (!splittable) return best;
  // mtry features without replacement (a partial Fisher-Yates shuffle of
  // `features`, which stays a permutation between nodes); as in
  // scikit-learn, drawing goes on past mtry until one feature is not
  // constant on the node, so a node is a leaf only if it cannot be split.
  std::vector<int>& features = growth.features;
  const int d = growth.binned.cols;
  bool any = false;
  for (int k = 0; k < d && (k < params.mtry || !any); ++k) {
    std::swap(features[k], features[k + growth.rng.Below(static_cast<std::uint32_t>(d - k))]);
    const int f = features[k];
    any = kernel.Evaluate(growth.binned.Column(f), s, m, f, &best) || any;
  }
  return best;
}

// Stable partition of s[0, m): the rows with bin <= split_bin keep their
// order in place, the others go through `buffer` after them. Returns the
// number on the left.
std::size_t PartitionStable(const std::uint8_t* col, unsigned split_bin, Sample* s, std::size_t m,
                            std::vector<Sample>& buffer) {
  std::size_t n_left = 0, n_right = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const Sample sample = s[k];
    if (col[sample.row] <= split_bin) {
      s[n_left++] = sample;
    } else {
      buffer[n_right++] = sample;
    }
  }
  std::copy(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n_right), s + n_left);
  return n_left;
}

// Makes node `u` the split `best` and appends its two children; returns the
// left one.
std::uint32_t AddSplit(const BinnedMatrix& binned, const Split& best, std::uint32_t u, GrownTree* grown) {
  std::vector<Node>& nodes = grown->tree.nodes;
  const std::uint32_t left = static_cast<std::uint32_t>(nodes.size());
  nodes.resize(nodes.size() + 2);
  grown->node_bins.resize(nodes.size());
  Node& node = nodes[u];
  node.feature = static_cast<std::uint32_t>(best.feature);
  int bin_threshold = 0;
  node.threshold = BinAlignedThreshold(binned.features[best.feature], best.bin, best.next_bin, &bin_threshold);
  grown->node_bins[u] = static_cast<std::uint8_t>(bin_threshold);
  node.child = left;
  return left;
}

template <typename Kernel>
void GrowWith(Growth<Kernel>& growth, std::vector<Sample>& samples, GrownTree* grown) {
  Tree& tree = grown->tree;
  tree.nodes.assign(1, Node{});
  grown->node_bins.assign(1, 0);
  std::vector<Pending> stack;
  stack.push_back(Pending{0, 0, static_cast<std::uint32_t>(samples.size()), 0});
  while (!stack.empty()) {
    const Pending task = stack.back();
    stack.pop_back();
    Sample* s = samples.data() + task.begin;
    const std::size_t m = task.end - task.begin;
    growth.kernel.BeginNode(s, m);
    const Split best = FindSplit(growth, s, m, task.depth);
    if (!best.found) {
      tree.nodes[task.node].feature = kLeaf;
      tree.nodes[task.node].child = growth.kernel.Leaf(&tree);
      continue;
    }
    grown->impurity.emplace_back(best.feature, std::max(0.0, best.score - growth.kernel.ParentScore()));
    const std::size_t n_left = PartitionStable(growth.binned.Column(best.feature), static_cast<unsigned>(best.bin),
                                               s, m, growth.right_side);
    const std::uint32_t left = AddSplit(growth.binned, best, task.node, grown);
    const std::uint32_t middle = task.begin + static_cast<std::uint32_t>(n_left);
    stack.push_back(Pending{left + 1, middle, task.end, task.depth + 1});
    stack.push_back(Pending{left, task.begin, middle, task.depth + 1});
  }
}

}  // namespace

GrownTree GrowTree(const BinnedMatrix& binned, const GrowParams& params, std::vector<Sample> samples, TreeRng& rng) {
  GrownTree grown;
  auto grow = [&](auto& kernel) {
    using Kernel = std::remove_reference_t<decltype(kernel)>;
    Growth<Kernel> growth{binned, params, kernel, rng, std::vector<int>(binned.cols),
                          std::vector<Sample>(samples.size())};
    std::iota(growth.features.begin(), growth.features.end(), 0);
    GrowWith(growth, samples, &grown);
  };
  if (params.n_classes == 0) {
    RegressionKernel kernel(params.targets);
    grow(kernel);
  } else {
    WithClassKernel(params.n_classes, grow);
  }
  return grown;
}

}  // namespace agpush::learning::internal
