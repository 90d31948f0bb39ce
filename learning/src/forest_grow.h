#pragma once
// Growing one tree of the agpush forest on its in-bag rows.

#include "agpush/base/random.h"
#include "agpush_forest.h"
#include "forest_split.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace agpush::learning::internal {

// Per-tree random numbers: a splitmix64 stream, cheap to seed per tree.
using TreeRng = base::SplitMixStream;

// What growing a tree needs beside its rows.
struct GrowParams {
  int mtry = 1;
  int max_depth = 0;  // 0 = unlimited
  int min_samples_per_node = 1;
  int n_classes = 0;                // classification: >= 2 (the labels are in the samples); regression: 0
  const double* targets = nullptr;  // regression: one per training row
};

// A grown tree and what importance needs of its growth.
struct GrownTree {
  Tree tree;
  // Per node: the bin threshold of its split (see BinAlignedThreshold).
  std::vector<std::uint8_t> node_bins;
  // One (feature, weighted impurity decrease) per split, in growth order.
  std::vector<std::pair<int, double>> impurity;
};

// Depth-first growth of one tree on `samples` (its in-bag rows, partitioned
// in place as it grows); draws the candidate features from `rng`.
GrownTree GrowTree(const BinnedMatrix& binned, const GrowParams& params, std::vector<Sample> samples, TreeRng& rng);

}  // namespace agpush::learning::internal
