#include "agpush/pipeline/generation/sample.h"

#include "agpush/base/files.h"
#include "agpush/features/object_cloud.h"
#include "agpush/pipeline/dataset/poses_csv.h"
#include "agpush/sim/back_projection.h"
#include "agpush/sim/depth_noise.h"
#include "agpush/sim/segmentation.h"

#include <chrono>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

void EnsureParent(const fs::path& path) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw std::runtime_error(path.parent_path().string() + ": cannot create: " + ec.message());
}

// The line a tabletop pipeline would keep the nearest cluster to: the tracked
// fingertip's, from its first sample along its net motion.
sim::PushLine FingertipLine(const sim::PushOutcome& outcome) {
  sim::PushLine line;
  line.direction_W = outcome.push_direction_W;
  if (outcome.fingertip.empty()) return line;
  line.point_W = outcome.fingertip.front().p_WF;
  const Eigen::Vector3d net = outcome.fingertip.back().p_WF - outcome.fingertip.front().p_WF;
  if (net.norm() > 1e-6) line.direction_W = net.normalized();
  return line;
}

bool Rendered(const sim::PushOutcome& outcome) {
  // Without a settled pose there is no scene to photograph before the push.
  return !(outcome.reason == sim::InvalidReason::kNotSettled && outcome.object_poses.empty()) &&
         outcome.reason != sim::InvalidReason::kBlowUp;
}

