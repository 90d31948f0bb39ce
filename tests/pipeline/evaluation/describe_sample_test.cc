#include "agpush/pipeline/evaluation/describe_sample.h"

#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

// The milk carton pushed through its middle (the real Kinect cloud and push).
struct Milk {
  features::ObjectCloud cloud = features::LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  features::Trajectory push = features::LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv"));
};

TEST(DescribeSample, GivesEachDescriptorsValuesAsTheRegistryComputesThem) {
  const Milk milk;
  const auto specs = features::ParseDescriptorList("agsf,vfh-contact+action");
  const features::DescriptorOptions options;
  const auto results = DescribeSample(milk.cloud, milk.push, specs, options);
  ASSERT_EQ(results.size(), 2u);
  const auto input = features::PrepareDescriptorInput(milk.cloud, milk.push, std::nullopt, options.normals, options.push);
  for (std::size_t s = 0; s < specs.size(); ++s) {
    EXPECT_EQ(results[s].failure, "");
    const Eigen::VectorXf expected = features::ComputeDescriptor(input, specs[s], options);
    EXPECT_EQ(Eigen::Map<const Eigen::VectorXf>(results[s].values.data(), specs[s].dims), expected) << specs[s].name;
  }
  const auto stores = FeatureStoresOf(specs);
  EXPECT_EQ(stores[1].name, "vfh-contact+action");
  EXPECT_EQ(stores[1].dims(), specs[1].dims);
}

// A push that never reaches the cloud fails every descriptor with one reason.
TEST(DescribeSample, AnUndescribableSampleFailsEveryDescriptorWithItsReason) {
  Milk milk;
  for (auto& p : milk.push) p.p_WF.x() += 5.0;  // five metres aside
  const auto results = DescribeSample(milk.cloud, milk.push, features::ParseDescriptorList("agsf,agvfh"), {});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_NE(results[0].failure, "");
  EXPECT_EQ(results[0].failure, results[1].failure);
  EXPECT_TRUE(results[0].values.empty());
}

TEST(DescriptorOptionsKey, ChangesWithAnyOptionAndNamesTheVersion) {
  features::DescriptorOptions a, b;
  EXPECT_EQ(DescriptorOptionsKey(a), DescriptorOptionsKey(b));
  EXPECT_EQ(DescriptorOptionsKey(a).substr(0, 3), "v" + std::to_string(features::kDescriptorVersion) + "-");
  EXPECT_EQ(DescriptorOptionsKey(a).size(), 3u + 16u);
  b.normals.k += 1;
  EXPECT_NE(DescriptorOptionsKey(a), DescriptorOptionsKey(b));
}

}  // namespace
}  // namespace agpush::pipeline
