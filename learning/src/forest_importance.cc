// Permutation importance: for each feature a tree splits on, the increase of
// the tree's mean OOB loss when the feature's values are permuted among its
// OOB rows. A row's prediction can change only if its path meets a node of
// that feature, so only those rows are re-routed, from the first such node;
// the permuted values they need are the first entries of a partial
// Fisher-Yates shuffle of the OOB rows (which is how a uniformly random
// permutation looks on any fixed set of positions), drawn feature by feature
// in ascending order. Rows are routed by their bins (node_bins, see
// BinAlignedThreshold), which is exact, through row_bins (the bins
// row-major, n × d): a row's walks then share a few cache lines.

#include "forest_importance.h"

#include <numeric>

namespace agpush::learning::internal {
namespace {

// The losses of a row at a leaf node, as loss(row, leaf).
struct SquaredError {
  SquaredError(const ImportanceData& data, const Tree& tree) : targets(data.targets), tree(tree) {}
  double operator()(std::size_t row, std::uint32_t leaf) const {
    const double error = targets[static_cast<Eigen::Index>(row)] - tree.values[tree.nodes[leaf].child];
    return error * error;
  }
  const Eigen::VectorXd& targets;
  const Tree& tree;
};

struct Misclassification {
  Misclassification(const ImportanceData& data, const Tree& tree) : labels(data.labels), tree(tree) {}
  double operator()(std::size_t row, std::uint32_t leaf) const {
    return static_cast<int>(tree.nodes[leaf].child) == labels[row] ? 0.0 : 1.0;
  }
  const std::vector<int>& labels;
  const Tree& tree;
};

// An OOB row's path meeting a feature: (feature, OOB position, first node of
// that feature on the path).
struct Visit {
  std::uint32_t feature, position, node;
};

// A tree's OOB rows and, once, their paths.
struct OobPaths {
  std::vector<std::uint32_t> rows;     // ascending
  std::vector<Visit> visits;           // in row order
  std::vector<double> base_loss;       // per OOB position, unpermuted
  std::vector<std::uint8_t> permuted;  // per visit: the bin of its feature that the permutation gives it
};

// The visits grouped by feature (a stable counting sort): feature f's are
// order[start[f], start[f + 1]).
struct VisitsByFeature {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> order;
};

std::vector<std::uint32_t> OobRows(const std::vector<std::uint32_t>& counts) {
  std::vector<std::uint32_t> oob;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] == 0) oob.push_back(static_cast<std::uint32_t>(i));
  }
  return oob;
}

// Walks each OOB row down the tree once, recording its visits and its loss.
template <typename Loss>
void TracePaths(const ImportanceData& data, const GrownTree& grown, const Loss& loss, OobPaths* paths) {
  const std::size_t d = static_cast<std::size_t>(data.binned.cols);
  const Node* nodes = grown.tree.nodes.data();
  const std::uint8_t* split_bin = grown.node_bins.data();
  const std::uint32_t n_oob = static_cast<std::uint32_t>(paths->rows.size());
  paths->base_loss.resize(n_oob);
  std::vector<std::uint32_t> seen(d, kLeaf);
  for (std::uint32_t k = 0; k < n_oob; ++k) {
    const std::uint8_t* x = data.row_bins.data() + paths->rows[k] * d;
    std::uint32_t u = 0;
    while (nodes[u].feature != kLeaf) {
      const Node& node = nodes[u];
      if (seen[node.feature] != k) {
        seen[node.feature] = k;
        paths->visits.push_back(Visit{node.feature, k, u});
      }
      u = node.child + (x[node.feature] > split_bin[u] ? 1u : 0u);
    }
    paths->base_loss[k] = loss(paths->rows[k], u);
  }
}

VisitsByFeature GroupByFeature(const std::vector<Visit>& visits, std::size_t d) {
  VisitsByFeature groups;
  groups.start.assign(d + 1, 0);
  for (const Visit& v : visits) ++groups.start[v.feature + 1];
  for (std::size_t f = 0; f < d; ++f) groups.start[f + 1] += groups.start[f];
  groups.order.resize(visits.size());
  std::vector<std::uint32_t> next(groups.start.begin(), groups.start.end() - 1);
  for (std::uint32_t i = 0; i < visits.size(); ++i) groups.order[next[visits[i].feature]++] = i;
  return groups;
}

