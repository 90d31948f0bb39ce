// The agpush forest as a model: prediction, statistics and the payload of
// its model file. Training is in the stage files forest_binning.cc,
// forest_split.cc, forest_grow.cc, forest_importance.cc and forest_train.cc.

#include "agpush_forest.h"

#include "agpush/base/check.h"
#include "agpush/base/parallel.h"
#include "forest_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace agpush::learning::internal {
namespace {

class AgpushModel final : public ForestModel {
 public:
  explicit AgpushModel(AgpushModelParts parts)
      : task_(parts.task),
        n_features_(parts.n_features),
        n_classes_(parts.n_classes),
        threads_(parts.threads),
        trees_(std::move(parts.trees)),
        permutation_(std::move(parts.permutation)),
        impurity_(std::move(parts.impurity)) {}

  Eigen::MatrixXd PredictProba(const Eigen::MatrixXf& X) const override {
    AGPUSH_DEMAND(task_ == ForestTask::kClassification);
    Eigen::MatrixXd proba = Eigen::MatrixXd::Zero(X.rows(), n_classes_);
    const double trees = static_cast<double>(trees_.size());
    ForEachRowBlock(X, [&](const float* rows, std::size_t row_stride, Eigen::Index first, Eigen::Index count) {
      std::vector<int> votes(static_cast<std::size_t>(count) * n_classes_, 0);
      for (const Tree& tree : trees_) {
        const Node* nodes = tree.nodes.data();
        for (Eigen::Index r = 0; r < count; ++r) {
          const std::uint32_t leaf = LeafOfRow(nodes, rows + r * row_stride);
          ++votes[r * n_classes_ + nodes[leaf].child];
        }
      }
      for (Eigen::Index r = 0; r < count; ++r) {
        for (int c = 0; c < n_classes_; ++c) proba(first + r, c) = votes[r * n_classes_ + c] / trees;
      }
    });
    return proba;
  }

  Eigen::VectorXd PredictValue(const Eigen::MatrixXf& X) const override {
    AGPUSH_DEMAND(task_ == ForestTask::kRegression);
    Eigen::VectorXd value(X.rows());
    const double trees = static_cast<double>(trees_.size());
    ForEachRowBlock(X, [&](const float* rows, std::size_t row_stride, Eigen::Index first, Eigen::Index count) {
      std::vector<double> sums(static_cast<std::size_t>(count), 0.0);
      for (const Tree& tree : trees_) {  // in tree order, so sums are bit-identical
        const Node* nodes = tree.nodes.data();
        for (Eigen::Index r = 0; r < count; ++r) {
          sums[r] += tree.values[nodes[LeafOfRow(nodes, rows + r * row_stride)].child];
        }
      }
      for (Eigen::Index r = 0; r < count; ++r) value[first + r] = sums[r] / trees;
    });
    return value;
  }

  Eigen::VectorXf VariableImportance(ImportanceKind kind) const override {
    switch (kind) {
      case ImportanceKind::kPermutation:
        return permutation_;
      case ImportanceKind::kImpurity:
        return impurity_;
    }
    throw std::invalid_argument("unknown importance kind " + std::to_string(static_cast<int>(kind)));
  }

  ForestStats Stats() const override {
    ForestStats stats;
    stats.trees = static_cast<int>(trees_.size());
    std::vector<std::pair<std::uint32_t, int>> stack;
    for (const Tree& tree : trees_) {
      stats.nodes += static_cast<long long>(tree.nodes.size());
      stack.emplace_back(0, 0);
      while (!stack.empty()) {
        const auto [u, depth] = stack.back();
        stack.pop_back();
        stats.max_depth = std::max(stats.max_depth, depth);
        if (tree.nodes[u].feature == kLeaf) continue;
        stack.emplace_back(tree.nodes[u].child, depth + 1);
        stack.emplace_back(tree.nodes[u].child + 1, depth + 1);
      }
    }
    return stats;
  }

  std::string Serialize() const override {
    ByteWriter out;
    out.PutU32(static_cast<std::uint32_t>(trees_.size()));
    for (const Tree& tree : trees_) {
      out.PutU32(static_cast<std::uint32_t>(tree.nodes.size()));
      for (const Node& node : tree.nodes) {
        out.PutF32(node.threshold);
        out.PutU32(node.feature);
        out.PutU32(node.child);
      }
      out.PutU32(static_cast<std::uint32_t>(tree.values.size()));
      for (double v : tree.values) out.PutF64(v);
    }
    const bool importance = permutation_.size() > 0;
    out.PutU8(importance ? 1 : 0);
    if (importance) {
      for (Eigen::Index j = 0; j < n_features_; ++j) out.PutF32(permutation_[j]);
      for (Eigen::Index j = 0; j < n_features_; ++j) out.PutF32(impurity_[j]);
    }
    return out.bytes();
  }

