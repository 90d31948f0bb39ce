#include "agpush/features/vfh.h"

#include "features/synthetic_clouds.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/features/vfh.h>

#include <cmath>

namespace agpush::features {
namespace {

constexpr int kTheta = 0, kAlpha = 45, kPhi = 90, kDist = 135, kView = 180;

DescriptorInput Milk() {
  return PrepareDescriptorInput(LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")),
                                LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), std::nullopt, {}, {});
}

// The quantised carton moved by X, with or without its camera.
DescriptorInput MovedMilk(const Eigen::Isometry3d& X, bool move_camera = true, bool quantize = true) {
  test::MilkScene milk = quantize ? test::QuantizedMilk(X)
                                  : test::MilkScene{test::Transform(LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")), X),
                                                    test::Transform(LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), X)};
  if (!move_camera) milk.cloud = MakeObjectCloud(*milk.cloud.points, test::QuantizedMilk().cloud.X_WC);
  return PrepareDescriptorInput(milk.cloud, milk.trajectory, std::nullopt, {}, {});
}

Eigen::VectorXf PclVfh(const DescriptorInput& in, const Eigen::Vector3d& viewpoint) {
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(in.cloud.points);
  vfh.setInputNormals(in.normals);
  vfh.setSearchMethod(in.tree);
  vfh.setViewPoint(static_cast<float>(viewpoint.x()), static_cast<float>(viewpoint.y()), static_cast<float>(viewpoint.z()));
  vfh.setNormalizeBins(false);
  vfh.setNormalizeDistance(false);
  vfh.setFillSizeComponent(true);
  pcl::PointCloud<pcl::VFHSignature308> out;
  vfh.compute(out);
  return Eigen::Map<const Eigen::VectorXf>(out[0].histogram, 308);
}

void ExpectBlockEq(const Eigen::VectorXf& a, const Eigen::VectorXf& b, int start, int size, const char* what) {
  for (int i = start; i < start + size; ++i) EXPECT_EQ(a[i], b[i]) << what << " bin " << i - start;
}

int MaxBinDifference(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return static_cast<int>((a - b).cwiseAbs().maxCoeff());
}

TEST(Vfh, EqualsPclBinForBinWithPcl111Binning) {
  const DescriptorInput in = Milk();
  VfhOptions pcl111;
  pcl111.binning = VfhAngleBinning::kPcl111;
  const Eigen::VectorXf ours = ComputeVfh(in, VfhViewpoint::kCamera, pcl111);
  const Eigen::VectorXf pcl = PclVfh(in, in.cloud.X_WC.translation());
  ExpectBlockEq(ours, pcl, 0, 308, "vfh-origin");
  EXPECT_EQ(ours.sum(), pcl.sum());
  const Eigen::VectorXf ours_contact = ComputeVfh(in, VfhViewpoint::kContact, pcl111);
  ExpectBlockEq(ours_contact, PclVfh(in, in.push.p_Wc), 0, 308, "vfh-contact");
}

TEST(Vfh, DefaultDiffersFromPclOnlyInTheCosineBlocks) {
  const DescriptorInput in = Milk();
  const Eigen::VectorXf ours = ComputeVfh(in, VfhViewpoint::kCamera, {});
  const Eigen::VectorXf pcl = PclVfh(in, in.cloud.X_WC.translation());
  ExpectBlockEq(ours, pcl, kTheta, 45, "theta");
  ExpectBlockEq(ours, pcl, kDist, 45, "dist");
  ExpectBlockEq(ours, pcl, kView, 128, "view");
  // PCL >= 1.11 squeezes the cosines into the middle third of the bins.
  EXPECT_EQ(pcl.segment(kAlpha, 15).sum() + pcl.segment(kAlpha + 30, 15).sum(), 0.f);
  EXPECT_GT(ours.segment(kAlpha, 15).sum() + ours.segment(kAlpha + 30, 15).sum(), 0.f);
  EXPECT_EQ(ours.segment(kAlpha, 45).sum(), pcl.segment(kAlpha, 45).sum());
  EXPECT_EQ(ours.segment(kPhi, 45).sum(), pcl.segment(kPhi, 45).sum());
}

// The cosine blocks recomputed from scratch in double precision: PCL's pair
// features with the swap, binned (f + 1)/2 as in PCL <= 1.10.
TEST(Vfh, CosineBlocksMatchABruteForceInDouble) {
  const DescriptorInput in = Milk();
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), nc = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < in.size(); ++i) {
    c += (*in.cloud.points)[i].getVector3fMap().cast<double>();
    nc += (*in.normals)[i].getNormalVector3fMap().cast<double>();
  }
  c /= static_cast<double>(in.size());
  nc /= static_cast<double>(in.size());
  Eigen::VectorXf alpha = Eigen::VectorXf::Zero(45), phi = Eigen::VectorXf::Zero(45);
  for (std::size_t i = 0; i < in.size(); ++i) {
    Eigen::Vector3d p1 = c, n1 = nc, p2 = (*in.cloud.points)[i].getVector3fMap().cast<double>();
    Eigen::Vector3d n2 = (*in.normals)[i].getNormalVector3fMap().cast<double>();
    Eigen::Vector3d d = p2 - p1;
    const double len = d.norm();
    double f3 = n1.dot(d) / len;
    if (std::acos(std::abs(f3)) > std::acos(std::abs(n2.dot(d) / len))) {
      std::swap(n1, n2);
      d = -d;
      f3 = n1.dot(d) / len;
    }
    const Eigen::Vector3d v = d.cross(n1).normalized();
    const double f2 = v.dot(n2);
    alpha[std::clamp(static_cast<int>(std::floor(45 * (f2 + 1) / 2)), 0, 44)] += 1;
    phi[std::clamp(static_cast<int>(std::floor(45 * (f3 + 1) / 2)), 0, 44)] += 1;
  }
  // Float and double disagree only for the few points that sit on a bin edge
  // or on PCL's swap tie |n1·d| = |n2·d|: at most 0.1 % of the points move.
  const Eigen::VectorXf ours = ComputeVfh(in, VfhViewpoint::kCamera, {});
  EXPECT_EQ(ours.segment(kAlpha, 45).sum(), alpha.sum());
  EXPECT_LE((ours.segment(kAlpha, 45) - alpha).cwiseAbs().sum() / 2, 0.001f * static_cast<float>(in.size()));
  EXPECT_LE((ours.segment(kPhi, 45) - phi).cwiseAbs().sum() / 2, 0.001f * static_cast<float>(in.size()));
}

