#include "agpush/pipeline/generation/generator.h"

#include "agpush/base/files.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/feature_packs.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/evaluation/describe_sample.h"
#include "agpush/pipeline/generation/sample.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/sim/object_model.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

namespace agpush::pipeline {
namespace {

GenerateOptions Options(const std::string& out) {
  GenerateOptions o;
  o.out_dir = out;
  o.jobs = 2;
  o.write_depth = false;
  return o;
}

TEST(Generator, ProgressCountsEverySampleAndLabel) {
  const std::string out = test::MakeScratchDir() + "/smoke";
  GenerateProgress last;
  int calls = 0;
  const GenerateSummary s = GenerateDataset(LoadScenario(test::SourcePath("scenarios/smoke.yaml")), Options(out),
                                            [&](const GenerateProgress& p) {
                                              ++calls;
                                              last = p;
                                            });
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last.done, 9);
  EXPECT_EQ(last.total, 9);
  std::vector<std::int64_t> labels(5, 0);  // ClassLabels(): the paper's four and roll, which smoke never enables
  for (const auto& row : ReadSamplesCsv(out + "/samples.csv")) {
    const char* names[] = {"topple", "translate", "rotate_left", "rotate_right"};
    for (int c = 0; c < 4; ++c) labels[static_cast<std::size_t>(c)] += row.valid() && sim::ToString(row.label) == names[c];
  }
  EXPECT_EQ(last.labels, labels);
  EXPECT_EQ(s.progress.labels, labels);
  EXPECT_EQ(s.resumed, 0);
  EXPECT_GT(s.profile.physics, 0);
  EXPECT_GT(s.profile.render, 0);
  EXPECT_FALSE(std::filesystem::exists(out + "/.pending"));
  EXPECT_FALSE(std::filesystem::exists(out + "/depth"));
}

TEST(Generator, CountTakesTheFirstIdsAndShardsTheirResidue) {
  const std::string dir = test::MakeScratchDir();
  GenerateOptions o = Options(dir + "/a");
  o.count = 5;
  o.shard_index = 1;
  o.shard_count = 2;
  GenerateDataset(LoadScenario(test::SourcePath("scenarios/smoke.yaml")), o);
  const auto rows = ReadSamplesCsv(dir + "/a/samples.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].index, 1);
  EXPECT_EQ(rows[1].index, 3);
  o.count = 10;
  EXPECT_THROW(GenerateDataset(LoadScenario(test::SourcePath("scenarios/smoke.yaml")), o), std::invalid_argument);
}

TEST(Generator, OptionsAndShardsAreValidated) {
  GenerateOptions o;
  EXPECT_THROW(o.Validate(), std::invalid_argument);  // no --out
  o.out_dir = "x";
  o.shard_index = 4;
  o.shard_count = 4;
  EXPECT_THROW_MESSAGE(o.Validate(), std::invalid_argument,
                       "generate: shard 4/4 is out of range: the index must be in [0, 4)");
}

TEST(Generator, ASecondWriterOfTheSameFolderIsRefused) {
  const std::string out = test::MakeScratchDir() + "/busy";
  const Scenario smoke = LoadScenario(test::SourcePath("scenarios/smoke.yaml"));
  GenerateOptions o = Options(out);
  o.jobs = 1;
  std::thread first([&] { GenerateDataset(smoke, o); });
  // The first run writes dataset.yaml once it holds the folder's lock.
  while (!std::filesystem::exists(out + "/dataset.yaml")) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::string error;
  try {
    GenerateDataset(smoke, o);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  first.join();
  EXPECT_EQ(error, out + ": another agpush process is generating into this folder");
  o.wait_for_lock = true;  // a waiting writer finds the dataset complete
  EXPECT_EQ(GenerateDataset(smoke, o).resumed, 9);
}

// Three random pushes: each row says `random` and records its own line's
// direction, and one job or two write the same bytes.
TEST(Generator, RandomPushesGenerateTheSameWithAnyJobs) {
  const Scenario s = ParseScenario("name: r\nseed: 5\ncatalogue: " + test::SourcePath("assets/objects.yaml") +
                                       "\nsamples:\n  - {object: biscuit_box, pose: upright, pushes: {random: 3}}\n",
                                   "r.yaml", "/");
  const sim::Catalogue catalogue = sim::LoadCatalogue(s.catalogue);
  const sim::ObjectModel box = sim::BuildObjectModel(catalogue.Find("biscuit_box"));
  const sim::PoseGeometry& upright = box.FindPose("upright");
  const double height = upright.box_max.z() - upright.box_min.z();
  const std::string dir = test::MakeScratchDir();
  GenerateOptions one = Options(dir + "/one");
  one.jobs = 1;
  GenerateDataset(s, one);
  GenerateDataset(s, Options(dir + "/two"));
  EXPECT_EQ(base::ReadTextFile(dir + "/one/samples.csv", "samples"), base::ReadTextFile(dir + "/two/samples.csv", "samples"));
  const auto rows = ReadSamplesCsv(dir + "/two/samples.csv");
  ASSERT_EQ(rows.size(), 3u);
  int contacts = 0;
  for (const auto& row : rows) {
    EXPECT_EQ(row.push_category, sim::PushCategory::kRandom);
    const SampleSetup setup = SampleSetupFor(s, catalogue, row.index);  // samples.csv keeps 9 digits
    const double a = setup.push.direction_jitter_deg * 3.14159265358979323846 / 180;
    EXPECT_NEAR(row.push_dx, -std::sin(a), 1e-8) << row.index;
    EXPECT_NEAR(row.push_dy, std::cos(a), 1e-8) << row.index;
    EXPECT_EQ(row.push_dz, 0);
    EXPECT_TRUE(row.valid() || row.reason != sim::InvalidReason::kNone) << row.index;
    if (std::isfinite(row.contact_true_z)) {
      ++contacts;
      // The fingertip meets the box's vertical sides at the line's height:
      // its height fraction of the box's, or 12 mm (radius + clearance) if lower.
      const double line_z = std::max(setup.push.random_height_fraction * height, 0.012);
      EXPECT_NEAR(row.contact_true_z, line_z, 0.003) << row.index;
    }
  }
  EXPECT_GE(contacts, 1);
}

// With clutter the segmented cloud is still the pushed object's: for the
// same ids, its centroid is the paper scenario's within 1 cm (the same
// object, pose, start and depth noise; distractors only add neighbours).
TEST(Generator, ClutterKeepsTheSegmentedObjectAndCountsItsDistractors) {
  const std::string dir = test::MakeScratchDir();
  GenerateOptions o = Options(dir + "/paper");
  o.count = 8;
  GenerateDataset(LoadScenario(test::SourcePath("scenarios/paper.yaml")), o);
  o.out_dir = dir + "/clutter";
  const Scenario clutter = LoadScenario(test::SourcePath("scenarios/clutter.yaml"));
  GenerateDataset(clutter, o);
  const auto paper_rows = ReadSamplesCsv(dir + "/paper/samples.csv");
  const auto clutter_rows = ReadSamplesCsv(dir + "/clutter/samples.csv");
  ASSERT_EQ(clutter_rows.size(), 8u);
  const sim::Catalogue catalogue = sim::LoadCatalogue(clutter.catalogue);
  const DatasetLayout paper{dir + "/paper"}, cluttered{dir + "/clutter"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(clutter_rows[i].distractors,
              static_cast<std::int64_t>(SampleSetupFor(clutter, catalogue, static_cast<std::int64_t>(i)).distractors.size()));
    EXPECT_EQ(paper_rows[i].distractors, 0);
    if (paper_rows[i].points == 0 || clutter_rows[i].points == 0) continue;
    auto centroid = [](const std::string& path) {
      const auto cloud = features::LoadObjectCloud(path);
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& p : *cloud.points) c += p.getVector3fMap().cast<double>();
      return Eigen::Vector3d(c / static_cast<double>(cloud.points->size()));
    };
    EXPECT_LT((centroid(paper.Cloud(static_cast<std::int64_t>(i)).string()) -
               centroid(cluttered.Cloud(static_cast<std::int64_t>(i)).string()))
                  .norm(),
              0.01)
        << "sample " << i;
  }
}

// --features describes the cloud as its PCD gives it back (VIEWPOINT to 6
// significant digits, points as float), which is what evaluate reads: the
// stored rows equal the descriptors of the stored files bit for bit, for the
// VFH family (whose viewpoint component reads the camera pose) too. The pose
// a reader loads is not the simulator's: describing the in-memory sample
// would describe something no reader sees.
TEST(Generator, StoredFeaturesDescribeTheFilesAReaderLoads) {
  const Scenario scenario = LoadScenario(test::SourcePath("scenarios/smoke.yaml"));
  const std::string dir = test::MakeScratchDir();
  GenerateOptions o = Options(dir);
  o.count = 5;
  o.features = "vfh-origin,vfh-contact+action,agsf";
  GenerateDataset(scenario, o);
  const auto specs = features::ParseDescriptorList(o.features);
  const DatasetLayout layout{dir};
  const auto rows = ReadSamplesCsv(layout.SamplesCsv().string());
  std::vector<std::int64_t> valid;
  for (const auto& r : rows) {
    if (r.valid()) valid.push_back(r.index);
  }
  ASSERT_EQ(valid.size(), 5u);
  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  const SceneSettings scene = SceneSettingsFor(scenario);
  ModelCache models(catalogue);
  sim::DepthRenderer renderer(scene.intrinsics);
  const features::DescriptorOptions defaults;

  for (std::size_t s = 0; s < specs.size(); ++s) {
    const StoredFeatures stored = ReadStoredFeatures(layout, 5, FeatureStoresOf({specs[s]}).front(), valid);
    EXPECT_TRUE(stored.failed.empty());
    for (std::size_t k = 0; k < valid.size(); ++k) {
      const auto cloud = features::LoadObjectCloud(layout.Cloud(valid[k]).string());
      const auto trajectory = features::LoadTrajectoryCsv(layout.Trajectory(valid[k]).string());
      const auto from_files = DescribeSample(cloud, trajectory, {specs[s]}, defaults).front();
      ASSERT_EQ(from_files.failure, "");
      const Eigen::RowVectorXf row = stored.X.row(static_cast<Eigen::Index>(k));
      EXPECT_EQ(row, Eigen::Map<const Eigen::RowVectorXf>(from_files.values.data(), specs[s].dims))
          << specs[s].name << " sample " << valid[k];
      if (s > 0) continue;
      const SimulatedSample sim = SimulateSample(scenario, catalogue, scene, valid[k], &models, &renderer);
      ASSERT_EQ(sim.cloud->size(), cloud.points->size());
      EXPECT_GT((cloud.X_WC.translation() - scene.X_WC.translation()).norm(), 0.0) << valid[k];
      EXPECT_LT((cloud.X_WC.translation() - scene.X_WC.translation()).norm(), 1e-5) << valid[k];
    }
  }
}

}  // namespace
}  // namespace agpush::pipeline
