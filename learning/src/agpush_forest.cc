#include "agpush_forest.h"
#include "agpush/base/check.h"

#include "agpush/base/parallel.h"
#include "agpush/learning/seeding.h"
#include "forest_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace agpush::learning::internal {
namespace {

// Per-tree random numbers: a splitmix64 stream, cheap to seed per tree.
using TreeRng = base::SplitMixStream;

// One in-bag row of a tree with its bootstrap count. 8 bytes, so a split's
// stable partition moves little.
struct Sample {
  std::uint32_t row;
  std::uint16_t label;   // classification only
  std::uint16_t weight;  // >= 1; a count above 65535 is split over entries
};

void AppendSample(std::vector<Sample>* samples, std::uint32_t row, std::uint16_t label, std::uint32_t count) {
  while (count > 0) {
    const std::uint32_t w = std::min<std::uint32_t>(count, 65535u);
    samples->push_back(Sample{row, label, static_cast<std::uint16_t>(w)});
    count -= w;
  }
}

// Whether the 256-bit mask has at most one bit set.
inline bool AtMostOneBit(const std::uint64_t mask[4]) {
  int words = 0;
  bool single = true;
  for (int w = 0; w < 4; ++w) {
    words += mask[w] != 0;
    single = single && (mask[w] & (mask[w] - 1)) == 0;
  }
  return words == 0 || (words == 1 && single);
}

// Calls visit(bin) for every set bit of the 256-bit mask, ascending.
template <typename Visit>
inline void ForEachBin(const std::uint64_t mask[4], Visit&& visit) {
  for (int w = 0; w < 4; ++w) {
    std::uint64_t bits = mask[w];
    while (bits != 0) {
      visit(w * 64 + __builtin_ctzll(bits));
      bits &= bits - 1;
    }
  }
}

// Gini splits: class weights per bin. The squares A = Σ L_c² and
// B = Σ R_c² of the class weights left and right of a threshold are updated
// in exact integers as bins move left; score = A/n_L + B/n_R. A bin holding a
// single row (the common case in small nodes of continuous features) moves in
// O(1) through the row's class; other bins loop over the classes.
// kClasses > 0 fixes the class count at compile time (the loops unroll); 0
// takes it from the constructor.
template <int kClasses>
class ClassKernel {
 public:
  explicit ClassKernel(int n_classes)
      : classes_(kClasses > 0 ? kClasses : n_classes),
        hist_(static_cast<std::size_t>(kMaxBins) * classes_, 0),
        total_(classes_, 0),
        left_(classes_, 0) {}

  void BeginNode(const Sample* s, std::size_t m) {
    const int n_classes = Classes();
    std::fill(total_.begin(), total_.end(), 0);
    weight_ = 0;
    total_squares_ = 0;
    for (std::size_t k = 0; k < m; ++k) total_[s[k].label] += s[k].weight;
    int present = 0;
    for (int c = 0; c < n_classes; ++c) {
      weight_ += total_[c];
      total_squares_ += total_[c] * total_[c];
      present += total_[c] > 0;
    }
    pure_ = present <= 1;
    parent_score_ = static_cast<double>(total_squares_) / static_cast<double>(weight_);
  }
  bool Pure() const { return pure_; }
  std::int64_t Weight() const { return weight_; }
  double ParentScore() const { return parent_score_; }

  // The most weighted class; ties to the lowest.
  std::uint32_t Leaf(Tree*) const {
    return static_cast<std::uint32_t>(std::max_element(total_.begin(), total_.end()) - total_.begin());
  }

