#pragma once
/// @file
/// Whether a dataset's record (dataset.yaml, cameras.csv) agrees with its
/// rows: what `inspect` reports and what `train` and `evaluate` refuse.
///
/// - A complete folder (no DIR/.pending/) holds exactly the rows its shard
///   rule gives: ids i < count with i mod N == I, ⌈(count − I)/N⌉ of them;
///   an incomplete one at most that many, each of them of the shard.
/// - The embedded scenario hashes to `scenario_hash` when this build wrote
///   the dataset (another version may resolve scenarios differently: then
///   the hash cannot be checked, which is a note, not a problem).
/// - cameras.csv parses (sizes in (0, 100000], fx, fy > 0) and names only
///   rows of samples.csv.

#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct ConsistencyReport {
  std::vector<std::string> problems;  ///< each names the file and the field
  std::vector<std::string> notes;     ///< what could not be checked, and why
  bool complete = true;               ///< no rows pending
};

/// The rows of shard I/N of a dataset of `count` samples.
std::int64_t ShardRowCount(std::int64_t count, int shard_index, int shard_count);

ConsistencyReport CheckDatasetConsistency(const DatasetLayout& layout, const DatasetMeta& meta,
                                          const std::vector<SampleRow>& rows);

/// Reads DIR/dataset.yaml when there is one and throws std::runtime_error
/// with the first problem of CheckDatasetConsistency.
void RequireConsistentDataset(const DatasetLayout& layout, const std::vector<SampleRow>& rows);

}  // namespace agpush::pipeline
