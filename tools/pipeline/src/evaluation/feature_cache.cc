#include "agpush/pipeline/evaluation/feature_cache.h"

#include "agpush/base/npy.h"
#include "agpush/pipeline/dataset/feature_packs.h"

#include <stdexcept>

namespace agpush::pipeline {

FeatureCacheFiles FormatFeatureCache(const std::vector<std::int64_t>& ids, const CachedDescriptor& c) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = c.X;
  FeatureCacheFiles f;
  f.matrix = base::EncodeNpyFloat32(rm.data(), rm.rows(), rm.cols());
  f.ids = base::EncodeNpyInt64(ids.data(), static_cast<std::int64_t>(ids.size()));
  f.failed = FormatFailedCsv(c.failed);
  return f;
}

std::optional<CachedDescriptor> ParseFeatureCache(const FeatureCacheFiles& files, const std::vector<std::int64_t>& ids,
                                                  int cols) {
  try {
    const base::NpyArray m = base::DecodeNpy(files.matrix, "cache");
    const base::NpyArray i = base::DecodeNpy(files.ids, "cache ids");
    if (m.shape.size() != 2 || m.rows() != static_cast<std::int64_t>(ids.size()) || m.cols() != cols) return std::nullopt;
    if (i.shape.size() != 1 || base::NpyInt64Values(i, "cache ids") != ids) return std::nullopt;
    CachedDescriptor c;
    c.failed = ParseFailedCsv(files.failed, "cache failed");
    for (const auto& [id, reason] : c.failed) {
      if (!std::binary_search(ids.begin(), ids.end(), id)) return std::nullopt;
    }
    const std::vector<float> values = base::NpyFloat32Values(m, "cache");
    c.X = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        values.data(), static_cast<Eigen::Index>(ids.size()), cols);
    return c;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

}  // namespace agpush::pipeline