  // Tries feature `feature` (bins `col`) on the node's rows; keeps the best
  // split of the node in *best (ties keep the earlier one). Returns false if
  // the rows all share one bin.
  bool Evaluate(const std::uint8_t* col, const Sample* s, std::size_t m, int feature, Split* best) {
    const int n_classes = Classes();
    std::uint64_t mask[4] = {0, 0, 0, 0};
    std::uint32_t* hist = hist_.data();
    std::uint32_t* count = count_;
    std::uint32_t* last = last_;
    for (std::size_t k = 0; k < m; ++k) {
      const unsigned bin = col[s[k].row];
      hist[bin * n_classes + s[k].label] += s[k].weight;
      ++count[bin];
      last[bin] = static_cast<std::uint32_t>(k);
      mask[bin >> 6] |= 1ULL << (bin & 63);
    }
    if (AtMostOneBit(mask)) {
      ForEachBin(mask, [&](int bin) {
        std::fill_n(hist + bin * n_classes, n_classes, 0u);
        count[bin] = 0;
      });
      return false;
    }
    std::int64_t* left = left_.data();
    const std::int64_t* total = total_.data();
    std::fill_n(left, n_classes, 0);
    std::int64_t n_left = 0, left_squares = 0, right_squares = total_squares_;
    int previous = -1;
    ForEachBin(mask, [&](int bin) {
      if (previous >= 0) {
        // Split between `previous` (left) and `bin` (right): score =
        // numerator / denominator, compared by cross-multiplying (no
        // division in the loop).
        const double n_l = static_cast<double>(n_left), n_r = static_cast<double>(weight_ - n_left);
        const double numerator = static_cast<double>(left_squares) * n_r + static_cast<double>(right_squares) * n_l;
        const double denominator = n_l * n_r;
        if (!best->found || numerator * best_denominator_ > best_numerator_ * denominator) {
          best_numerator_ = numerator;
          best_denominator_ = denominator;
          best->found = true;
          best->score = numerator / denominator;
          best->feature = feature;
          best->bin = previous;
          best->next_bin = bin;
        }
      }
      std::uint32_t* h = hist + bin * n_classes;
      if (count[bin] == 1) {
        const Sample& only = s[last[bin]];
        const int c = only.label;
        const std::int64_t a = only.weight, l = left[c], r = total[c] - l;
        left_squares += a * (2 * l + a);   // (l + a)² − l²
        right_squares += a * (a - 2 * r);  // (r − a)² − r²
        left[c] = l + a;
        n_left += a;
        h[c] = 0;
      } else {
        for (int c = 0; c < n_classes; ++c) {
          const std::int64_t a = h[c], l = left[c], r = total[c] - l;
          left_squares += a * (2 * l + a);
          right_squares += a * (a - 2 * r);
          left[c] = l + a;
          n_left += a;
          h[c] = 0;
        }
      }
      count[bin] = 0;
      previous = bin;
    });
    return true;
  }

 private:
  int Classes() const { return kClasses > 0 ? kClasses : classes_; }

  int classes_;
  std::vector<std::uint32_t> hist_;     // kMaxBins × classes, all 0 between calls
  std::uint32_t count_[kMaxBins] = {};  // rows per bin, all 0 between calls
  std::uint32_t last_[kMaxBins] = {};   // the last row seen in each bin
  std::vector<std::int64_t> total_;
  std::vector<std::int64_t> left_;
  std::int64_t weight_ = 0;
  std::int64_t total_squares_ = 0;
  double best_numerator_ = 0;  // the node's best score so far, as a fraction
  double best_denominator_ = 1;
  double parent_score_ = 0;
  bool pure_ = false;
};

// Calls fn(kernel) with a ClassKernel for n_classes, unrolled for 2..5.
template <typename Fn>
void WithClassKernel(int n_classes, const Fn& fn) {
  switch (n_classes) {
    case 2: {
      ClassKernel<2> kernel(2);
      fn(kernel);
      return;
    }
    case 3: {
      ClassKernel<3> kernel(3);
      fn(kernel);
      return;
    }
    case 4: {
      ClassKernel<4> kernel(4);
      fn(kernel);
      return;
    }
    case 5: {
      ClassKernel<5> kernel(5);
      fn(kernel);
      return;
    }
    default: {
      ClassKernel<0> kernel(n_classes);
      fn(kernel);
    }
  }
}

// Variance splits: weight and weighted target sum per bin.
class RegressionKernel {
 public:
  explicit RegressionKernel(const double* targets) : targets_(targets), weights_(kMaxBins, 0), sums_(kMaxBins, 0.0) {}