// The permuted bin of each visit, feature by feature, its column read from
// the column-major bins.
void DrawPermutedBins(const BinnedMatrix& binned, const VisitsByFeature& groups, TreeRng& rng, OobPaths* paths) {
  const std::uint32_t n_oob = static_cast<std::uint32_t>(paths->rows.size());
  paths->permuted.resize(paths->visits.size());
  std::vector<std::uint32_t> donors(n_oob);
  std::iota(donors.begin(), donors.end(), 0u);
  std::vector<std::uint32_t> swaps;
  for (std::size_t f = 0; f + 1 < groups.start.size(); ++f) {
    const std::uint8_t* column = binned.Column(static_cast<int>(f));
    swaps.clear();
    for (std::uint32_t i = 0; i < groups.start[f + 1] - groups.start[f]; ++i) {
      const std::uint32_t j = i + rng.Below(n_oob - i);
      std::swap(donors[i], donors[j]);
      swaps.push_back(j);
      paths->permuted[groups.order[groups.start[f] + i]] = column[paths->rows[donors[i]]];
    }
    for (std::size_t i = swaps.size(); i-- > 0;) std::swap(donors[i], donors[swaps[i]]);  // back to identity
  }
}

// A node as the re-routing reads it: 12 bytes, its bin threshold inline.
struct BinNode {
  std::uint32_t feature, child, bin;
};

std::vector<BinNode> BinNodes(const GrownTree& grown) {
  const std::vector<Node>& nodes = grown.tree.nodes;
  std::vector<BinNode> bin_nodes(nodes.size());
  for (std::size_t u = 0; u < nodes.size(); ++u) {
    bin_nodes[u] = BinNode{nodes[u].feature, nodes[u].child, grown.node_bins[u]};
  }
  return bin_nodes;
}

// Re-routes every visit from its node with its feature permuted and sums,
// per feature, the change of loss. In row order, so each row's bins stay in
// cache, eight walks at a time: a walk is a chain of dependent loads, and
// interleaving independent chains hides their latency.
template <typename Loss>
std::vector<double> RerouteVisits(const ImportanceData& data, const GrownTree& grown, const OobPaths& paths,
                                  const Loss& loss) {
  const std::size_t d = static_cast<std::size_t>(data.binned.cols);
  const std::vector<BinNode> bin_nodes = BinNodes(grown);
  const std::vector<Visit>& visits = paths.visits;
  constexpr int kLanes = 8;
  struct Lane {
    std::uint32_t node, visit, feature;
    const std::uint8_t* x;
    std::uint8_t permuted;
  };
  Lane lanes[kLanes];
  std::vector<double> delta(d, 0.0);
  std::size_t next = 0;
  int active = 0;
  auto start_walk = [&](Lane& lane) {
    const Visit& v = visits[next];
    lane = Lane{v.node, static_cast<std::uint32_t>(next), v.feature, data.row_bins.data() + paths.rows[v.position] * d,
                paths.permuted[next]};
    ++next;
  };
  for (; active < kLanes && next < visits.size(); ++active) start_walk(lanes[active]);
  while (active > 0) {
    for (int l = 0; l < active;) {
      Lane& lane = lanes[l];
      const BinNode& node = bin_nodes[lane.node];
      if (node.feature != kLeaf) {
        const std::uint8_t b = node.feature == lane.feature ? lane.permuted : lane.x[node.feature];
        lane.node = node.child + (b > node.bin ? 1u : 0u);
        ++l;
        continue;
      }
      const Visit& v = visits[lane.visit];
      delta[v.feature] += loss(paths.rows[v.position], lane.node) - paths.base_loss[v.position];
      if (next < visits.size()) {
        start_walk(lane);
        ++l;
      } else {
        lane = lanes[--active];  // this slot takes the last lane; revisit it
      }
    }
  }
  return delta;
}

template <typename Loss>
TreeImportance ImportanceWithLoss(const ImportanceData& data, const GrownTree& grown,
                                  const std::vector<std::uint32_t>& counts, TreeRng& rng) {
  const Loss loss(data, grown.tree);
  OobPaths paths;
  paths.rows = OobRows(counts);
  TreeImportance result;
  result.has_oob = !paths.rows.empty();
  if (!result.has_oob) return result;
  const std::size_t d = static_cast<std::size_t>(data.binned.cols);
  TracePaths(data, grown, loss, &paths);
  const VisitsByFeature groups = GroupByFeature(paths.visits, d);
  DrawPermutedBins(data.binned, groups, rng, &paths);
  const std::vector<double> delta = RerouteVisits(data, grown, paths, loss);
  const std::uint32_t n_oob = static_cast<std::uint32_t>(paths.rows.size());
  for (std::size_t f = 0; f < d; ++f) {
    if (groups.start[f + 1] > groups.start[f]) result.per_feature.emplace_back(static_cast<int>(f), delta[f] / n_oob);
  }
  return result;
}

}  // namespace

TreeImportance TreePermutationImportance(const ImportanceData& data, const GrownTree& grown,
                                         const std::vector<std::uint32_t>& counts, TreeRng& rng) {
  if (data.regression) return ImportanceWithLoss<SquaredError>(data, grown, counts, rng);
  return ImportanceWithLoss<Misclassification>(data, grown, counts, rng);
}

}  // namespace agpush::learning::internal