  const std::vector<Tree>& trees() const { return trees_; }

 private:
  static constexpr Eigen::Index kBlockRows = 64;

  static std::uint32_t LeafOfRow(const Node* nodes, const float* x) {
    std::uint32_t u = 0;
    while (nodes[u].feature != kLeaf) {
      const Node& node = nodes[u];
      u = node.child + (x[node.feature] > node.threshold ? 1u : 0u);
    }
    return u;
  }

  // Hands blocks of rows, copied row-major (each row's features contiguous,
  // so a path's reads stay in one cache-resident row), to fn in parallel;
  // each block's rows are written by one task only.
  template <typename Fn>
  void ForEachRowBlock(const Eigen::MatrixXf& X, const Fn& fn) const {
    const Eigen::Index n = X.rows();
    const int blocks = static_cast<int>((n + kBlockRows - 1) / kBlockRows);
    const std::size_t d = static_cast<std::size_t>(X.cols());
    base::ParallelFor(blocks, base::ResolveJobs(threads_, blocks), [&](std::int64_t b) {
      const Eigen::Index first = b * kBlockRows;
      const Eigen::Index count = std::min(kBlockRows, n - first);
      std::vector<float> rows(static_cast<std::size_t>(count) * d);
      for (std::size_t f = 0; f < d; ++f) {
        const float* column = X.data() + f * static_cast<std::size_t>(n) + first;
        for (Eigen::Index r = 0; r < count; ++r) rows[r * d + f] = column[r];
      }
      fn(rows.data(), d, first, count);
    });
  }

  ForestTask task_;
  int n_features_;
  int n_classes_;
  int threads_;
  std::vector<Tree> trees_;
  Eigen::VectorXf permutation_;  // empty when not computed
  Eigen::VectorXf impurity_;
};

}  // namespace

std::unique_ptr<ForestModel> MakeAgpushModel(AgpushModelParts parts) {
  return std::make_unique<AgpushModel>(std::move(parts));
}

const std::vector<Tree>* AgpushTrees(const ForestModel& model) {
  const auto* agpush = dynamic_cast<const AgpushModel*>(&model);
  return agpush ? &agpush->trees() : nullptr;
}

std::unique_ptr<ForestModel> ParseAgpush(const std::string& bytes, ForestTask task, int n_features, int n_classes,
                                         int threads) {
  ByteReader in(bytes, "agpush forest");
  const std::uint32_t n_trees = in.GetU32();
  if (n_trees == 0) throw std::runtime_error("agpush forest: no trees");
  std::vector<Tree> trees;
  for (std::uint32_t t = 0; t < n_trees; ++t) {
    const std::string where = "agpush forest: tree " + std::to_string(t);
    Tree tree;
    const std::uint32_t n_nodes = in.GetCount(12, where + " nodes");
    if (n_nodes == 0) throw std::runtime_error(where + " has no nodes");
    tree.nodes.resize(n_nodes);
    for (Node& node : tree.nodes) {
      node.threshold = in.GetF32();
      node.feature = in.GetU32();
      node.child = in.GetU32();
    }
    const std::uint32_t n_values = in.GetCount(8, where + " values");
    tree.values.resize(n_values);
    for (double& v : tree.values) v = in.GetF64();
    // Every index in range and children after their parent: a tree that
    // passed the checksum but is wrong still cannot loop or read outside.
    for (std::uint32_t u = 0; u < n_nodes; ++u) {
      const Node& node = tree.nodes[u];
      const std::string at = where + " node " + std::to_string(u);
      if (node.feature == kLeaf) {
        const std::uint32_t limit =
            task == ForestTask::kClassification ? static_cast<std::uint32_t>(n_classes) : n_values;
        if (node.child >= limit)
          throw std::runtime_error(at + ": leaf value " + std::to_string(node.child) + " out of range");
        continue;
      }
      if (node.feature >= static_cast<std::uint32_t>(n_features)) {
        throw std::runtime_error(at + ": feature " + std::to_string(node.feature) + " out of range");
      }
      if (!std::isfinite(node.threshold)) throw std::runtime_error(at + ": threshold is not finite");
      if (node.child <= u || node.child >= n_nodes - 1) {
        throw std::runtime_error(at + ": child " + std::to_string(node.child) + " out of range");
      }
    }
    trees.push_back(std::move(tree));
  }
  AgpushModelParts parts{task, n_features, n_classes, threads, std::move(trees), {}, {}};
  if (in.GetU8() != 0) {
    parts.permutation.resize(n_features);
    parts.impurity.resize(n_features);
    for (int j = 0; j < n_features; ++j) parts.permutation[j] = in.GetF32();
    for (int j = 0; j < n_features; ++j) parts.impurity[j] = in.GetF32();
  }
  in.ExpectEnd();
  return MakeAgpushModel(std::move(parts));
}

}  // namespace agpush::learning::internal
