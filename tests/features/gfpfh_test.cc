#include "agpush/features/gfpfh.h"

#include "features/synthetic_clouds.h"

#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/features/gfpfh.h>
#include <pcl/octree/octree_search.h>

namespace agpush::features {
namespace {

DescriptorInput Input(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& X_WC,
                      const Trajectory& push) {
  return PrepareDescriptorInput(MakeObjectCloud(points, X_WC), push, std::nullopt, {}, {});
}

std::vector<double> ClassShares(const DescriptorInput& in) {
  std::vector<double> count(kGfpfhClasses + 1, 0.0);
  for (auto c : GfpfhSurfaceClasses(in, {})) count[c] += 1.0;
  for (double& c : count) c /= static_cast<double>(in.size());
  return count;
}

// pcl::GFPFHEstimation itself over agpush's classes: what ComputeGfpfh
// reimplements without PCL's per-line allocations and repeated leaf lookups.
Eigen::VectorXf PclGfpfh(const DescriptorInput& in, const GfpfhOptions& options) {
  const auto classes = GfpfhSurfaceClasses(in, options);
  auto labels = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& p = (*in.cloud.points)[i];
    pcl::PointXYZL l;
    l.x = p.x;
    l.y = p.y;
    l.z = p.z;
    l.label = classes[i];
    labels->push_back(l);
  }
  pcl::GFPFHEstimation<pcl::PointXYZ, pcl::PointXYZL, pcl::GFPFHSignature16> gfpfh;
  gfpfh.setInputCloud(in.cloud.points);
  gfpfh.setInputLabels(labels);
  gfpfh.setOctreeLeafSize(options.octree_leaf);
  gfpfh.setNumberOfClasses(kGfpfhClasses);
  gfpfh.setSearchMethod(in.tree);
  gfpfh.setKSearch(1);
  pcl::PointCloud<pcl::GFPFHSignature16> out;
  gfpfh.compute(out);
  return Eigen::Map<const Eigen::VectorXf>(out[0].histogram, kGfpfhDims);
}

TEST(Gfpfh, EqualsPclsGfpfhEstimation) {
  const ObjectCloud milk = LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  const DescriptorInput real = PrepareDescriptorInput(
      milk, LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), std::nullopt, {}, {});
  for (const double leaf : {0.02, 0.01, 0.035}) {
    GfpfhOptions options;
    options.octree_leaf = leaf;
    const Eigen::VectorXf ours = ComputeGfpfh(real, options);
    EXPECT_EQ(ours, PclGfpfh(real, options)) << "leaf " << leaf;
    EXPECT_GT(ours.sum(), 100.f) << "leaf " << leaf;
  }
  const DescriptorInput box = Input(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.12, 0.2}, 0.004),
                                    test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1}),
                                    test::StraightPush({-0.1, 0.76, 0.1}, {1, 0, 0}, 0.004, 40));
  EXPECT_EQ(ComputeGfpfh(box, {}), PclGfpfh(box, {}));
}

TEST(Gfpfh, PlaneIsAllUpFacing) {
  const DescriptorInput in = Input(test::SamplePlane({-0.1, 0.6}, 0.2, 101, 0.05), test::LookAt({0, 0, 0.8}, {0, 0.7, 0.05}),
                                   test::StraightPush({0, 0.68, 0.06}, {0, 1, 0}, 0.004, 30));
  EXPECT_DOUBLE_EQ(ClassShares(in)[1], 1.0);
  // One class everywhere: the histogram counts every pair of occupied leaves.
  pcl::octree::OctreePointCloudSearch<pcl::PointXYZ> octree(0.02);
  octree.setInputCloud(in.cloud.points);
  octree.addPointsFromInputCloud();
  const double leaves = static_cast<double>(octree.getLeafCount());
  const Eigen::VectorXf g = ComputeGfpfh(in, {});
  ASSERT_EQ(g.size(), kGfpfhDims);
  EXPECT_DOUBLE_EQ(g.cast<double>().sum(), leaves * (leaves - 1) / 2);
}

TEST(Gfpfh, CylinderWallIsSideFacing) {
  const DescriptorInput in =
      Input(test::SampleCylinderSide({0, 0.75}, 0.03, 0.12, 64, 81, M_PI, 2 * M_PI), test::LookAt({0, 0, 0.5}, {0, 0.75, 0.06}),
            test::StraightPush({0, 0.65, 0.06}, {0, 1, 0}, 0.004, 40));
  EXPECT_GT(ClassShares(in)[3], 0.97);
}

// A hemisphere seen from above: n_z = cos(polar) is uniform on [0, 1] over
// its area (Archimedes), so the shares are 1 − cos 30°, cos 30° − 0.5, 0.5.
TEST(Gfpfh, HemisphereSharesFollowTheArea) {
  const DescriptorInput in =
      Input(test::SampleSphereCap({0, 0.75, 0.05}, 0.05, 40000, {0, 0, 1}, M_PI / 2), test::LookAt({0, 0.75, 0.8}, {0, 0.75, 0.05}),
            test::StraightPush({0, 0.65, 0.06}, {0, 1, 0}, 0.004, 40));
  const auto share = ClassShares(in);
  EXPECT_NEAR(share[1], 1 - std::cos(M_PI / 6), 0.02);
  EXPECT_NEAR(share[2], std::cos(M_PI / 6) - 0.5, 0.02);
  EXPECT_NEAR(share[3], 0.5, 0.02);
  EXPECT_LT(share[4] + share[5], 0.02);
  EXPECT_EQ(ComputeGfpfh(in, {}).size(), kGfpfhDims);
}

TEST(Gfpfh, ACloudInOneLeafIsAnError) {
  pcl::PointCloud<pcl::PointXYZ> tiny;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      tiny.push_back(pcl::PointXYZ(0.001f * static_cast<float>(i), 0.7f + 0.001f * static_cast<float>(j), 0.05f));
  const DescriptorInput in = Input(tiny, test::LookAt({0, 0, 0.5}, {0, 0.7, 0.05}),
                                   test::StraightPush({0.001, 0.65, 0.051}, {0, 1, 0}, 0.004, 40));
  EXPECT_THROW_MESSAGE(ComputeGfpfh(in, {}), std::invalid_argument, ::testing::HasSubstr("occupies 1 octree leaf"));
}

}  // namespace
}  // namespace agpush::features
