#include "agpush/features/pfh.h"

#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/features/pfh.h>

#include <set>

namespace agpush::features {
namespace {

DescriptorInput Milk() {
  return PrepareDescriptorInput(LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")),
                                LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), std::nullopt, {}, {});
}

// The pair set as a PCL cloud: query first, then the subsample.
Eigen::VectorXf PclPfh(const DescriptorInput& in, const Eigen::Vector3f& q, const Eigen::Vector3f& qn) {
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::PointCloud<pcl::Normal> normals;
  points.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  normals.push_back(pcl::Normal(qn.x(), qn.y(), qn.z()));
  for (int i : PfhSubsample(in, 500)) {
    points.push_back((*in.cloud.points)[static_cast<std::size_t>(i)]);
    normals.push_back((*in.normals)[static_cast<std::size_t>(i)]);
  }
  pcl::Indices all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  pcl::PFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::PFHSignature125> pfh;
  Eigen::VectorXf hist(125);
  pfh.computePointPFHSignature(points, normals, all, 5, hist);
  return hist;
}

TEST(Pfh, CentroidQueryEqualsPclPfhEstimationOnTheSamePairSet) {
  const DescriptorInput in = Milk();
  Eigen::Vector3f mean_n = Eigen::Vector3f::Zero();
  for (const auto& n : *in.normals) mean_n += n.getNormalVector3fMap();
  const Eigen::VectorXf ours = ComputePfh(in, PfhQuery::kCentroid, {});
  const Eigen::VectorXf pcl = PclPfh(in, in.centroid_W, mean_n.normalized());
  ASSERT_EQ(ours.size(), 125);
  for (int i = 0; i < 125; ++i) EXPECT_EQ(ours[i], pcl[i]) << i;
  EXPECT_NEAR(ours.sum(), 100.f, 1e-2);
}

TEST(Pfh, ContactQueryEqualsPclWithTheContactAndPushVector) {
  const DescriptorInput in = Milk();
  const Eigen::VectorXf ours = ComputePfh(in, PfhQuery::kContact, {});
  const Eigen::VectorXf pcl = PclPfh(in, in.push.p_Wc.cast<float>(), in.push.n_W.cast<float>());
  for (int i = 0; i < 125; ++i) EXPECT_EQ(ours[i], pcl[i]) << i;
  EXPECT_GT((ours - ComputePfh(in, PfhQuery::kCentroid, {})).cwiseAbs().sum(), 1.f);
}

TEST(Pfh, SubsampleIsAFirstPointPerVoxelSetOfAtMostTheCap) {
  const DescriptorInput in = Milk();
  const std::vector<int> s = PfhSubsample(in, 500);
  EXPECT_LE(s.size(), 500u);
  EXPECT_GT(s.size(), 350u);  // the 10 % leaf steps never overshoot by much
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), s.size());
  EXPECT_EQ(PfhSubsample(in, 500), s);  // deterministic
  // A cloud under the cap is used whole.
  const DescriptorInput small = PrepareDescriptorInput(
      MakeObjectCloud(test::SampleBoxFaces({-0.05, 0.7, 0}, {0.1, 0.1, 0.2}, 0.02), test::LookAt({0, 0, 0.5}, {0, 0.75, 0.1})),
      test::StraightPush({0, 0.6, 0.1}, {0, 1, 0}, 0.004, 40), std::nullopt, {}, {});
  EXPECT_EQ(PfhSubsample(small, 500).size(), small.size());
}

TEST(Pfh, CapBelowTwoIsAnError) {
  PfhOptions bad;
  bad.max_pair_points = 1;
  EXPECT_THROW(ComputePfh(Milk(), PfhQuery::kCentroid, bad), std::invalid_argument);
}

TEST(Pfh, NamesFollowPclBinOrder) {
  const auto names = PfhFeatureNames("pfh-centroid");
  ASSERT_EQ(names.size(), 125u);
  EXPECT_EQ(names[0], "pfh-centroid.theta0_alpha0_phi0");
  EXPECT_EQ(names[1 + 5 * 2 + 25 * 3], "pfh-centroid.theta1_alpha2_phi3");
}

}  // namespace
}  // namespace agpush::features
