#pragma once
/// @file
/// One sample's descriptors from its cloud and trajectory: what the feature
/// table computes for `evaluate` and `train` and what `generate --features`
/// stores, so that both give the same values for the same files.

#include "agpush/features/object_cloud.h"
#include "agpush/features/registry.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/feature_packs.h"

#include <string>
#include <vector>

namespace agpush::pipeline {

/// "v1-0123456789abcdef": the descriptor version and a hash of every option
/// value; equal keys give equal values for the same input. dataset.yaml
/// records it for stored features.
std::string DescriptorOptionsKey(const features::DescriptorOptions& options);

/// Each spec's values, or why it failed; when the input itself cannot be
/// prepared (e.g. the push never reaches the cloud) every spec fails with
/// that reason. Never throws for a sample's content.
std::vector<DescriptorResult> DescribeSample(const features::ObjectCloud& cloud, const features::Trajectory& trajectory,
                                             const std::vector<features::DescriptorSpec>& specs,
                                             const features::DescriptorOptions& options);

/// What each spec stores: its name and feature names.
std::vector<FeatureStore> FeatureStoresOf(const std::vector<features::DescriptorSpec>& specs);

}  // namespace agpush::pipeline
