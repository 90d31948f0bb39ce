#include "agpush/features/omsegi.h"

#include "features/synthetic_clouds.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

DescriptorInput Input(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& X_WC,
                      const Trajectory& push) {
  return PrepareDescriptorInput(MakeObjectCloud(points, X_WC), push, std::nullopt, {}, {});
}

// A flat 20 × 20 cm square at z = 0.05 seen from above: every normal is +z
// (octant "+++", bin 0). The enclosing cube (side 0.2) is centred on the
// square, so the square lies on the cube's mid-plane in z, which is the lower
// edge of the upper half: half-open cells put it in iz = 1.
TEST(OmsEgi, FlatSquareFillsTheUpperOctantsWithOneBin) {
  const DescriptorInput in = Input(test::SamplePlane({-0.1, 0.6}, 0.2, 41, 0.05), test::LookAt({0, 0, 0.8}, {0, 0.7, 0.05}),
                                   test::StraightPush({0, 0.68, 0.06}, {0, 1, 0}, 0.004, 30));
  const Eigen::VectorXf f = ComputeOmsEgi(in, 2);
  ASSERT_EQ(f.size(), 72);
  // The normals are (0, 0, 1) up to the sign of zero: find the octant once.
  auto octant = [](const pcl::Normal& n) {
    return (n.normal_x < 0 ? 1 : 0) + (n.normal_y < 0 ? 2 : 0) + (n.normal_z < 0 ? 4 : 0);
  };
  const int b = octant((*in.normals)[0]);
  for (const auto& n : *in.normals) {
    ASSERT_NEAR(n.normal_z, 1.f, 1e-6);
    ASSERT_EQ(octant(n), b);
  }
  Eigen::VectorXf expected = Eigen::VectorXf::Zero(72);
  expected[b] = 1;  // level 0
  for (int c = 4; c < 8; ++c) expected[8 * (1 + c) + b] = 1;  // level-1 cells with iz = 1
  for (int i = 0; i < 72; ++i) EXPECT_NEAR(f[i], expected[i], 1e-6) << i;
}

// Two faces of a box seen from the front: the front (normal −y, "n+-+") and
// the top (+z, "n+++"). Each cell's histogram is the share of its points.
TEST(OmsEgi, PerCellHistogramsAreNormalisedShares) {
  const DescriptorInput in = Input(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.1, 0.2}, 0.005),
                                   test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1}),
                                   test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.004, 40));
  const Eigen::VectorXf f = ComputeOmsEgi(in, 3);
  ASSERT_EQ(f.size(), 584);
  for (int c = 0; c < 73; ++c) {
    const float sum = f.segment<8>(8 * c).sum();
    EXPECT_TRUE(sum == 0.f || std::abs(sum - 1.f) < 1e-5f) << c << " " << sum;
  }
  // Level 0: count by hand the normals' octants.
  Eigen::VectorXf level0 = Eigen::VectorXf::Zero(8);
  for (const auto& n : *in.normals) {
    level0[(n.normal_x < 0 ? 1 : 0) + (n.normal_y < 0 ? 2 : 0) + (n.normal_z < 0 ? 4 : 0)] += 1;
  }
  level0 /= static_cast<float>(in.size());
  EXPECT_TRUE(f.head<8>().isApprox(level0, 1e-6f));
  EXPECT_GT(f[2], 0.2f);  // the front face, +x −y +z
}

TEST(OmsEgi, NamesSpellTheOctantSigns) {
  const auto names = OmsEgiFeatureNames("omsegi-3", 3);
  ASSERT_EQ(names.size(), 584u);
  EXPECT_EQ(names[0], "omsegi-3.l0.c0.n+++");
  EXPECT_EQ(names[2], "omsegi-3.l0.c0.n+-+");
  EXPECT_EQ(names[7], "omsegi-3.l0.c0.n---");
  EXPECT_EQ(names[8 * (9 + 5) + 1], "omsegi-3.l2.c5.n-++");
}

}  // namespace
}  // namespace agpush::features