  void BeginNode(const Sample* s, std::size_t m) {
    weight_ = 0;
    sum_ = 0;
    pure_ = true;
    const double first = targets_[s[0].row];
    for (std::size_t k = 0; k < m; ++k) {
      const double y = targets_[s[k].row];
      weight_ += s[k].weight;
      sum_ += s[k].weight * y;
      pure_ = pure_ && y == first;
    }
    parent_score_ = sum_ * sum_ / static_cast<double>(weight_);
  }
  bool Pure() const { return pure_; }
  std::int64_t Weight() const { return weight_; }
  double ParentScore() const { return parent_score_; }

  std::uint32_t Leaf(Tree* tree) const {
    tree->values.push_back(sum_ / static_cast<double>(weight_));
    return static_cast<std::uint32_t>(tree->values.size() - 1);
  }

  bool Evaluate(const std::uint8_t* col, const Sample* s, std::size_t m, int feature, Split* best) {
    std::uint64_t mask[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < m; ++k) {
      const unsigned bin = col[s[k].row];
      weights_[bin] += s[k].weight;
      sums_[bin] += s[k].weight * targets_[s[k].row];
      mask[bin >> 6] |= 1ULL << (bin & 63);
    }
    if (AtMostOneBit(mask)) {
      ForEachBin(mask, [&](int bin) {
        weights_[bin] = 0;
        sums_[bin] = 0;
      });
      return false;
    }
    std::int64_t n_left = 0;
    double sum_left = 0;
    int previous = -1;
    ForEachBin(mask, [&](int bin) {
      if (previous >= 0) {
        const double sum_right = sum_ - sum_left;
        const double score = sum_left * sum_left / static_cast<double>(n_left) +
                             sum_right * sum_right / static_cast<double>(weight_ - n_left);
        if (!best->found || score > best->score) {
          best->found = true;
          best->score = score;
          best->feature = feature;
          best->bin = previous;
          best->next_bin = bin;
        }
      }
      n_left += weights_[bin];
      sum_left += sums_[bin];
      weights_[bin] = 0;
      sums_[bin] = 0;
      previous = bin;
    });
    return true;
  }