// Adds the time since the last Lap() to a profile slot.
class Stopwatch {
 public:
  void Lap(double* slot) {
    const auto now = std::chrono::steady_clock::now();
    *slot += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

SampleRow RowOf(const SampleSetup& setup, std::int64_t index, const sim::PushOutcome& outcome) {
  SampleRow row;
  row.index = index;
  row.object = setup.object;
  row.pose = setup.pose;
  row.push_category = setup.push.category;
  row.seed = setup.seed;
  row.start_x = setup.push.start_xy.x();
  row.start_y = setup.push.start_xy.y();
  row.start_yaw_deg = setup.push.start_yaw_deg;
  row.scale = setup.scale;
  row.mass = setup.mass;
  if (setup.dims) {
    row.dim_x = setup.dims->x();
    row.dim_y = setup.dims->y();
    row.dim_z = setup.dims->z();  // NaN, an empty field, for a cylinder
  }
  row.friction = setup.friction;
  row.distractors = static_cast<std::int64_t>(setup.distractors.size());
  if (outcome.has_contact) {
    row.contact_true_x = outcome.contact_true_W.x();
    row.contact_true_y = outcome.contact_true_W.y();
    row.contact_true_z = outcome.contact_true_W.z();
  }
  row.push_dx = outcome.push_direction_W.x();
  row.push_dy = outcome.push_direction_W.y();
  row.push_dz = outcome.push_direction_W.z();
  row.disp_x = outcome.displacement_W.x();
  row.disp_y = outcome.displacement_W.y();
  row.disp_z = outcome.displacement_W.z();
  row.yaw_change_deg = outcome.yaw_change_deg;
  row.tilt_deg = outcome.tilt_deg;
  row.travel_m = outcome.travel_m;
  return row;
}

}  // namespace

SimulatedSample SimulateSample(const Scenario& scenario, const sim::Catalogue& catalogue, const SceneSettings& scene,
                               std::int64_t index, ModelCache* models, sim::DepthRenderer* renderer,
                               GenerateProfile* profile_out) {
  GenerateProfile unused;
  GenerateProfile* profile = profile_out ? profile_out : &unused;
  Stopwatch watch;
  const SampleSetup setup = SampleSetupFor(scenario, catalogue, index);
  const auto model = models->Get(setup.object, setup.scale, setup.mass, setup.dims);
  const PlacedDistractors distractors = models->Distractors(*model, setup.push, setup.distractors);
  watch.Lap(&profile->setup);
  sim::PushOutcome outcome = sim::SimulatePush(*model, setup.push, scene.sim, distractors.placed);
  watch.Lap(&profile->physics);

  SimulatedSample sample;
  sample.row = RowOf(setup, index, outcome);
  sim::InvalidReason reason = outcome.status == sim::SampleStatus::kValid ? sim::InvalidReason::kNone : outcome.reason;
  if (Rendered(outcome)) {
    std::mt19937_64 rng(setup.depth_noise_seed);
    sample.depth = sim::RenderNoisyDepth(
        *renderer, SceneItems(*model, outcome.X_WO_settled, distractors, outcome.distractors_settled), scene.X_WC,
        scene.noise, rng);
    watch.Lap(&profile->render);
    const auto cloud_W = sim::BackProject(*sample.depth, scene.intrinsics, scene.X_WC);
    watch.Lap(&profile->back_project);
    const sim::SegmentationResult seg = sim::SegmentObject(cloud_W, scene.X_WC, FingertipLine(outcome), scene.segmentation);
    watch.Lap(&profile->segment);
    if (seg.ok) {
      sample.cloud = seg.object.points;
      sample.row.points = static_cast<std::int64_t>(seg.object.points->size());
    } else if (reason == sim::InvalidReason::kNone) {
      reason = seg.reason;
    }
  } else if (reason == sim::InvalidReason::kNone) {
    reason = sim::InvalidReason::kNotRendered;
  }
  if (reason == sim::InvalidReason::kNone) {
    sample.row.status = sim::SampleStatus::kValid;
    sample.row.label = outcome.label;
  } else {
    sample.row.status = sim::SampleStatus::kInvalid;
    sample.row.label = sim::Label::kUnknown;
    sample.row.reason = reason;
  }
  sample.fingertip = std::move(outcome.fingertip);
  sample.object_poses = std::move(outcome.object_poses);
  return sample;
}

std::vector<EncodedFile> EncodeSampleFiles(const SimulatedSample& sample,
                                           const std::optional<sim::DepthPngOptions>& depth_png,
                                           GenerateProfile* profile_out) {
  GenerateProfile unused;
  GenerateProfile* profile = profile_out ? profile_out : &unused;
  const std::string id = SampleId(sample.row.index);
  std::vector<EncodedFile> files;
  Stopwatch watch;
  if (sample.cloud) files.push_back({SampleFile::kCloud, features::EncodeCloudPcd(*sample.cloud, "sample " + id)});
  watch.Lap(&profile->cloud_pcd);
  if (depth_png && sample.depth) {
    files.push_back({SampleFile::kDepth, sim::EncodeDepthPng(*sample.depth, *depth_png, "sample " + id + " depth")});
  }
  watch.Lap(&profile->depth_png);
  files.push_back({SampleFile::kTrajectory, features::FormatTrajectoryCsv(sample.fingertip)});
  files.push_back({SampleFile::kPoses, FormatPosesCsv(sample.object_poses)});
  watch.Lap(&profile->csv);
  return files;
}

void WriteSampleFiles(const DatasetLayout& layout, std::int64_t index, const std::vector<EncodedFile>& files,
                      GenerateProfile* profile_out) {
  GenerateProfile unused;
  GenerateProfile* profile = profile_out ? profile_out : &unused;
  Stopwatch watch;
  for (const EncodedFile& f : files) {
    const fs::path path = layout.File(index, f.file);
    EnsureParent(path);
    base::WriteFileAtomically(path.string(), f.bytes);
  }
  watch.Lap(&profile->csv);
}

void WriteSampleFiles(const DatasetLayout& layout, const SimulatedSample& sample,
                      const std::optional<sim::DepthPngOptions>& depth_png, GenerateProfile* profile) {
  WriteSampleFiles(layout, sample.row.index, EncodeSampleFiles(sample, depth_png, profile), profile);
}

std::vector<PackMember> PackMembersOf(std::int64_t index, std::vector<EncodedFile>&& files) {
  std::vector<PackMember> members;
  members.reserve(files.size());
  for (EncodedFile& f : files) members.push_back({MemberName(index, f.file), std::move(f.bytes)});
  return members;
}

}  // namespace agpush::pipeline
