#include "agpush/features/pfh.h"

#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/features/pfh.h>
#include <pcl/features/pfh_tools.h>

#include <algorithm>
#include <cmath>
#include <random>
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

// PCL's own bin of a pair: pcl::computePairFeatures, binned as
// pcl::PFHEstimation::computePointPFHSignature bins it.
int PclPairBin(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1, const Eigen::Vector4f& p2, const Eigen::Vector4f& n2) {
  float f1, f2, f3, f4;
  if (!pcl::computePairFeatures(p1, n1, p2, n2, f1, f2, f3, f4)) return -1;
  const float d_pi = 1.0f / (2.0f * static_cast<float>(M_PI));
  auto bin = [](double raw) { return std::clamp(static_cast<int>(std::floor(5 * raw)), 0, 4); };
  return bin((f1 + M_PI) * d_pi) + 5 * bin((f2 + 1.0) * 0.5) + 25 * bin((f3 + 1.0) * 0.5);
}

TEST(Pfh, PairBinEqualsPclsOnEveryPairOfTheKinectPairSet) {
  const DescriptorInput in = Milk();
  std::vector<Eigen::Vector4f> p, n;
  for (int i : PfhSubsample(in, 500)) {
    p.push_back((*in.cloud.points)[static_cast<std::size_t>(i)].getVector4fMap());
    n.push_back((*in.normals)[static_cast<std::size_t>(i)].getNormalVector4fMap());
  }
  std::set<int> bins;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      const int ours = PfhPairBin(p[i], n[i], p[j], n[j]);
      ASSERT_EQ(ours, PclPairBin(p[i], n[i], p[j], n[j])) << i << ", " << j;
      bins.insert(ours);
    }
  }
  EXPECT_GT(bins.size(), 60u);
  EXPECT_EQ(*bins.begin(), -1);  // i == j
}

// Pairs built on the bin edges: n2 at theta = edge ± a few ulps in the Darboux
// frame of (p1, n1, p2), at ±π, and with |cos| of both normals to the line
// equal or nearly equal (the swap test).
TEST(Pfh, PairBinEqualsPclsOnTheBinEdges) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  int compared = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector4f p1(unit(rng), unit(rng), unit(rng), 1.f), p2(unit(rng), unit(rng), unit(rng), 1.f);
    Eigen::Vector3f u3(unit(rng), unit(rng), unit(rng));
    u3.normalize();
    const Eigen::Vector3f d = (p2 - p1).head<3>().normalized();
    const Eigen::Vector3f v3 = d.cross(u3).normalized(), w3 = u3.cross(v3);
    const Eigen::Vector4f n1(u3.x(), u3.y(), u3.z(), 0.f);
    for (int edge = 0; edge <= 5; ++edge) {
      const double t0 = -M_PI + edge * 2 * M_PI / 5;
      for (int k = -3; k <= 3; ++k) {
        const double t = t0 + k * 1e-7;
        const double alpha = unit(rng);  // the v component, so that f2 varies too
        const Eigen::Vector3f n2 = (std::sqrt(1 - alpha * alpha) * (std::cos(t) * u3.cast<double>() + std::sin(t) * w3.cast<double>()) +
                                    alpha * v3.cast<double>()).cast<float>();
        for (const Eigen::Vector3f& m : {n2, Eigen::Vector3f(-n2), Eigen::Vector3f(n2.x(), n2.y(), 0.f)}) {
          const Eigen::Vector4f n2_4(m.x(), m.y(), m.z(), 0.f);
          ASSERT_EQ(PfhPairBin(p1, n1, p2, n2_4), PclPairBin(p1, n1, p2, n2_4)) << trial << " edge " << edge << " k " << k;
          ASSERT_EQ(PfhPairBin(p2, n2_4, p1, n1), PclPairBin(p2, n2_4, p1, n1)) << trial << " edge " << edge << " k " << k;
          ++compared;
        }
      }
    }
    // Mirror normals: |n1·d| == |n2·d|, the swap test on a tie.
    const Eigen::Vector3f mirror = u3 - 2 * u3.dot(d) * d;
    const Eigen::Vector4f n_m(-mirror.x(), -mirror.y(), -mirror.z(), 0.f);
    ASSERT_EQ(PfhPairBin(p1, n1, p2, n_m), PclPairBin(p1, n1, p2, n_m)) << trial;
    // The normal along the line: PCL skips the pair.
    const Eigen::Vector4f along(d.x(), d.y(), d.z(), 0.f);
    ASSERT_EQ(PfhPairBin(p1, along, p2, n1), PclPairBin(p1, along, p2, n1)) << trial;
  }
  EXPECT_EQ(compared, 3000 * 6 * 7 * 3);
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