 private:
  const double* targets_;
  std::vector<std::uint32_t> weights_;
  std::vector<double> sums_;
  std::int64_t weight_ = 0;
  double sum_ = 0;
  double parent_score_ = 0;
  bool pure_ = false;
};

// The threshold of a split between bins `bin` and `next_bin` (the node's
// rows have no bin in between): the midpoint of the node's two neighbouring
// values, as scikit-learn and ranger place it, unless it falls inside an
// intermediate (quantile) bin, where it moves down to the gap below that bin.
// Then every training row, in the node or not, goes left exactly when its bin
// is <= *bin_threshold, so out-of-bag rows can be routed by their bins.
float BinAlignedThreshold(const FeatureBins& bins, int bin, int next_bin, int* bin_threshold) {
  const float middle = SplitThreshold(bins.upper[bin], bins.lower[next_bin]);
  // The last bin whose values are all <= middle.
  const int last = static_cast<int>(std::upper_bound(bins.upper.begin() + bin, bins.upper.begin() + next_bin, middle) -
                                    bins.upper.begin()) -
                   1;
  *bin_threshold = last;
  if (bins.lower[last + 1] > middle) return middle;
  return SplitThreshold(bins.upper[last], bins.lower[last + 1]);
}

struct GrowParams {
  int mtry = 1;
  int max_depth = 0;
  int min_samples_per_node = 1;
};

// Depth-first growth of one tree on `samples` (its in-bag rows). Appends to
// *impurity one (feature, weighted impurity decrease) per split.
template <typename Kernel>
void GrowTree(const BinnedMatrix& binned, const GrowParams& params, Kernel& kernel, TreeRng& rng,
              std::vector<Sample>& samples, Tree* tree, std::vector<std::uint8_t>* node_bins,
              std::vector<std::pair<int, double>>* impurity) {
  struct Pending {
    std::uint32_t node, begin, end;
    int depth;
  };
  const int d = binned.cols;
  std::vector<int> features(d);
  std::iota(features.begin(), features.end(), 0);
  std::vector<Sample> right_side(samples.size());
  std::vector<Pending> stack;
  tree->nodes.assign(1, Node{});
  node_bins->assign(1, 0);
  stack.push_back(Pending{0, 0, static_cast<std::uint32_t>(samples.size()), 0});
  while (!stack.empty()) {
    const Pending task = stack.back();
    stack.pop_back();
    Sample* s = samples.data() + task.begin;
    const std::size_t m = task.end - task.begin;
    kernel.BeginNode(s, m);
    Split best;
    const bool splittable = m > 1 && !kernel.Pure() && kernel.Weight() >= params.min_samples_per_node &&
                            (params.max_depth == 0 || task.depth < params.max_depth);
    if (splittable) {
      // mtry features without replacement (a partial Fisher-Yates shuffle of
      // `features`, which stays a permutation between nodes); as in
      // scikit-learn, drawing goes on past mtry until one feature is not
      // constant on the node, so a node is a leaf only if it cannot be split.
      bool any = false;
      for (int k = 0; k < d && (k < params.mtry || !any); ++k) {
        std::swap(features[k], features[k + rng.Below(static_cast<std::uint32_t>(d - k))]);
        const int f = features[k];
        any = kernel.Evaluate(binned.Column(f), s, m, f, &best) || any;
      }
    }
    if (!best.found) {
      tree->nodes[task.node].feature = kLeaf;
      tree->nodes[task.node].child = kernel.Leaf(tree);
      continue;
    }
    const FeatureBins& bins = binned.features[best.feature];
    impurity->emplace_back(best.feature, std::max(0.0, best.score - kernel.ParentScore()));
    // Stable partition: the left rows keep their order in place, the right
    // ones go through a buffer.
    const std::uint8_t* col = binned.Column(best.feature);
    const unsigned split_bin = static_cast<unsigned>(best.bin);
    std::size_t n_left = 0, n_right = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const Sample sample = s[k];
      if (col[sample.row] <= split_bin) {
        s[n_left++] = sample;
      } else {
        right_side[n_right++] = sample;
      }
    }
    std::copy(right_side.begin(), right_side.begin() + static_cast<std::ptrdiff_t>(n_right), s + n_left);
    const std::uint32_t left = static_cast<std::uint32_t>(tree->nodes.size());
    tree->nodes.resize(tree->nodes.size() + 2);
    node_bins->resize(tree->nodes.size());
    Node& node = tree->nodes[task.node];
    node.feature = static_cast<std::uint32_t>(best.feature);
    int bin_threshold = 0;
    node.threshold = BinAlignedThreshold(bins, best.bin, best.next_bin, &bin_threshold);
    (*node_bins)[task.node] = static_cast<std::uint8_t>(bin_threshold);
    node.child = left;
    const std::uint32_t middle = task.begin + static_cast<std::uint32_t>(n_left);
    stack.push_back(Pending{left + 1, middle, task.end, task.depth + 1});
    stack.push_back(Pending{left, task.begin, middle, task.depth + 1});
  }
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

// Breiman's permutation importance of one tree: for each feature the tree
// splits on, the increase of the tree's mean OOB loss when the feature's
// values are permuted among its OOB rows. A row's prediction can change only
// if its path meets a node of that feature, so only those rows are re-routed,
// from the first such node; the permuted values they need are the first
// entries of a partial Fisher-Yates shuffle of the OOB rows (which is how a
// uniformly random permutation looks on any fixed set of positions), drawn
// feature by feature in ascending order. Rows are routed by their bins
// (`node_bins`, see BinAlignedThreshold), which is exact, through `row_bins`
// (the bins row-major, n × d): a row's walks then share a few cache lines.
// `loss(row, leaf)` is the row's loss at a leaf node.
template <typename Loss>
std::vector<std::pair<int, double>> TreePermutationImportance(const Tree& tree,
                                                              const std::vector<std::uint8_t>& node_bins,
                                                              const BinnedMatrix& binned,
                                                              const std::vector<std::uint8_t>& row_bins,
                                                              const std::vector<std::uint32_t>& counts,
                                                              const Loss& loss, TreeRng& rng, bool* has_oob) {
  const std::size_t n = static_cast<std::size_t>(binned.rows);
  const std::size_t d = static_cast<std::size_t>(binned.cols);
  const Node* nodes = tree.nodes.data();
  const std::uint8_t* split_bin = node_bins.data();
  std::vector<std::uint32_t> oob;
  for (std::size_t i = 0; i < n; ++i) {
    if (counts[i] == 0) oob.push_back(static_cast<std::uint32_t>(i));
  }
  *has_oob = !oob.empty();
  if (oob.empty()) return {};
  const std::uint32_t n_oob = static_cast<std::uint32_t>(oob.size());

  // Each OOB row's path, once: (feature, OOB position, first node of that
  // feature on the path), in row order.
  struct Visit {
    std::uint32_t feature, position, node;
  };
  std::vector<Visit> visits;
  std::vector<double> base_loss(n_oob);
  std::vector<std::uint32_t> seen(d, kLeaf);
  for (std::uint32_t k = 0; k < n_oob; ++k) {
    const std::uint8_t* x = row_bins.data() + oob[k] * d;
    std::uint32_t u = 0;
    while (nodes[u].feature != kLeaf) {
      const Node& node = nodes[u];
      if (seen[node.feature] != k) {
        seen[node.feature] = k;
        visits.push_back(Visit{node.feature, k, u});
      }
      u = node.child + (x[node.feature] > split_bin[u] ? 1u : 0u);
    }
    base_loss[k] = loss(oob[k], u);
  }

  // The permuted value of each visit, feature by feature: the visits of a
  // feature by a stable counting sort, its column read from the
  // column-major bins.
  std::vector<std::uint32_t> start(d + 1, 0);
  for (const Visit& v : visits) ++start[v.feature + 1];
  for (std::size_t f = 0; f < d; ++f) start[f + 1] += start[f];
  std::vector<std::uint32_t> by_feature(visits.size());
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < visits.size(); ++i) by_feature[next[visits[i].feature]++] = i;
  }
  std::vector<std::uint8_t> permuted(visits.size());
  std::vector<std::uint32_t> donors(n_oob);
  std::iota(donors.begin(), donors.end(), 0u);
  std::vector<std::uint32_t> swaps;
  for (std::size_t f = 0; f < d; ++f) {
    const std::uint8_t* column = binned.Column(static_cast<int>(f));
    swaps.clear();
    for (std::uint32_t i = 0; i < start[f + 1] - start[f]; ++i) {
      const std::uint32_t j = i + rng.Below(n_oob - i);
      std::swap(donors[i], donors[j]);
      swaps.push_back(j);
      permuted[by_feature[start[f] + i]] = column[oob[donors[i]]];
    }
    for (std::size_t i = swaps.size(); i-- > 0;) std::swap(donors[i], donors[swaps[i]]);  // back to identity
  }

  // Re-route, in row order so each row's bins stay in cache, eight walks at
  // a time: a walk is a chain of dependent loads, and interleaving
  // independent chains hides their latency.
  struct BinNode {
    std::uint32_t feature, child, bin;
  };
  std::vector<BinNode> bin_nodes(tree.nodes.size());
  for (std::size_t u = 0; u < tree.nodes.size(); ++u) {
    bin_nodes[u] = BinNode{nodes[u].feature, nodes[u].child, split_bin[u]};
  }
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
    lane = Lane{v.node, static_cast<std::uint32_t>(next), v.feature, row_bins.data() + oob[v.position] * d,
                permuted[next]};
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
      delta[v.feature] += loss(oob[v.position], lane.node) - base_loss[v.position];
      if (next < visits.size()) {
        start_walk(lane);
        ++l;
      } else {
        lane = lanes[--active];  // this slot takes the last lane; revisit it
      }
    }
  }
  std::vector<std::pair<int, double>> importance;
  for (std::size_t f = 0; f < d; ++f) {
    if (start[f + 1] > start[f]) importance.emplace_back(static_cast<int>(f), delta[f] / n_oob);
  }
  return importance;
}

