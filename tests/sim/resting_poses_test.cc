#include "agpush/sim/resting_poses.h"

#include "agpush/sim/catalogue.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::sim {
namespace {

const Catalogue& Repo() {
  static const Catalogue c = LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  return c;
}

// The angle [deg] between v and the nearest of ±x, ±y, ±z.
double DegFromAnAxis(const Eigen::Vector3d& v) {
  return std::acos(std::min(1.0, v.cwiseAbs().maxCoeff() / v.norm())) * 180 / 3.14159265358979323846;
}

TEST(RestingPoses, ABoxRestsOnItsFaces) {
  const ObjectModel box = BuildObjectModel(Repo().Find("biscuit_box"));  // 0.16 x 0.07 x 0.19 m
  RestingPoseOptions o;
  o.drops = 60;
  const RestingPoseSearch found = FindRestingPoses(box, o);
  EXPECT_GE(found.settled, 57);
  ASSERT_GE(found.poses.size(), 3u);
  double sum = 0;
  for (std::size_t i = 0; i < found.poses.size(); ++i) {
    const FoundPose& p = found.poses[i];
    EXPECT_EQ(p.name, "rest" + std::to_string(i + 1));
    EXPECT_LT(DegFromAnAxis(p.up_O), 5) << p.name << " up " << p.up_O.transpose();
    // The pose stands the box on that face: the face's normal turns to +z.
    EXPECT_TRUE((p.q_OP * p.up_O).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
    if (i > 0) {
      EXPECT_LE(p.drops, found.poses[i - 1].drops);
    }
    EXPECT_DOUBLE_EQ(p.probability, p.drops / 60.0);
    sum += p.probability;
  }
  EXPECT_GE(sum, 0.9);
  // Lying on its largest face (0.16 x 0.19) is the most frequent rest, 7 cm
  // tall, its longer side (0.19) along x by the yaw rule.
  EXPECT_NEAR(found.poses[0].height, 0.07, 1e-4);  // the settled normal is within ~0.01° of the face's
  EXPECT_NEAR(std::abs(found.poses[0].up_O.y()), 1, 0.004);
  EXPECT_TRUE((found.poses[0].q_OP * Eigen::Vector3d::UnitZ()).cwiseAbs().isApprox(Eigen::Vector3d::UnitX(), 1e-3));
  // Deterministic: the same options give the same poses.
  const RestingPoseSearch again = FindRestingPoses(box, o);
  ASSERT_EQ(again.poses.size(), found.poses.size());
  for (std::size_t i = 0; i < found.poses.size(); ++i) {
    EXPECT_EQ(again.poses[i].drops, found.poses[i].drops);
    EXPECT_EQ(again.poses[i].up_O, found.poses[i].up_O);
  }
}

// A lying cylinder rests at any roll: its drops chain into one pose.
TEST(RestingPoses, ACylinderStandsOrLies) {
  const ObjectModel cylinder = BuildObjectModel(Repo().Find("cylinder"));
  RestingPoseOptions o;
  o.drops = 60;
  const RestingPoseSearch found = FindRestingPoses(cylinder, o);
  bool lying = false, standing = false;
  for (const FoundPose& p : found.poses) {
    if (std::abs(p.up_O.z()) > 0.996) standing = true;
    if (std::abs(p.up_O.z()) < 0.09) lying = true;
  }
  EXPECT_TRUE(lying);
  EXPECT_TRUE(standing);
}

TEST(RestingPoses, RpyOfTheCatalogueConvention) {
  const Eigen::Vector3d rpy(10, -30, 120);
  const Eigen::Quaterniond q = QuaternionFromRpy(rpy * 3.14159265358979323846 / 180);
  EXPECT_TRUE(RpyDegFromQuaternion(q).isApprox(rpy, 1e-9));
  const Eigen::Quaterniond lock = QuaternionFromRpy(Eigen::Vector3d(0, 90, 40) * 3.14159265358979323846 / 180);
  EXPECT_TRUE(QuaternionFromRpy(RpyDegFromQuaternion(lock) * 3.14159265358979323846 / 180).isApprox(lock, 1e-9));
}

TEST(RestingPoses, OptionsNameTheBadField) {
  RestingPoseOptions o;
  o.drops = 0;
  EXPECT_THROW_MESSAGE(o.Validate(), std::invalid_argument, "resting pose options: drops must be in [1, 1000000], got 0");
  o = {};
  o.cluster_deg = 0;
  EXPECT_THROW_MESSAGE(o.Validate(), std::invalid_argument, "resting pose options: cluster_deg must be in (0, 90), got 0");
}

}  // namespace
}  // namespace agpush::sim
