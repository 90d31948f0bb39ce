#pragma once
// The split search kernels of the agpush forest (agpush_forest.h says how
// they are fast). Shared by growing (forest_grow.cc) and BestSplit
// (forest_split.cc), which tests check against brute force.

#include "agpush_forest.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace agpush::learning::internal {

// One in-bag row of a tree with its bootstrap count. 8 bytes, so a split's
// stable partition moves little.
struct Sample {
  std::uint32_t row;
  std::uint16_t label;   // classification only
  std::uint16_t weight;  // >= 1; a count above 65535 is split over entries
};

inline void AppendSample(std::vector<Sample>* samples, std::uint32_t row, std::uint16_t label, std::uint32_t count) {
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
    std::uint64_t mask[4] = {0, 0, 0, 0};
    FillHistogram(col, s, m, mask);
    if (AtMostOneBit(mask)) {
      ClearBins(mask);
      return false;
    }
    ScanThresholds(s, mask, feature, best);
    return true;
  }

 private:
  // What the threshold scan carries from bin to bin, in exact integers.
  struct Scan {
    std::int64_t n_left = 0;
    std::int64_t left_squares = 0;   // Σ_c L_c²
    std::int64_t right_squares = 0;  // Σ_c R_c²
  };

  int Classes() const { return kClasses > 0 ? kClasses : classes_; }

  // One pass over the node's rows: class weights and row counts per bin, and
  // the mask of the bins touched.
  void FillHistogram(const std::uint8_t* col, const Sample* s, std::size_t m, std::uint64_t mask[4]) {
    const int n_classes = Classes();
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
  }

  // Zeroes the touched bins without a scan (the histogram is all 0 between
  // calls).
  void ClearBins(const std::uint64_t mask[4]) {
    const int n_classes = Classes();
    ForEachBin(mask, [&](int bin) {
      std::fill_n(hist_.data() + bin * n_classes, n_classes, 0u);
      count_[bin] = 0;
    });
  }

  // Moves the touched bins left one by one, ascending, scoring the split
  // before each (except the first), and zeroes them on the way.
  void ScanThresholds(const Sample* s, const std::uint64_t mask[4], int feature, Split* best) {
    std::fill_n(left_.data(), Classes(), 0);
    Scan scan;
    scan.right_squares = total_squares_;
    int previous = -1;
    ForEachBin(mask, [&](int bin) {
      if (previous >= 0) ConsiderSplit(scan, previous, bin, feature, best);
      MoveBinLeft(s, bin, &scan);
      previous = bin;
    });
  }

  // The split between `bin` (left) and `next_bin` (right): score =
  // numerator / denominator, compared by cross-multiplying (no division in
  // the loop).
  void ConsiderSplit(const Scan& scan, int bin, int next_bin, int feature, Split* best) {
    const double n_l = static_cast<double>(scan.n_left), n_r = static_cast<double>(weight_ - scan.n_left);
    const double numerator =
        static_cast<double>(scan.left_squares) * n_r + static_cast<double>(scan.right_squares) * n_l;
    const double denominator = n_l * n_r;
    if (!best->found || numerator * best_denominator_ > best_numerator_ * denominator) {
      best_numerator_ = numerator;
      best_denominator_ = denominator;
      best->found = true;
      best->score = numerator / denominator;
      best->feature = feature;
      best->bin = bin;
      best->next_bin = next_bin;
    }
  }

  // Moves bin `bin`'s class weights from right to left and zeroes the bin.
  void MoveBinLeft(const Sample* s, int bin, Scan* scan) {
    const int n_classes = Classes();
    std::int64_t* left = left_.data();
    const std::int64_t* total = total_.data();
    std::uint32_t* h = hist_.data() + bin * n_classes;
    if (count_[bin] == 1) {
      const Sample& only = s[last_[bin]];
      const int c = only.label;
      const std::int64_t a = only.weight, l = left[c], r = total[c] - l;
      scan->left_squares += a * (2 * l + a);   // (l + a)² − l²
      scan->right_squares += a * (a - 2 * r);  // (r − a)² − r²
      left[c] = l + a;
      scan->n_left += a;
      h[c] = 0;
    } else {
      for (int c = 0; c < n_classes; ++c) {
        const std::int64_t a = h[c], l = left[c], r = total[c] - l;
        scan->left_squares += a * (2 * l + a);
        scan->right_squares += a * (a - 2 * r);
        left[c] = l + a;
        scan->n_left += a;
        h[c] = 0;
      }
    }
    count_[bin] = 0;
  }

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
float BinAlignedThreshold(const FeatureBins& bins, int bin, int next_bin, int* bin_threshold);

}  // namespace agpush::learning::internal
