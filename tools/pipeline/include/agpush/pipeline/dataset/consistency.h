#pragma once
/// @file
/// Whether a dataset's record (dataset.yaml, cameras.csv) agrees with its
/// rows: what `inspect` reports and what `train` and `evaluate` refuse.
///
/// - A complete folder (no DIR/.pending/) holds exactly the rows its shard
///   rule gives: by ids, ids i < count with i mod N == I, ⌈(count − I)/N⌉ of
///   them; by packs (the tar layout), the ids of the packs p with
///   p mod N == I; an incomplete one at most that many, each of the shard.
/// - The embedded scenario hashes to `scenario_hash` when this build wrote
///   the dataset (another version may resolve scenarios differently: then
///   the hash cannot be checked, which is a note, not a problem).
/// - The tar layout's packs hold every member their rows promise
///   (RequiredFiles), in id order; in a complete dataset each pack is
///   finished (its end marker) and holds nothing else.
/// - cameras.csv parses (sizes in (0, 100000], fx, fy > 0) and names only
///   rows of samples.csv.

#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/dataset/samples_writer.h"

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct ConsistencyReport {
  std::vector<std::string> problems;  ///< each names the file and the field
  std::vector<std::string> notes;     ///< what could not be checked, and why
  bool complete = true;               ///< no rows pending
};

/// The rows of shard I/N of a dataset of `count` samples, sharded in blocks
/// of `block` ids (1: by ids, the pack size: by packs).
std::int64_t ShardRowCount(std::int64_t count, int shard_index, int shard_count, std::int64_t block = 1);

/// The ids a dataset or shard holds under its recorded shard rule.
IndexSequence ShardIds(const DatasetMeta& meta);

/// The files a committed row promises (what resume restores and inspect
/// checks): the trajectory and poses always, the cloud when it has points,
/// the depth PNG when the dataset has depth and the sample a cloud.
std::vector<SampleFile> RequiredFiles(const SampleRow& row, bool depth);

/// "00000123.cloud.pcd" → (123, kCloud); false for any other name.
bool ParseMemberName(const std::string& name, std::int64_t* index, SampleFile* file);

/// What one tar pack holds of the committed rows that fall in it.
struct PackCheck {
  std::int64_t pack = 0;
  std::string problem;           ///< why the pack cannot serve its rows ("" when it can)
  std::uint64_t keep_bytes = 0;  ///< where the members of the committed rows end
  bool finished = false;         ///< the end marker follows exactly those members
  bool all_committed = false;    ///< every id of the pack in the sequence is committed
};

/// One PackCheck per pack that holds committed rows, in pack order: each
/// pack must hold, in id order, every RequiredFiles member of its committed
/// rows and only members of its own ids; members of later, uncommitted ids
/// (what a killed run left) lie past keep_bytes.
std::vector<PackCheck> CheckPacks(const DatasetLayout& layout, const IndexSequence& sequence,
                                  const std::vector<SampleRow>& committed, bool depth);

ConsistencyReport CheckDatasetConsistency(const DatasetLayout& layout, const DatasetMeta& meta,
                                          const std::vector<SampleRow>& rows);

/// Reads DIR/dataset.yaml when there is one and throws std::runtime_error
/// with the first problem of CheckDatasetConsistency.
void RequireConsistentDataset(const DatasetLayout& layout, const std::vector<SampleRow>& rows);

}  // namespace agpush::pipeline
