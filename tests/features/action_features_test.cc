#include "agpush/features/action_features.h"

#include "features/synthetic_clouds.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

TEST(ActionFeatures, AreTheContactAndPushVectorInTheTableFrame) {
  const DescriptorInput in = PrepareDescriptorInput(
      MakeObjectCloud(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.1, 0.2}, 0.01), test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1})),
      test::StraightPush({-0.06, 0.62, 0.08}, {0.6, 0.8, 0}, 0.004, 60), Eigen::Vector3d(0.0, 0.7, 0.08), {}, {});
  const Eigen::VectorXf a = ComputeActionFeatures(in);
  ASSERT_EQ(a.size(), kActionDims);
  EXPECT_FLOAT_EQ(a[0], 0.f);
  EXPECT_FLOAT_EQ(a[1], 0.7f);
  EXPECT_FLOAT_EQ(a[2], 0.08f);
  EXPECT_NEAR(a[3], 0.6f, 1e-6);
  EXPECT_NEAR(a[4], 0.8f, 1e-6);
  EXPECT_NEAR(a[5], 0.f, 1e-6);
  const auto names = ActionFeatureNames();
  EXPECT_EQ(names[0], "action.contact_x");
  EXPECT_EQ(names[4], "action.push_y");
}

}  // namespace
}  // namespace agpush::features
