#pragma once
/// @file
/// `agpush merge OUT SHARD_DIR...`: joins the shards of one dataset
/// (`agpush generate --shard I/N`) into the dataset an unsharded run would
/// have written: the same samples.csv, clouds, trajectories, poses and depth
/// images byte for byte; dataset.yaml differs only in its creation time.
///
/// Checked first, before anything is written: every shard is complete and
/// describes the same dataset (scenario, seed, count, depth) split the same
/// way (N), the N shard indices are all present once, and every sample id of
/// the dataset appears in exactly one shard.

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct MergeSummary {
  std::int64_t samples = 0;
  int shards = 0;
  std::int64_t files = 0;  ///< per-sample files linked or copied
};

/// Throws std::invalid_argument naming the shard and the problem; OUT must
/// not exist yet, or be an empty directory, or be a merge that was cut short
/// (it holds OUT/.merge-in-progress, written first and removed last): that
/// one is emptied and the merge restarts from the beginning. Restarting is as
/// cheap as resuming, since the per-sample files are hard links.
MergeSummary MergeDatasets(const std::string& out_dir, const std::vector<std::string>& shard_dirs);

}  // namespace agpush::pipeline
