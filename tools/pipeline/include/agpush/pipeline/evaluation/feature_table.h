#pragma once
/// @file
/// Descriptor matrices for a dataset, computed once and cached.
///
/// A descriptor the dataset stores (`generate --features`, feature_packs.h)
/// with the same options is read from there. Otherwise each descriptor's
/// matrix is cached in
///   <cache_dir>/<dataset fingerprint>/<descriptor>-v<kDescriptorVersion>-<options hash>.npy
/// with its .ids.npy and .failed.csv (feature_cache.h). The dataset
/// fingerprint hashes samples.csv and the bytes of every valid sample's cloud
/// and trajectory (not the files' times: a copied or converted dataset is the
/// same dataset), so regenerating or editing the dataset, changing a
/// descriptor's options, or bumping features::kDescriptorVersion all miss the
/// cache.
///
/// A sample whose push cannot be described (e.g. its trajectory never reaches
/// the segmented cloud) is skipped for every descriptor of the table, with its
/// reason, so that all descriptors are compared on the same samples.

#include "agpush/features/registry.h"
#include "agpush/pipeline/dataset/reader.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct FeatureTableOptions {
  features::DescriptorOptions descriptors;
  std::string cache_dir;  ///< empty: no caching
  int jobs = 0;           ///< 0 = hardware threads
  void Validate() const;
};

struct DescriptorMatrix {
  features::DescriptorSpec spec;
  std::vector<std::string> feature_names;
  Eigen::MatrixXf X;  ///< one row per FeatureTable::samples entry
  bool from_cache = false;
};

struct SkippedSample {
  std::int64_t index;
  std::string reason;
};

struct FeatureTable {
  std::vector<std::size_t> samples;  ///< positions in Dataset::rows (valid, describable)
  std::vector<int> labels;           ///< class index per sample, into `classes`
  std::vector<sim::Label> classes;   ///< the dataset's classes (Dataset::classes)
  std::vector<SkippedSample> skipped;
  std::vector<DescriptorMatrix> descriptors;
};

/// Called with (samples done, samples to do) while descriptors are computed.
using ProgressFn = std::function<void(std::size_t, std::size_t)>;

/// Hex fingerprint of the dataset's content (see the file comment).
std::string DatasetFingerprint(const Dataset& dataset);

/// Bytes a table would need for these descriptors, to check memory first.
std::size_t EstimateTableBytes(const Dataset& dataset, const std::vector<features::DescriptorSpec>& specs);

/// Throws std::runtime_error when the table would need more memory than the
/// machine has available (MemAvailable), naming the descriptors' sizes.
void CheckTableFitsInMemory(const Dataset& dataset, const std::vector<features::DescriptorSpec>& specs);

FeatureTable BuildFeatureTable(const Dataset& dataset, const std::vector<features::DescriptorSpec>& specs,
                               const FeatureTableOptions& options, const ProgressFn& progress = {});

}  // namespace agpush::pipeline
