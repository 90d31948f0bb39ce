#pragma once
/// @file
/// Appends samples.csv rows strictly in id order, crash-safely, in constant
/// memory, whatever order the workers finish in.
///
/// A sample counts once all its files are on disk (each written to a temp file
/// and renamed) and its row has been committed: Complete() first writes the
/// row to DIR/.pending/<id>.csv (atomically), then appends to samples.csv every
/// row that continues the id sequence and removes their pending files. A row
/// thus waits in a reorder buffer until every lower id is written, and the
/// bytes of samples.csv never depend on which worker finished first.
///
/// The tar layout (PackAppender) holds a finished sample's members with its
/// row in the reorder buffer and appends them to their pack just before the
/// row: a row in samples.csv means its members are in the pack.
///
/// Recovery, when opening a dataset that a killed run left behind: a torn last
/// line of samples.csv is cut off; pending rows of samples that were complete
/// but not yet appended are appended (they are not regenerated); everything
/// else past the last appended row is simply not done and is generated again,
/// identically, by the deterministic generator.

#include "agpush/pipeline/dataset/descriptor_result.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/dataset/tar_pack.h"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

namespace agpush::pipeline {

/// The ids a dataset (or shard) holds, in blocks of `block` consecutive ids:
/// the blocks first, first + stride, ..., `count` ids in all. A shard by ids
/// has blocks of 1 (ids i mod N == I), a shard by packs blocks of a pack.
struct IndexSequence {
  std::int64_t first = 0;
  std::int64_t stride = 1;
  std::int64_t count = 0;
  std::int64_t block = 1;

  std::int64_t at(std::int64_t k) const { return (first + k / block * stride) * block + k % block; }
  /// The position of an index in the sequence, or -1 when it is not in it.
  std::int64_t PositionOf(std::int64_t index) const;
};

/// Appends samples' members to the tar layout's packs in id order, opening
/// each pack of the sequence when its first sample arrives and finishing it
/// after its last (the last pack of a dataset may hold fewer than 1000).
class PackAppender {
 public:
  PackAppender(const DatasetLayout& layout, const IndexSequence& sequence);
  /// Pack `pack` continues after byte `offset` (a pack a killed run left
  /// partly written); every other pack starts empty.
  void ResumeAt(std::int64_t pack, std::uint64_t offset) {
    resume_pack_ = pack;
    resume_offset_ = offset;
  }
  /// The members of the sample at sequence position `position`; positions
  /// come in order. Throws std::runtime_error naming the pack.
  void Append(std::int64_t position, const std::vector<PackMember>& members);

 private:
  DatasetLayout layout_;
  IndexSequence sequence_;
  std::int64_t resume_pack_ = -1;
  std::uint64_t resume_offset_ = 0;
  std::int64_t pack_ = -1;
  std::unique_ptr<PackWriter> writer_;
};

class FeatureAppender;

class SamplesWriter {
 public:
  /// Opens (creating, or recovering) DIR/samples.csv for `sequence`. Throws
  /// std::runtime_error naming the file when it cannot be written or when it
  /// holds rows that are not a prefix of the sequence.
  /// `dimensions`: the dataset's rows carry the dim_x, dim_y, dim_z columns
  /// (a scenario with procedural objects).
  /// `packs`: the tar layout, whose samples' members Complete() receives and
  /// hands to it, in id order, before their rows; no pending rows are kept
  /// then (a pending row means its files are on disk, which members in the
  /// reorder buffer are not).
  /// `features`: `generate --features`, whose results Complete() receives
  /// and hands to it in id order, before the row (rows recovered from
  /// .pending/ have none: the generator describes them again).
  SamplesWriter(const DatasetLayout& layout, const IndexSequence& sequence, bool dimensions = false,
                PackAppender* packs = nullptr, FeatureAppender* features = nullptr);
  ~SamplesWriter();
  SamplesWriter(const SamplesWriter&) = delete;
  SamplesWriter& operator=(const SamplesWriter&) = delete;

  /// Positions [0, next_position()) of the sequence are in samples.csv.
  std::int64_t next_position() const;
  /// True when the sample at this sequence position is already committed.
  bool IsCommitted(std::int64_t position) const;
  /// Commits a finished sample (thread-safe). Throws std::runtime_error on a
  /// write failure (e.g. a full disk); rows already appended stay valid.
  void Complete(const SampleRow& row, std::vector<PackMember> members = {},
                std::vector<DescriptorResult> features = {});
  /// Rows committed but waiting for a lower id.
  std::size_t waiting() const;

 private:
  void AppendContiguousLocked();

  DatasetLayout layout_;
  IndexSequence sequence_;
  bool dimensions_ = false;
  PackAppender* packs_ = nullptr;
  FeatureAppender* features_ = nullptr;
  struct Waiting {
    std::string line;
    std::vector<PackMember> members;
    std::vector<DescriptorResult> features;
    bool recovered = false;  ///< from .pending/: its features are described again by the generator
  };
  mutable std::mutex mutex_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::int64_t next_ = 0;                   ///< next sequence position to append
  std::map<std::int64_t, Waiting> buffer_;  ///< position → formatted row (and its members)
};

}  // namespace agpush::pipeline
