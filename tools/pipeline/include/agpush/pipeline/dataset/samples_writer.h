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
/// Recovery, when opening a dataset that a killed run left behind: a torn last
/// line of samples.csv is cut off; pending rows of samples that were complete
/// but not yet appended are appended (they are not regenerated); everything
/// else past the last appended row is simply not done and is generated again,
/// identically, by the deterministic generator.

#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/samples_csv.h"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

namespace agpush::pipeline {

/// The ids a dataset (or shard) holds: first, first + stride, ... (count of them).
struct IndexSequence {
  std::int64_t first = 0;
  std::int64_t stride = 1;
  std::int64_t count = 0;

  std::int64_t at(std::int64_t k) const { return first + k * stride; }
  /// The position of an index in the sequence, or -1 when it is not in it.
  std::int64_t PositionOf(std::int64_t index) const;
};

class SamplesWriter {
 public:
  /// Opens (creating, or recovering) DIR/samples.csv for `sequence`. Throws
  /// std::runtime_error naming the file when it cannot be written or when it
  /// holds rows that are not a prefix of the sequence.
  /// `dimensions`: the dataset's rows carry the dim_x, dim_y, dim_z columns
  /// (a scenario with procedural objects).
  SamplesWriter(const DatasetLayout& layout, const IndexSequence& sequence, bool dimensions = false);
  ~SamplesWriter();
  SamplesWriter(const SamplesWriter&) = delete;
  SamplesWriter& operator=(const SamplesWriter&) = delete;

  /// Positions [0, next_position()) of the sequence are in samples.csv.
  std::int64_t next_position() const;
  /// True when the sample at this sequence position is already committed.
  bool IsCommitted(std::int64_t position) const;
  /// Commits a finished sample (thread-safe). Throws std::runtime_error on a
  /// write failure (e.g. a full disk); rows already appended stay valid.
  void Complete(const SampleRow& row);
  /// Rows committed but waiting for a lower id.
  std::size_t waiting() const;

 private:
  void AppendContiguousLocked();

  DatasetLayout layout_;
  IndexSequence sequence_;
  bool dimensions_ = false;
  mutable std::mutex mutex_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::int64_t next_ = 0;                   ///< next sequence position to append
  std::map<std::int64_t, std::string> buffer_;  ///< position → formatted row
};

}  // namespace agpush::pipeline
