#include "agpush/features/grsd.h"

#include "features/synthetic_clouds.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

int Bin(const std::string& a, const std::string& b) {
  const auto names = GrsdFeatureNames("grsd");
  const auto it = std::find(names.begin(), names.end(), "grsd." + a + "-" + b);
  return static_cast<int>(it - names.begin());
}

DescriptorInput Input(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& X_WC,
                      const Trajectory& push) {
  return PrepareDescriptorInput(MakeObjectCloud(points, X_WC), push, std::nullopt, {}, {});
}

// The surface type most voxels have: on a surface most of a voxel's 26
// neighbours are empty, so "<type>-empty" counts the voxels of that type.
std::string DominantType(const Eigen::VectorXf& g) {
  std::string best;
  float most = -1;
  for (const std::string t : {"noise", "plane", "cylinder", "sphere", "edge"}) {
    if (g[Bin(t, "empty")] > most) {
      most = g[Bin(t, "empty")];
      best = t;
    }
  }
  return best;
}

TEST(Grsd, PlaneReadsAsPlane) {
  const DescriptorInput in = Input(test::SamplePlane({-0.1, 0.6}, 0.2, 101, 0.05), test::LookAt({0, 0, 0.8}, {0, 0.7, 0.05}),
                                   test::StraightPush({0, 0.68, 0.06}, {0, 1, 0}, 0.004, 30));
  const Eigen::VectorXf g = ComputeGrsd(in, {});
  ASSERT_EQ(g.size(), kGrsdDims);
  EXPECT_EQ(DominantType(g), "plane");
  // Every voxel is a plane: only plane-plane and plane-empty transitions.
  EXPECT_EQ(g[Bin("plane", "plane")] + g[Bin("plane", "empty")], g.sum());
}

TEST(Grsd, CylinderReadsAsCylinder) {
  // The camera-facing half of a 3 cm radius can, 1.5 mm sampling.
  const DescriptorInput in =
      Input(test::SampleCylinderSide({0, 0.75}, 0.03, 0.12, 64, 81, M_PI, 2 * M_PI), test::LookAt({0, 0, 0.5}, {0, 0.75, 0.06}),
            test::StraightPush({0, 0.65, 0.06}, {0, 1, 0}, 0.004, 40));
  const Eigen::VectorXf g = ComputeGrsd(in, {});
  EXPECT_EQ(DominantType(g), "cylinder");
  EXPECT_GT(g[Bin("cylinder", "cylinder")], 0.8f * (g.sum() - g[Bin("cylinder", "empty")]));
}

TEST(Grsd, SphereReadsAsSphere) {
  const DescriptorInput in =
      Input(test::SampleSphereCap({0, 0.75, 0.05}, 0.05, 20000, {0, -1, 1}, M_PI / 2), test::LookAt({0, 0, 0.5}, {0, 0.75, 0.05}),
            test::StraightPush({0, 0.65, 0.05}, {0, 1, 0}, 0.004, 40));
  const Eigen::VectorXf g = ComputeGrsd(in, {});
  EXPECT_EQ(DominantType(g), "sphere");
  // Only sphere voxels and, at the cap's rim where the radii part, edges.
  EXPECT_EQ(g.head(Bin("sphere", "sphere")).sum(), 0.f) << g.transpose();
  EXPECT_GT(g[Bin("sphere", "sphere")], g[Bin("sphere", "edge")] + g[Bin("edge", "edge")]) << g.transpose();
}

TEST(Grsd, NamesCoverTheUnorderedTypePairs) {
  const auto names = GrsdFeatureNames("grsd");
  ASSERT_EQ(names.size(), 21u);
  EXPECT_EQ(names[0], "grsd.noise-noise");
  EXPECT_EQ(names[6], "grsd.plane-plane");
  EXPECT_EQ(names[20], "grsd.empty-empty");
}

TEST(Grsd, RadiusMustBePositive) {
  GrsdOptions bad;
  bad.radius = 0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::features
