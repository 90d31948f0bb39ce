// A dataset must be readable without agpush: Debian's pandas and Open3D
// (run by /usr/bin/python3) load the smoke dataset, and what they read must
// equal what agpush wrote.

#include "agpush/base/files.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/poses_csv.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace agpush {
namespace {

// JSON is YAML, so yaml-cpp reads the script's output.
YAML::Node ReadWithPython(const std::string& dir, int sample) {
  const auto r = test::RunCommand("/usr/bin/python3 " + test::SourcePath("tests/e2e/read_dataset.py") + " " + dir + " " +
                                  std::to_string(sample));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return YAML::Load(r.out);
}

TEST(PythonReaders, PandasAndOpen3dReadWhatAgpushWrote) {
  const std::string dir = test::MakeScratchDir() + "/smoke";
  const auto gen = test::RunCommand(test::AgpushExecutable() + " generate " + test::SourcePath("scenarios/smoke.yaml") +
                                    " --out " + dir + " --jobs 2");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const pipeline::DatasetLayout layout{dir};
  const auto rows = pipeline::ReadSamplesCsv(layout.SamplesCsv().string());
  for (int sample : {0, 6}) {
    const YAML::Node py = ReadWithPython(dir, sample);
    ASSERT_TRUE(py.IsMap());
    EXPECT_EQ(py["rows"].as<std::size_t>(), rows.size());
    EXPECT_EQ(py["columns"].size(), 28u);
    EXPECT_EQ(py["columns"][26].as<std::string>(), "points");
    EXPECT_EQ(py["columns"][27].as<std::string>(), "distractors");
    for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(py["labels"][i].as<std::string>(), sim::ToString(rows[i].label));
    EXPECT_TRUE(py["reason_empty"].as<bool>());
    const auto& row = rows[static_cast<std::size_t>(sample)];
    EXPECT_EQ(py["seed"].as<std::string>(), std::to_string(row.seed));

    const auto cloud = features::LoadObjectCloud(layout.Cloud(sample).string());
    EXPECT_EQ(py["cloud_points"].as<long>(), row.points);
    EXPECT_EQ(py["points_column"].as<long>(), row.points);
    ASSERT_EQ(py["cloud_points"].as<std::size_t>(), cloud.points->size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : *cloud.points) mean += p.getVector3fMap().cast<double>();
    mean /= static_cast<double>(cloud.points->size());
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(py["cloud_first"][a].as<double>(), static_cast<double>((*cloud.points)[0].data[a]));
      EXPECT_NEAR(py["cloud_mean"][a].as<double>(), mean[a], 1e-9);
      EXPECT_NEAR(py["viewpoint"][a].as<double>(), cloud.X_WC.translation()[a], 1e-6);
    }
    const Eigen::Quaterniond q(cloud.X_WC.linear());
    EXPECT_NEAR(std::abs(py["viewpoint"][3].as<double>()), std::abs(q.w()), 1e-6);

    const auto trajectory = features::LoadTrajectoryCsv(layout.Trajectory(sample).string());
    EXPECT_EQ(py["trajectory_rows"].as<std::size_t>(), trajectory.size());
    EXPECT_EQ(py["trajectory_first"][0].as<double>(), trajectory[0].t);
    EXPECT_EQ(py["trajectory_first"][2].as<double>(), trajectory[0].p_WF.y());
    const auto poses = pipeline::ParsePosesCsv(base::ReadTextFile(layout.Poses(sample).string(), "poses"), "poses");
    EXPECT_EQ(py["poses_columns"][4].as<std::string>(), "qw");
    EXPECT_EQ(py["poses_last"][1].as<double>(), poses.back().p_WO.x());
    EXPECT_EQ(py["poses_last"][4].as<double>(), poses.back().q_WO.w());
  }
}

}  // namespace
}  // namespace agpush