// AGVFH from its definition (eqs. 3–4), in double, in the table frame.
TEST(Agvfh, MatchesItsDefinitionComputedInDouble) {
  const DescriptorInput in = Milk();
  const Eigen::Vector3d pc = in.push.p_Wc, u = in.push.n_W;
  Eigen::VectorXf expected = Eigen::VectorXf::Zero(308);
  for (std::size_t j = 0; j < in.size(); ++j) {
    const Eigen::Vector3d pj = (*in.cloud.points)[j].getVector3fMap().cast<double>();
    const Eigen::Vector3d nj = (*in.normals)[j].getNormalVector3fMap().cast<double>();
    expected[kView + std::clamp(static_cast<int>(std::floor(128 * (u.dot(nj) + 1) / 2)), 0, 127)] += 1;
    const Eigen::Vector3d d = pj - pc;
    if (d.norm() == 0) continue;
    const Eigen::Vector3d v = u.cross(d).normalized();
    const Eigen::Vector3d w = u.cross(v);
    const double theta = std::atan2(w.dot(nj), u.dot(nj));
    expected[kTheta + std::clamp(static_cast<int>(std::floor(45 * (theta + M_PI) / (2 * M_PI))), 0, 44)] += 1;
    expected[kAlpha + std::clamp(static_cast<int>(std::floor(45 * (v.dot(nj) + 1) / 2)), 0, 44)] += 1;
    expected[kPhi + std::clamp(static_cast<int>(std::floor(45 * (u.dot(d) / d.norm() + 1) / 2)), 0, 44)] += 1;
    expected[kDist + std::clamp(static_cast<int>(std::floor(d.norm() * 100 + 0.5)), 0, 44)] += 1;
  }
  const Eigen::VectorXf ours = ComputeAgvfh(in, {});
  EXPECT_EQ(ours.sum(), expected.sum());
  EXPECT_LE(MaxBinDifference(ours, expected), 1);
  EXPECT_EQ(ours.segment(kView, 128).sum(), static_cast<float>(in.size()));
}

