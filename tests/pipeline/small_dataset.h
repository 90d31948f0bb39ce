#pragma once
/// @file
/// A small dataset in agpush's on-disk layout, written from the real Kinect
/// milk carton: sample i is the carton moved by a yaw and offset, pushed
/// through its middle, with a label chosen by the test.

#include "agpush/pipeline/dataset/layout.h"

#include <string>
#include <vector>

namespace agpush::test {

struct SmallSample {
  std::string label;          ///< "" for an invalid row
  double yaw = 0;             ///< [rad] about the carton's centroid
  double lateral = 0;         ///< push offset along x [m]
  bool misses = false;        ///< the push passes beside the carton
  std::string object = "milk";  ///< the samples.csv object name
};

/// `n` samples cycling through topple, translate, rotate_left, rotate_right,
/// each class with its own yaw (0.1 rad apart) and push offset (1 cm
/// apart), so that action-grounded descriptors separate them.
std::vector<SmallSample> FourClassSamples(int n);

/// Writes dataset.yaml, samples.csv, clouds, trajectories and (empty) pose
/// files under `dir`. With shard_count > 1, only the ids i with
/// i mod shard_count == shard_index, as `agpush generate --shard` would.
pipeline::DatasetLayout WriteSmallDataset(const std::string& dir, const std::vector<SmallSample>& samples,
                                          int shard_index = 0, int shard_count = 1);

}  // namespace agpush::test
