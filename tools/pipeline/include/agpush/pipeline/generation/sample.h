#pragma once
/// @file
/// One sample of a scenario as `agpush generate` makes it, in memory, and the
/// files the generator writes for it. The generator is SimulateSample then
/// WriteSampleFiles; the Python module's `simulate` is SimulateSample alone,
/// so its arrays written with the same writers are the dataset's bytes.

#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/dataset/tar_pack.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/model_cache.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/depth_renderer.h"
#include "agpush/sim/push_simulation.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace agpush::pipeline {

struct SimulatedSample {
  SampleRow row;                            ///< the samples.csv row (status, reason, label, motion, points)
  std::optional<sim::DepthImage> depth;     ///< the noisy depth image, when the settled scene was rendered
  /// The segmented object in W with the camera pose as its sensor pose (the
  /// PCD VIEWPOINT); null when nothing was rendered or segmentation failed.
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud;
  features::Trajectory fingertip;           ///< the tracked fingertip at 60 Hz
  std::vector<sim::PoseSample> object_poses;
};

/// Sample `index` of the scenario (SampleSetupFor), simulated, rendered and
/// segmented; depends only on (scenario, its seed, index). `scene` is
/// SceneSettingsFor(scenario); `renderer` must have the scenario camera's
/// intrinsics. Per-sample failures are rows with a reason, never throws for
/// them. `profile`, when given, gets setup, physics, render, back_project and
/// segment added.
SimulatedSample SimulateSample(const Scenario& scenario, const sim::Catalogue& catalogue, const SceneSettings& scene,
                               std::int64_t index, ModelCache* models, sim::DepthRenderer* renderer,
                               GenerateProfile* profile = nullptr);

/// One of a sample's files, encoded.
struct EncodedFile {
  SampleFile file;
  std::string bytes;
};

/// The bytes of the sample's files, in memory and in pack order: the cloud
/// (when it has one), the depth PNG (when `depth_png` is given and it has
/// one), the trajectory and the poses. Both layouts store exactly these
/// bytes. `profile`, when given, gets cloud_pcd, depth_png and csv added.
std::vector<EncodedFile> EncodeSampleFiles(const SimulatedSample& sample,
                                           const std::optional<sim::DepthPngOptions>& depth_png,
                                           GenerateProfile* profile = nullptr);

/// Writes encoded files into the files layout, each atomically, in order;
/// `profile` gets the time added to csv. Throws std::runtime_error naming a
/// file that cannot be written.
void WriteSampleFiles(const DatasetLayout& layout, std::int64_t index, const std::vector<EncodedFile>& files,
                      GenerateProfile* profile = nullptr);
/// EncodeSampleFiles, then WriteSampleFiles.
void WriteSampleFiles(const DatasetLayout& layout, const SimulatedSample& sample,
                      const std::optional<sim::DepthPngOptions>& depth_png, GenerateProfile* profile = nullptr);

/// The tar members of sample `index`'s encoded files (MemberName order kept).
std::vector<PackMember> PackMembersOf(std::int64_t index, std::vector<EncodedFile>&& files);

}  // namespace agpush::pipeline
