#pragma once
/// @file
/// The bytes of one cached descriptor matrix (a .feat file of the feature
/// table's cache, see feature_table.h):
///
///     AGPUSH-FEATURES 1
///     descriptor <name>
///     rows <R> cols <C>
///     failed <F>
///     <sample id> <reason>          (F lines)
///     R int64 sample ids, then R×C float32 values row-major (native byte order)
///
/// A cache is disposable: a file that does not parse, or that was written for
/// other samples or another width, is a miss and the matrix is recomputed.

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

/// The file's bytes for the samples `ids` (one per row of c.X). Newlines in a
/// reason become spaces, so that every reason stays one line.
std::string FormatFeatureCache(const std::string& descriptor, const std::vector<std::int64_t>& ids,
                               const CachedDescriptor& c);

/// The matrix, when `bytes` is a complete cache of `descriptor` for exactly
/// `ids` with `cols` columns; std::nullopt otherwise. Never throws on content.
std::optional<CachedDescriptor> ParseFeatureCache(const std::string& bytes, const std::string& descriptor,
                                                  const std::vector<std::int64_t>& ids, int cols);

}  // namespace agpush::pipeline