TEST(Agvfh, InvariantUnderAQuarterTurnAndBinaryTranslation) {
  const Eigen::VectorXf a = ComputeAgvfh(MovedMilk(Eigen::Isometry3d::Identity()), {});
  const Eigen::VectorXf b = ComputeAgvfh(MovedMilk(test::YawThenTranslate(M_PI / 2, {0.5, -0.25, 0.125})), {});
  for (int i = 0; i < 308; ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << i;
}

// A randomly sampled box has no tied neighbour distances, so only float
// rounding separates it from its rotated copy.
TEST(Agvfh, ArbitraryYawChangesABinByAtMostOneCount) {
  const ObjectCloud box = MakeObjectCloud(test::SampleBoxFacesRandom({-0.05, 0.7, 0}, {0.1, 0.07, 0.2}, 6000, 7),
                                          test::LookAt({0, 0, 0.6}, {0, 0.75, 0.1}));
  const Trajectory push = test::StraightPush({0.02, 0.62, 0.07}, {0.1, 1, 0}, 0.0025, 60);
  const Eigen::VectorXf a = ComputeAgvfh(PrepareDescriptorInput(box, push, std::nullopt, {}, {}), {});
  for (double yaw : {0.7, 2.5, -1.2}) {
    const Eigen::Isometry3d X = test::YawThenTranslate(yaw, {0.31, -0.17, 0.0});
    const Eigen::VectorXf b = ComputeAgvfh(
        PrepareDescriptorInput(test::Transform(box, X), test::Transform(push, X), std::nullopt, {}, {}), {});
    EXPECT_LE(MaxBinDifference(a, b), 1) << yaw;
  }
}

// Real Kinect depth is quantised, so many neighbour distances nearly tie and
// a rotation can swap a point's 9th neighbour: a few dozen of 13 704 normals
// change. The histograms still agree but for well under 0.5 % of the points.
TEST(Agvfh, ArbitraryYawOnKinectDataMovesFewPoints) {
  const Eigen::VectorXf a = ComputeAgvfh(Milk(), {});
  for (double yaw : {0.7, 2.5}) {
    const Eigen::VectorXf b =
        ComputeAgvfh(MovedMilk(test::YawThenTranslate(yaw, {0.31, -0.17, 0.0}), true, false), {});
    EXPECT_LE((a - b).cwiseAbs().sum() / 2, 0.005f * 13704) << yaw;
    EXPECT_LE(MaxBinDifference(a, b), 8) << yaw;
  }
}

TEST(Vfh, OriginViewpointIsNotInvariantWhenTheCameraStays) {
  const Eigen::Isometry3d X = test::YawThenTranslate(M_PI / 2, {0.5, -0.25, 0.125});
  const Eigen::VectorXf a = ComputeVfh(MovedMilk(Eigen::Isometry3d::Identity()), VfhViewpoint::kCamera, {});
  const Eigen::VectorXf moved_with_camera = ComputeVfh(MovedMilk(X), VfhViewpoint::kCamera, {});
  const Eigen::VectorXf camera_fixed = ComputeVfh(MovedMilk(X, false), VfhViewpoint::kCamera, {});
  // VFH's centroid is summed in float in W, so the motion changes a few bins
  // by rounding; keeping the camera still changes the whole viewpoint block.
  EXPECT_LE((a - moved_with_camera).cwiseAbs().sum() / 2, 0.002f * 13704);
  EXPECT_GT((a - camera_fixed).segment(kView, 128).cwiseAbs().sum(), 1000.f);
}

TEST(Vfh, Names) {
  const auto names = VfhFeatureNames("agvfh");
  ASSERT_EQ(names.size(), 308u);
  EXPECT_EQ(names[0], "agvfh.theta.b0");
  EXPECT_EQ(names[kPhi + 12], "agvfh.phi.b12");
  EXPECT_EQ(names[kDist + 44], "agvfh.dist.b44");
  EXPECT_EQ(names[307], "agvfh.view.b127");
}

}  // namespace
}  // namespace agpush::features