// What growing one tree gives.
struct TreeResult {
  Tree tree;
  std::vector<std::pair<int, double>> impurity;     // per feature split on, ascending
  std::vector<std::pair<int, double>> permutation;  // per feature split on, ascending
  bool has_oob = false;
};

class AgpushModel final : public ForestModel {
 public:
  AgpushModel(ForestTask task, int n_features, int n_classes, int threads, std::vector<Tree> trees,
              Eigen::VectorXf permutation, Eigen::VectorXf impurity)
      : task_(task),
        n_features_(n_features),
        n_classes_(n_classes),
        threads_(threads),
        trees_(std::move(trees)),
        permutation_(std::move(permutation)),
        impurity_(std::move(impurity)) {}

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

// An unsigned key with the order of the finite floats; -0 and +0 share one.
inline std::uint64_t FloatKey(float v) {
  if (v == 0) v = 0;
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  return (bits & 0x80000000u) != 0 ? ~bits : (bits | 0x80000000u);
}

inline float KeyFloat(std::uint32_t key) {
  const std::uint32_t bits = (key & 0x80000000u) != 0 ? (key & 0x7fffffffu) : ~key;
  float v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

// Sorts items (key << 32 | row) ascending. LSD radix sort on the key's four
// bytes, skipping bytes all items share; std::sort for small inputs.
void SortItems(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& buffer) {
  if (items.size() < 1024) {
    std::sort(items.begin(), items.end());
    return;
  }
  std::uint32_t counts[4][256] = {};
  for (std::uint64_t item : items) {
    for (int p = 0; p < 4; ++p) ++counts[p][(item >> (32 + 8 * p)) & 0xff];
  }
  buffer.resize(items.size());
  for (int p = 0; p < 4; ++p) {
    std::uint32_t* count = counts[p];
    if (count[(items[0] >> (32 + 8 * p)) & 0xff] == items.size()) continue;  // one digit value
    std::uint32_t offset = 0;
    for (int b = 0; b < 256; ++b) {
      const std::uint32_t c = count[b];
      count[b] = offset;
      offset += c;
    }
    for (std::uint64_t item : items) buffer[count[(item >> (32 + 8 * p)) & 0xff]++] = item;
    items.swap(buffer);
  }
}

// Bins one column (n values) into `out` and returns its bins.
FeatureBins BinColumn(const float* column, std::size_t n, std::uint8_t* out, std::vector<std::uint64_t>& items,
                      std::vector<std::uint64_t>& buffer) {
  items.resize(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = FloatKey(column[i]) << 32 | i;
  SortItems(items, buffer);
  auto key = [&](std::size_t i) { return static_cast<std::uint32_t>(items[i] >> 32); };
  auto row = [&](std::size_t i) { return static_cast<std::uint32_t>(items[i]); };
  std::size_t distinct = 1;
  for (std::size_t i = 1; i < n; ++i) distinct += key(i) != key(i - 1);
  FeatureBins bins;
  if (distinct <= static_cast<std::size_t>(kMaxBins)) {
    int bin = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0 || key(i) != key(i - 1)) {
        ++bin;
        bins.upper.push_back(KeyFloat(key(i)));
      }
      out[row(i)] = static_cast<std::uint8_t>(bin);
    }
    bins.lower = bins.upper;
    return bins;
  }
  std::vector<std::uint32_t> upper_keys;
  for (std::size_t k = 1; k <= static_cast<std::size_t>(kMaxBins); ++k) {
    const std::uint32_t edge = key((k * n + kMaxBins - 1) / kMaxBins - 1);  // the ceil(k n / 256)-th smallest
    if (upper_keys.empty() || edge > upper_keys.back()) upper_keys.push_back(edge);
  }
  std::size_t bin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) bins.lower.push_back(KeyFloat(key(i)));
    while (key(i) > upper_keys[bin]) {
      ++bin;
      bins.lower.push_back(KeyFloat(key(i)));
    }
    out[row(i)] = static_cast<std::uint8_t>(bin);
  }
  for (std::uint32_t k : upper_keys) bins.upper.push_back(KeyFloat(k));
  return bins;
}

