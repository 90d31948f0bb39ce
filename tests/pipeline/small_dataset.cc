#include "pipeline/small_dataset.h"

#include "agpush/base/files.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "support/test_data.h"

#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace agpush::test {

std::vector<SmallSample> FourClassSamples(int n) {
  const char* labels[] = {"topple", "translate", "rotate_left", "rotate_right"};
  std::vector<SmallSample> s;
  for (int i = 0; i < n; ++i) s.push_back({labels[i % 4], 0.1 * (i % 4), 0.01 * (i % 4 - 1.5), false});
  return s;
}

pipeline::DatasetLayout WriteSmallDataset(const std::string& dir, const std::vector<SmallSample>& samples, int shard_index,
                                          int shard_count) {
  const auto milk = features::LoadObjectCloud(SharedDataPath("kinect/milk_world.pcd"));
  const Eigen::Vector3d centre(-0.0565, 0.7138, 0.135);
  pipeline::DatasetLayout layout{dir};
  std::string csv = pipeline::SamplesCsvHeader() + "\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard_count)) != shard_index) continue;
    const auto& s = samples[i];
    const auto index = static_cast<std::int64_t>(i);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = centre;
    X.rotate(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()));
    X.translate(-centre);
    pcl::PointCloud<pcl::PointXYZ> moved;
    for (const auto& p : *milk.points) {
      const Eigen::Vector3f q = (X * p.getVector3fMap().cast<double>()).cast<float>();
      moved.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    }
    const auto cloud = features::MakeObjectCloud(moved, milk.X_WC);
    std::filesystem::create_directories(layout.Cloud(index).parent_path());
    std::filesystem::create_directories(layout.Trajectory(index).parent_path());
    pcl::io::savePCDFileBinaryCompressed(layout.Cloud(index).string(), *cloud.points);
    features::Trajectory t;
    const double x = centre.x() + s.lateral + (s.misses ? 0.3 : 0.0);
    for (int k = 0; k < 60; ++k) t.push_back({k / 60.0, {x, 0.6 + 0.0025 * k, 0.1}});
    base::WriteFileAtomically(layout.Trajectory(index).string(), features::FormatTrajectoryCsv(t));
    std::filesystem::create_directories(layout.Poses(index).parent_path());
    base::WriteFileAtomically(layout.Poses(index).string(), "t,x,y,z,qw,qx,qy,qz\n");
    pipeline::SampleRow row;
    row.index = index;
    row.object = s.object;
    row.pose = "upright";
    row.push_category = sim::PushCategory::kCentre;
    row.seed = i;
    row.points = static_cast<std::int64_t>(moved.size());
    if (s.label.empty()) {
      row.reason = sim::InvalidReason::kNoEffect;
    } else {
      row.label = sim::LabelFromString(s.label);
      row.status = sim::SampleStatus::kValid;
    }
    csv += pipeline::FormatSampleRow(row) + "\n";
  }
  base::WriteFileAtomically(layout.SamplesCsv().string(), csv);
  pipeline::DatasetMeta meta;
  meta.agpush_version = "test";
  meta.git_describe = "test";
  meta.created = "2026-01-01T00:00:00Z";
  meta.scenario_file = "small_dataset.cc";
  meta.scenario_hash = "5ma11da7a5e70000";
  meta.count = static_cast<std::int64_t>(samples.size());
  meta.shard_index = shard_index;
  meta.shard_count = shard_count;
  meta.depth = false;
  meta.source = "imported";
  pipeline::WriteDatasetMeta(layout.DatasetYaml().string(), meta);
  return layout;
}

}  // namespace agpush::test
