#pragma once
/// @file
/// `agpush convert DIR --layout files|tar --out OUT`: the same dataset in the
/// other storage layout (layout.h), losslessly both ways: every pack member
/// equals the file it came from (or becomes) byte for byte, samples.csv and
/// cameras.csv are copied, and dataset.yaml differs only in its layout and
/// shard rule. Converting back gives the first folder's bytes again.
///
/// The input must be a complete, unsharded dataset (merge shards first: a
/// files shard holds every N-th id, which is no whole pack). OUT follows
/// derived_folder.h: new or empty, and a cut-short run restarts.

#include "agpush/pipeline/dataset/layout.h"

#include <cstdint>
#include <string>

namespace agpush::pipeline {

struct ConvertSummary {
  std::int64_t samples = 0;
  std::int64_t files = 0;  ///< per-sample files (members) written
};

/// Throws std::invalid_argument naming DIR when it is not a complete,
/// unsharded dataset or already has that layout, std::runtime_error naming
/// the file that cannot be read or written.
/// `pack_size`: samples per pack when converting to tar.
ConvertSummary ConvertDataset(const std::string& dir, StorageLayout to, const std::string& out_dir,
                              std::int64_t pack_size = kSamplesPerPack);

}  // namespace agpush::pipeline
