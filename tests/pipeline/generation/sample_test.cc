#include "agpush/pipeline/generation/sample.h"

#include "agpush/base/files.h"
#include "agpush/sim/catalogue.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

// generate is SimulateSample then WriteSampleFiles: done by hand, sample by
// sample, they give the generated dataset's rows and files byte for byte.
TEST(Sample, SimulatedThenWrittenIsTheGeneratedSample) {
  const Scenario scenario = LoadScenario(test::SourcePath("scenarios/smoke.yaml"));
  const std::string dir = test::MakeScratchDir();
  GenerateOptions o;
  o.out_dir = dir + "/generated";
  o.jobs = 2;
  o.count = 4;
  GenerateDataset(scenario, o);

  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  const SceneSettings scene = SceneSettingsFor(scenario);
  ModelCache models(catalogue);
  sim::DepthRenderer renderer(scene.intrinsics);
  const DatasetLayout generated{dir + "/generated"}, by_hand{dir + "/by-hand"};
  const auto rows = ReadSamplesCsv(generated.SamplesCsv().string());
  ASSERT_EQ(rows.size(), 4u);
  for (std::int64_t i = 0; i < 4; ++i) {
    GenerateProfile profile;
    const SimulatedSample s = SimulateSample(scenario, catalogue, scene, i, &models, &renderer, &profile);
    EXPECT_EQ(FormatSampleRow(s.row), FormatSampleRow(rows[static_cast<std::size_t>(i)]));
    ASSERT_TRUE(s.cloud && s.depth) << i;
    EXPECT_EQ(static_cast<std::int64_t>(s.cloud->size()), s.row.points);
    EXPECT_GT(profile.physics, 0);
    EXPECT_GT(profile.segment, 0);
    EXPECT_EQ(profile.depth_png, 0);  // nothing written yet
    WriteSampleFiles(by_hand, s, sim::DepthPngOptions{}, &profile);
    EXPECT_GT(profile.depth_png, 0);
    for (const auto& path : {by_hand.Cloud(i), by_hand.Depth(i), by_hand.Trajectory(i), by_hand.Poses(i)}) {
      const auto twin = generated.root / std::filesystem::relative(path, by_hand.root);
      EXPECT_EQ(base::ReadTextFile(path.string(), "by hand"), base::ReadTextFile(twin.string(), "generated")) << path;
    }
  }
  // Without depth options no PNG is written.
  const SimulatedSample s = SimulateSample(scenario, catalogue, scene, 0, &models, &renderer);
  const DatasetLayout no_depth{dir + "/no-depth"};
  WriteSampleFiles(no_depth, s, std::nullopt);
  EXPECT_FALSE(std::filesystem::exists(no_depth.Depth(0)));
  EXPECT_TRUE(std::filesystem::exists(no_depth.Cloud(0)));
}

}  // namespace
}  // namespace agpush::pipeline