std::unique_ptr<ForestModel> MakeModel(ForestTask task, int n_features, int n_classes, int threads,
                                       std::vector<Tree> trees, Eigen::VectorXf permutation, Eigen::VectorXf impurity) {
  return std::make_unique<AgpushModel>(task, n_features, n_classes, threads, std::move(trees), std::move(permutation),
                                       std::move(impurity));
}

}  // namespace

float SplitThreshold(float a, float b) {
  const float middle = static_cast<float>(0.5 * (static_cast<double>(a) + static_cast<double>(b)));
  return middle < b ? middle : a;
}

BinnedMatrix BinFeatures(const Eigen::MatrixXf& X, int jobs) {
  BinnedMatrix binned;
  binned.rows = static_cast<int>(X.rows());
  binned.cols = static_cast<int>(X.cols());
  const std::size_t n = static_cast<std::size_t>(X.rows());
  binned.bins.resize(n * static_cast<std::size_t>(X.cols()));
  binned.features.resize(static_cast<std::size_t>(X.cols()));
  const int workers = base::ResolveJobs(jobs, binned.cols);
  // Contiguous ranges of columns per task, so each reuses its buffers.
  const int tasks = std::min(binned.cols, workers * 8);
  base::ParallelFor(tasks, workers, [&](std::int64_t t) {
    std::vector<std::uint64_t> items, buffer;
    const int first = static_cast<int>(static_cast<long long>(binned.cols) * t / tasks);
    const int last = static_cast<int>(static_cast<long long>(binned.cols) * (t + 1) / tasks);
    for (int f = first; f < last; ++f) {
      binned.features[f] = BinColumn(X.data() + static_cast<std::size_t>(f) * n, n,
                                     binned.bins.data() + static_cast<std::size_t>(f) * n, items, buffer);
    }
  });
  return binned;
}


