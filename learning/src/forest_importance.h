#pragma once
// Breiman's permutation importance of one tree of the agpush forest, from
// its out-of-bag rows.

#include "forest_grow.h"

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace agpush::learning::internal {

// What permutation importance needs of the whole fit, shared by its trees.
struct ImportanceData {
  const BinnedMatrix& binned;
  const std::vector<std::uint8_t>& row_bins;  // the bins row-major, n × d
  const std::vector<int>& labels;             // classification
  const Eigen::VectorXd& targets;             // regression
  bool regression = false;
};

struct TreeImportance {
  std::vector<std::pair<int, double>> per_feature;  // per feature the tree splits on, ascending
  bool has_oob = false;                             // false: no out-of-bag rows, per_feature empty
};

// The increase of the tree's mean OOB loss (squared error or 0/1) when each
// feature it splits on is permuted among its OOB rows (those with
// counts[i] == 0). Draws the permutations from `rng`.
TreeImportance TreePermutationImportance(const ImportanceData& data, const GrownTree& grown,
                                         const std::vector<std::uint32_t>& counts, TreeRng& rng);

}  // namespace agpush::learning::internal
