#pragma once
/// @file
/// Every reader's access to a dataset's per-sample files, in either layout
/// (layout.h): the files layout's files, or the tar layout's pack members,
/// read in place at their offsets (no unpacking, no temporary files) and
/// decoded in memory. inspect, evaluate, train, predict, show, compare,
/// sweep, plan-eval and the Python Dataset all read through it.

#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/tar_pack.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/push_simulation.h"

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// A resource: the member tables of the packs read so far. Thread-safe.
class SampleSource {
 public:
  SampleSource(const DatasetLayout& layout, StorageLayout storage);
  /// The storage and pack size dataset.yaml records (files for a dataset
  /// without one).
  static std::shared_ptr<const SampleSource> Open(const DatasetLayout& layout);

  StorageLayout storage() const { return storage_; }
  const DatasetLayout& layout() const { return layout_; }

  bool Has(std::int64_t index, SampleFile file) const;
  /// The file's bytes. Throws std::runtime_error naming Where() when it is
  /// absent (for a pack: missing, truncated, or without that member).
  std::string Read(std::int64_t index, SampleFile file) const;
  /// "DIR/clouds/00000/00000012.pcd", or "DIR/packs/00000.tar:00000012.cloud.pcd".
  std::string Where(std::int64_t index, SampleFile file) const;

  features::ObjectCloud Cloud(std::int64_t index) const;
  features::Trajectory Trajectory(std::int64_t index) const;
  std::vector<sim::PoseSample> Poses(std::int64_t index) const;
  sim::DepthImage Depth(std::int64_t index) const;

 private:
  struct PackIndex {
    std::map<std::string, PackEntry> members;
    std::string problem;  ///< why the pack cannot be read ("" when it can)
    bool torn = false;
  };
  const PackIndex& IndexOf(std::int64_t pack) const;

  DatasetLayout layout_;
  StorageLayout storage_;
  mutable std::mutex mutex_;
  mutable std::map<std::int64_t, std::unique_ptr<PackIndex>> packs_;
};

}  // namespace agpush::pipeline
