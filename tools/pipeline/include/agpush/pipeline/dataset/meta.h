#pragma once
/// @file
/// DIR/dataset.yaml: what a dataset is (resolved scenario, seed, count,
/// shard) and where it came from (agpush version, git describe, creation
/// time: the only timestamp in a dataset). Rerunning `agpush generate` into a
/// folder resumes it only when the identity fields match.
///
/// ```yaml
/// format: agpush-dataset 1
/// agpush_version: 0.1.0
/// git_describe: 3df8ced
/// created: 2026-12-13T22:30:00Z
/// scenario_file: /abs/scenarios/paper.yaml
/// scenario_hash: 0123456789abcdef   # of the resolved scenario below
/// seed: 1
/// count: 134                        # samples of the whole dataset
/// layout: files                     # or tar: the per-sample files in packs/ (layout.h)
/// pack_size: 1000                   # samples per pack, with the tar layout only
/// shard: {index: 0, count: 1, by: ids}   # by ids: this folder holds ids i with i mod count == index;
///                                   # by packs (the tar layout): the packs p with p mod count == index
/// depth: true
/// depth_png: {encoder: agpush-libdeflate-1.14/none, level: 1}   # when depth is true
/// features: {descriptors: [agosf-3, agvfh], options: v1-0123456789abcdef}   # generate --features only
/// source: generated                 # or: imported (agpush import-real)
/// camera: {width: 640, height: 480, fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5}
///                                   # the depth images' pinhole (imported: fitted to the organised cloud)
/// scenario: {...}                   # the resolved scenario (pipeline/scenario.h)
/// ```

#include "agpush/pipeline/dataset/layout.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct DatasetMeta {
  std::string agpush_version, git_describe, created;
  std::string scenario_file, scenario_hash;
  std::uint64_t seed = 0;
  std::int64_t count = 0;
  int shard_index = 0, shard_count = 1;
  StorageLayout layout = StorageLayout::kFiles;
  /// Shards hold whole packs (p mod N == I), not ids; always so for the tar
  /// layout, whose packs a merge then links whole.
  bool shard_by_packs = false;
  std::int64_t pack_size = kSamplesPerPack;  ///< samples per pack of the tar layout
  std::int64_t ShardBlock() const { return shard_by_packs ? pack_size : 1; }
  /// The layout of the folder `dir` holding this dataset.
  DatasetLayout LayoutAt(const std::string& dir) const { return DatasetLayout{dir, pack_size}; }
  std::string ShardRule() const { return shard_by_packs ? "packs" : "ids"; }
  bool depth = true;
  /// The depth PNGs' encoder (sim::DepthPngEncoderName()) and level; empty
  /// when the dataset has no depth images or predates the record. Its bytes
  /// depend on both, so resume and merge refuse to mix them.
  std::string depth_png_encoder;
  int depth_png_level = 0;
  /// `generate --features`: the descriptors stored in DIR/features/
  /// (feature_packs.h) and the fingerprint of the options they were computed
  /// with ("v<descriptor version>-<hash>"); empty when none.
  std::vector<std::string> features;
  std::string features_options;
  std::string source = "generated";
  std::string scenario_yaml;  ///< the resolved scenario, as YAML text

  struct Pinhole {
    int width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;
  };
  std::optional<Pinhole> camera;  ///< of the depth images; absent when unknown

  /// Equal datasets: everything but the provenance (version, git, time, file).
  bool SameDatasetAs(const DatasetMeta& other) const;
  /// The first differing identity field, e.g. "seed 1 vs 2"; "" when the same.
  std::string DifferenceFrom(const DatasetMeta& other) const;
};

/// "2026-12-13T22:30:00Z" for now, UTC.
std::string UtcTimestamp();

/// Writes DIR/dataset.yaml atomically.
void WriteDatasetMeta(const std::string& path, const DatasetMeta& meta);

/// Reads it back; errors name the file and field.
DatasetMeta ReadDatasetMeta(const std::string& path);

}  // namespace agpush::pipeline
