#include "agpush/features/agsf.h"

#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

DescriptorInput GridInput() { return test::GridPushInput(); }

TEST(Agsf, PartCentroidsByHand) {
  const DescriptorInput in = GridInput();
  const Eigen::VectorXf f = ComputeAgsf(in, Grounding::kAction);
  ASSERT_EQ(f.size(), kAgsfDims);
  auto part = [&](int i) { return Eigen::Vector3f(f.segment<3>(5 * i)); };
  // Centroid (0, 0.74, 0.04) − p_c = (0, 0.03, 0.03); each half of 32 points
  // moves 0.02 along its axis.
  EXPECT_TRUE(part(0).isApprox(Eigen::Vector3f(0, 0.03f, 0.03f), 1e-5f));
  EXPECT_TRUE(part(1).isApprox(Eigen::Vector3f(-0.02f, 0.03f, 0.03f), 1e-5f));  // x_lo
  EXPECT_TRUE(part(2).isApprox(Eigen::Vector3f(0.02f, 0.03f, 0.03f), 1e-5f));   // x_hi
  EXPECT_TRUE(part(3).isApprox(Eigen::Vector3f(0, 0.01f, 0.03f), 1e-5f));       // y_lo
  EXPECT_TRUE(part(4).isApprox(Eigen::Vector3f(0, 0.05f, 0.03f), 1e-5f));       // y_hi
  EXPECT_TRUE(part(5).isApprox(Eigen::Vector3f(0, 0.03f, 0.01f), 1e-5f));       // z_lo
  EXPECT_TRUE(part(6).isApprox(Eigen::Vector3f(0, 0.03f, 0.05f), 1e-5f));       // z_hi
  EXPECT_FLOAT_EQ(f[4], 1.f);
  for (int i = 1; i < 7; ++i) EXPECT_FLOAT_EQ(f[5 * i + 4], 0.5f) << i;
  EXPECT_NEAR(f[3], in.curvature.mean(), 1e-6);
}

TEST(Agsf, NonGroundedCentresOnTheCentroid) {
  const DescriptorInput in = GridInput();
  const Eigen::VectorXf f = ComputeAgsf(in, Grounding::kCentroid);
  EXPECT_NEAR(f.head<3>().norm(), 0.f, 1e-6);
  EXPECT_TRUE(Eigen::Vector3f(f.segment<3>(5)).isApprox(Eigen::Vector3f(-0.02f, 0, 0), 1e-4f));
}

TEST(Agsf, EmptyPartIsZero) {
  // All points on one plane x = const: the x_lo half (x < c_x) is empty.
  pcl::PointCloud<pcl::PointXYZ> wall;
  for (int j = 0; j < 10; ++j)
    for (int k = 0; k < 10; ++k) wall.push_back(pcl::PointXYZ(0.f, 0.7f + 0.01f * static_cast<float>(j), 0.01f * static_cast<float>(k)));
  const DescriptorInput in = PrepareDescriptorInput(MakeObjectCloud(wall, test::LookAt({0.5, 0.5, 0.5}, {0, 0.75, 0.05})),
                                                    test::StraightPush({0, 0.6, 0.05}, {0, 1, 0}, 0.005, 40),
                                                    std::nullopt, {}, {});
  const Eigen::VectorXf f = ComputeAgsf(in, Grounding::kAction);
  EXPECT_EQ(Eigen::VectorXf(f.segment<5>(5)), Eigen::VectorXf::Zero(5));
  EXPECT_FLOAT_EQ(f[5 * 2 + 4], 1.f);
}

TEST(Agsf, InvariantUnderAQuarterTurnAndBinaryTranslation) {
  auto describe = [](const Eigen::Isometry3d& X) {
    const auto milk = test::QuantizedMilk(X);
    return ComputeAgsf(PrepareDescriptorInput(milk.cloud, milk.trajectory, std::nullopt, {}, {}), Grounding::kAction);
  };
  const Eigen::VectorXf a = describe(Eigen::Isometry3d::Identity());
  const Eigen::VectorXf b = describe(test::YawThenTranslate(M_PI / 2, {0.5, -0.25, 0.125}));
  for (int i = 0; i < kAgsfDims; ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << i;
  const Eigen::VectorXf c = describe(test::YawThenTranslate(2.1, {-0.3, 0.2, 0.0}));
  for (int i = 0; i < kAgsfDims; ++i) EXPECT_NEAR(a[i], c[i], 1e-4) << i;
}

TEST(Agsf, Names) {
  const auto names = AgsfFeatureNames("agsf");
  ASSERT_EQ(names.size(), 35u);
  EXPECT_EQ(names[0], "agsf.all.centroid_x");
  EXPECT_EQ(names[9], "agsf.x_lo.fraction");
  EXPECT_EQ(names[34], "agsf.z_hi.fraction");
}

}  // namespace
}  // namespace agpush::features
