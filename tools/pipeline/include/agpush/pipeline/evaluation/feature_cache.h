#pragma once
/// @file
/// One cached descriptor matrix of the feature table's cache (see
/// feature_table.h), in the layout of a dataset's stored features
/// (feature_packs.h), so that `numpy.load` reads either:
///
///     <stem>.npy         float32 (rows, cols): one row per valid sample, in id order (zero when it failed)
///     <stem>.ids.npy     int64 (rows,): the sample ids
///     <stem>.failed.csv  id,reason of the samples the descriptor failed on
///
/// A cache is disposable: files that do not parse, or that were written for
/// other samples or another width, are a miss and the matrix is recomputed.

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// One descriptor's values for every valid sample of a dataset; a sample it
/// failed on has a zero row and its reason in `failed`.
struct CachedDescriptor {
  Eigen::MatrixXf X;                           ///< one row per id
  std::map<std::int64_t, std::string> failed;  ///< sample id → reason
};

/// The three files' bytes.
struct FeatureCacheFiles {
  std::string matrix, ids, failed;
};

/// The files for the samples `ids` (one per row of c.X). Newlines in a
/// reason become spaces, so that every reason stays one line.
FeatureCacheFiles FormatFeatureCache(const std::vector<std::int64_t>& ids, const CachedDescriptor& c);

/// The matrix, when the files are a complete cache for exactly `ids` with
/// `cols` columns; std::nullopt otherwise. Never throws on content.
std::optional<CachedDescriptor> ParseFeatureCache(const FeatureCacheFiles& files, const std::vector<std::int64_t>& ids,
                                                  int cols);

}  // namespace agpush::pipeline