Split BestSplit(const BinnedMatrix& binned, const std::vector<int>& rows, const std::vector<int>& weights,
                const std::vector<int>& labels, const std::vector<double>& targets, int n_classes,
                const std::vector<int>& features) {
  std::vector<Sample> samples;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    AppendSample(&samples, static_cast<std::uint32_t>(rows[k]),
                 static_cast<std::uint16_t>(n_classes > 0 ? labels[rows[k]] : 0),
                 static_cast<std::uint32_t>(weights[k]));
  }
  Split best;
  auto run = [&](auto& kernel) {
    kernel.BeginNode(samples.data(), samples.size());
    for (int f : features) kernel.Evaluate(binned.Column(f), samples.data(), samples.size(), f, &best);
  };
  if (n_classes > 0) {
    WithClassKernel(n_classes, run);
  } else {
    RegressionKernel kernel(targets.data());
    run(kernel);
  }
  if (best.found) {
    int bin_threshold = 0;
    best.threshold = BinAlignedThreshold(binned.features[best.feature], best.bin, best.next_bin, &bin_threshold);
  }
  return best;
}

std::unique_ptr<ForestModel> TrainAgpush(const Eigen::MatrixXf& X, const std::vector<int>& labels,
                                         const Eigen::VectorXd& targets, const AgpushFitSettings& settings,
                                         std::uint64_t seed) {
  const bool regression = settings.task == ForestTask::kRegression;
  const std::size_t n = static_cast<std::size_t>(X.rows());
  const int d = static_cast<int>(X.cols());
  // ClassKernel's exact score comparison needs weights below 2^24.
  if (n >= (std::size_t{1} << 24)) {
    throw std::invalid_argument("agpush forest: at most 16777215 training rows, got " + std::to_string(n));
  }
  if (!regression && settings.n_classes > 65536) {
    throw std::invalid_argument("agpush forest: at most 65536 classes, got " + std::to_string(settings.n_classes));
  }
  const BinnedMatrix binned = BinFeatures(X, settings.threads);
  // Permutation importance walks out-of-bag rows through the bins; row-major,
  // a row's bins are contiguous (an extra n × d bytes, only with importance).
  std::vector<std::uint8_t> row_bins;
  if (settings.compute_importance) {
    row_bins.resize(binned.bins.size());
    for (std::size_t f = 0; f < static_cast<std::size_t>(d); ++f) {
      const std::uint8_t* column = binned.Column(static_cast<int>(f));
      for (std::size_t i = 0; i < n; ++i) row_bins[i * d + f] = column[i];
    }
  }
  GrowParams params;
  params.mtry = settings.mtry;
  params.max_depth = settings.max_depth;
  params.min_samples_per_node = settings.min_samples_per_node;

  std::vector<TreeResult> results(static_cast<std::size_t>(settings.trees));
  base::ParallelFor(settings.trees, base::ResolveJobs(settings.threads, settings.trees), [&](std::int64_t task) {
    const int t = static_cast<int>(task);
    TreeRng rng(TreeSeed(seed, t));
    std::vector<std::uint32_t> counts(n, 0);
    for (std::size_t i = 0; i < n; ++i) ++counts[rng.Below(static_cast<std::uint32_t>(n))];
    std::vector<Sample> samples;
    samples.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (counts[i] > 0) {
        AppendSample(&samples, static_cast<std::uint32_t>(i), static_cast<std::uint16_t>(regression ? 0 : labels[i]),
                     counts[i]);
      }
    }
    TreeResult& result = results[t];
    std::vector<std::pair<int, double>> impurity;
    std::vector<std::uint8_t> node_bins;
    if (regression) {
      RegressionKernel kernel(targets.data());
      GrowTree(binned, params, kernel, rng, samples, &result.tree, &node_bins, &impurity);
    } else {
      WithClassKernel(settings.n_classes, [&](auto& kernel) {
        GrowTree(binned, params, kernel, rng, samples, &result.tree, &node_bins, &impurity);
      });
    }
    if (!settings.compute_importance) return;
    // Drawn after the tree is grown, so importance does not change the trees.
    result.impurity = MergeByFeature(std::move(impurity));
    const Tree& tree = result.tree;
    if (regression) {
      auto loss = [&](std::size_t row, std::uint32_t leaf) {
        const double error = targets[static_cast<Eigen::Index>(row)] - tree.values[tree.nodes[leaf].child];
        return error * error;
      };
      result.permutation =
          TreePermutationImportance(tree, node_bins, binned, row_bins, counts, loss, rng, &result.has_oob);
    } else {
      auto loss = [&](std::size_t row, std::uint32_t leaf) {
        return static_cast<int>(tree.nodes[leaf].child) == labels[row] ? 0.0 : 1.0;
      };
      result.permutation =
          TreePermutationImportance(tree, node_bins, binned, row_bins, counts, loss, rng, &result.has_oob);
    }
  });

  Eigen::VectorXf permutation, impurity;
  if (settings.compute_importance) {
    // Reduced in tree order, so the sums do not depend on the threads.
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
    permutation = (permutation_sum / with_oob).cast<float>();
    if (with_splits > 0) impurity_sum /= impurity_sum.sum();
    impurity = impurity_sum.cast<float>();
  }
  std::vector<Tree> trees;
  trees.reserve(results.size());
  for (TreeResult& result : results) trees.push_back(std::move(result.tree));
  return MakeModel(settings.task, d, regression ? 0 : settings.n_classes, settings.threads, std::move(trees),
                   std::move(permutation), std::move(impurity));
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
  Eigen::VectorXf permutation, impurity;
  if (in.GetU8() != 0) {
    permutation.resize(n_features);
    impurity.resize(n_features);
    for (int j = 0; j < n_features; ++j) permutation[j] = in.GetF32();
    for (int j = 0; j < n_features; ++j) impurity[j] = in.GetF32();
  }
  in.ExpectEnd();
  return MakeModel(task, n_features, n_classes, threads, std::move(trees), std::move(permutation), std::move(impurity));
}

}  // namespace agpush::learning::internal
