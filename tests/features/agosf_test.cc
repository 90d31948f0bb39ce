#include "agpush/features/agosf.h"

#include "agpush/features/octree_cells.h"
#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

// test::GridPushInput(): the tight box spans 0.06 per axis, so each level-2
// cell (n = 4) holds exactly one point.
DescriptorInput GridInput() { return test::GridPushInput(); }

TEST(Agosf, DimensionsPerDepth) {
  const DescriptorInput in = GridInput();
  const int expected[] = {8, 72, 584, 4680};
  for (int d = 1; d <= 4; ++d) {
    EXPECT_EQ(ComputeAgosf(in, d, Grounding::kAction, {}).size(), expected[d - 1]);
    EXPECT_EQ(AgosfFeatureNames("agosf-" + std::to_string(d), d).size(), static_cast<std::size_t>(expected[d - 1]));
  }
}

TEST(Agosf, CountsAndCentroidsByHand) {
  const DescriptorInput in = GridInput();
  const Eigen::VectorXf f = ComputeAgosf(in, 3, Grounding::kAction, {});
  auto cell = [&](int global) { return f.segment<8>(8 * global); };
  // Level 0: all 64 points; centroid of the grid (0, 0.74, 0.04) minus p_c (0, 0.71, 0.01).
  EXPECT_FLOAT_EQ(cell(0)[6], 64.f);
  EXPECT_NEAR(cell(0)[3], 0.0f, 1e-6);
  EXPECT_NEAR(cell(0)[4], 0.03f, 1e-6);
  EXPECT_NEAR(cell(0)[5], 0.03f, 1e-6);
  // Level 1, cell (ix=1, iy=0, iz=1) = 1 + 2·(0 + 2·1) = 5: 8 points at
  // x ∈ {0.01, 0.03}, y ∈ {0.71, 0.73}, z ∈ {0.05, 0.07}.
  EXPECT_FLOAT_EQ(cell(1 + 5)[6], 8.f);
  EXPECT_NEAR(cell(1 + 5)[3], 0.02f, 1e-6);
  EXPECT_NEAR(cell(1 + 5)[4], 0.72f - 0.71f, 1e-6);
  EXPECT_NEAR(cell(1 + 5)[5], 0.06f - 0.01f, 1e-6);
  // Level 2, cell (3, 2, 1) = 3 + 4·(2 + 4·1) = 27: the point (0.03, 0.75, 0.03).
  EXPECT_FLOAT_EQ(cell(9 + 27)[6], 1.f);
  EXPECT_NEAR(cell(9 + 27)[3], 0.03f, 1e-6);
  EXPECT_NEAR(cell(9 + 27)[4], 0.04f, 1e-6);
  EXPECT_NEAR(cell(9 + 27)[5], 0.02f, 1e-6);
  for (int c = 9; c < 73; ++c) EXPECT_FLOAT_EQ(cell(c)[6], 1.f) << c;
  // Mean normal is unit; curvature is the mean of the points' curvatures.
  EXPECT_NEAR(cell(0).head<3>().norm(), 1.f, 1e-5);
  EXPECT_NEAR(cell(0)[7], in.curvature.mean(), 1e-6);
}

TEST(Agosf, EmptyCellsAreZeroAndFractionsAreAnOption) {
  // An L-shaped cloud: the box faces leave the back-bottom octants empty.
  const ObjectCloud cloud = MakeObjectCloud(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.1, 0.2}, 0.005),
                                            test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1}));
  const DescriptorInput in =
      PrepareDescriptorInput(cloud, test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.004, 40), std::nullopt, {}, {});
  AgosfOptions fraction;
  fraction.count_as_fraction = true;
  const Eigen::VectorXf raw = ComputeAgosf(in, 3, Grounding::kAction, {});
  const Eigen::VectorXf frac = ComputeAgosf(in, 3, Grounding::kAction, fraction);
  int empty = 0;
  for (int c = 0; c < 73; ++c) {
    const auto v = raw.segment<8>(8 * c);
    if (v[6] == 0) {
      ++empty;
      EXPECT_TRUE(v.isZero(0)) << c;
    }
    EXPECT_NEAR(frac[8 * c + 6], raw[8 * c + 6] / static_cast<float>(in.size()), 1e-7);
  }
  // Level-2 cells strictly inside the hollow (1..2 along x and y, 0..2 in z) hold no point.
  EXPECT_GE(empty, 12);
  EXPECT_FLOAT_EQ(raw[6], static_cast<float>(in.size()));
}

TEST(Agosf, NonGroundedMeasuresFromTheCentroid) {
  const DescriptorInput in = GridInput();
  const Eigen::VectorXf g = ComputeAgosf(in, 2, Grounding::kAction, {});
  const Eigen::VectorXf n = ComputeAgosf(in, 2, Grounding::kCentroid, {});
  EXPECT_NEAR(n.segment<3>(3).norm(), 0.f, 1e-6);
  const Eigen::Vector3f shift = g.segment<3>(3);  // p_c → centroid
  for (int c = 0; c < 9; ++c) {
    EXPECT_TRUE((g.segment<3>(8 * c + 3) - n.segment<3>(8 * c + 3)).isApprox(shift, 1e-5f)) << c;
    EXPECT_EQ(g.segment<3>(8 * c), n.segment<3>(8 * c));
    EXPECT_EQ(g.segment<2>(8 * c + 6), n.segment<2>(8 * c + 6));
  }
}

class AgosfInvariance : public ::testing::Test {
 protected:
  static Eigen::VectorXf Describe(const Eigen::Isometry3d& X) {
    const auto milk = test::QuantizedMilk(X);
    return ComputeAgosf(PrepareDescriptorInput(milk.cloud, milk.trajectory, std::nullopt, {}, {}), 3, Grounding::kAction, {});
  }
};

TEST_F(AgosfInvariance, QuarterTurnAndBinaryTranslationChangeNothing) {
  const Eigen::VectorXf a = Describe(Eigen::Isometry3d::Identity());
  const Eigen::VectorXf b = Describe(test::YawThenTranslate(M_PI / 2, {0.5, -0.25, 0.125}));
  ASSERT_EQ(a.size(), 584);
  for (int i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << i;
}

TEST_F(AgosfInvariance, ArbitraryYawMovesAtMostOnePointPerCell) {
  const Eigen::VectorXf a = Describe(Eigen::Isometry3d::Identity());
  const Eigen::VectorXf b = Describe(test::YawThenTranslate(0.7, {0.31, -0.17, 0.0}));
  for (int c = 0; c < 73; ++c) {
    EXPECT_LE(std::abs(a[8 * c + 6] - b[8 * c + 6]), 1.f) << c;
    if (a[8 * c + 6] == b[8 * c + 6] && a[8 * c + 6] > 0) {
      EXPECT_TRUE(a.segment<3>(8 * c + 3).isApprox(b.segment<3>(8 * c + 3), 1e-3f)) << c;
    }
  }
}

}  // namespace
}  // namespace agpush::features
