#include "agpush/sim/camera.h"

#include "agpush/features/object_cloud.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::sim {
namespace {

std::string ErrorOf(const CameraIntrinsics& k) {
  try {
    k.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CameraIntrinsics, DefaultsAreTheKinectV1DepthCamera) {
  const CameraIntrinsics k;
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_EQ(k.fx, 570.3);
  EXPECT_EQ(k.fy, 570.3);
  // The principal point is the image centre in the pixel-centre convention.
  EXPECT_EQ(k.cx, (k.width - 1) / 2.0);
  EXPECT_EQ(k.cy, (k.height - 1) / 2.0);
  EXPECT_EQ(k.near, 0.5);
  EXPECT_EQ(k.far, 4.0);
  EXPECT_EQ(ErrorOf(k), "");
}

TEST(CameraIntrinsics, BadValuesNameTheField) {
  CameraIntrinsics k;
  k.fx = 0;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: fx must be finite and > 0, got 0");
  k = {};
  k.fy = -570;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: fy must be finite and > 0, got -570");
  k = {};
  k.near = 2;
  k.far = 2;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: far must be finite and > near (2), got 2");
  k = {};
  k.near = 0;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: near must be finite and > 0, got 0");
  k = {};
  k.width = 0;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: width must be > 0, got 0");
  k = {};
  k.cx = 700;
  EXPECT_EQ(ErrorOf(k), "camera intrinsics: cx must be inside the image [-0.5, width - 0.5], got 700");
}

TEST(DefaultCameraPose, LooksAlongPlusYAndDownAtTheObjectArea) {
  const Eigen::Isometry3d X_WC = DefaultCameraPose();
  EXPECT_TRUE(X_WC.translation().isApprox(Eigen::Vector3d(0, 0, 0.6)));
  const Eigen::Matrix3d R = X_WC.linear();
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  // Image x is +x of W; image y points down; the optical axis hits the
  // table at (0, 0.75, 0), so that point projects to the principal point.
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_LT(R.col(1).z(), 0);
  const Eigen::Vector3d p_C = X_WC.inverse() * Eigen::Vector3d(0, 0.75, 0);
  EXPECT_NEAR(p_C.x(), 0, 1e-12);
  EXPECT_NEAR(p_C.y(), 0, 1e-12);
  EXPECT_NEAR(p_C.z(), std::hypot(0.6, 0.75), 1e-12);
  // Depression of the optical axis: atan(0.6 / 0.75).
  EXPECT_NEAR(std::asin(-R.col(2).z()), std::atan2(0.6, 0.75), 1e-12);
}

TEST(DefaultCameraPose, MatchesTheRealMilkSceneConvention) {
  // milk_world.pcd holds the real Kinect pose in the table frame (0.4645 m
  // high); the same height and aim through DefaultCameraPose must give it.
  const features::ObjectCloud milk = features::LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  const Eigen::Vector3d axis = milk.X_WC.linear().col(2);
  const double height = milk.X_WC.translation().z();
  const double look_at = height * axis.y() / -axis.z();
  const Eigen::Isometry3d X_WC = DefaultCameraPose(height, look_at);
  EXPECT_LT((X_WC.translation() - milk.X_WC.translation()).norm(), 1e-6);
  const double angle = Eigen::AngleAxisd(X_WC.linear().transpose() * milk.X_WC.linear()).angle();
  EXPECT_LT(angle, 0.25 * M_PI / 180);  // the real camera has a little roll
}

TEST(DefaultCameraPose, RejectsBadArguments) {
  EXPECT_THROW(DefaultCameraPose(0), std::invalid_argument);
  EXPECT_THROW(DefaultCameraPose(0.6, -1), std::invalid_argument);
  EXPECT_THROW(LookAtCameraPose(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(LookAtCameraPose(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1)), std::invalid_argument);
}

TEST(LookAtCameraPose, ProjectsTheTargetToThePrincipalPoint) {
  const Eigen::Vector3d p_WC(0.3, -0.2, 0.8), p_WT(-0.1, 0.9, 0.05);
  const Eigen::Isometry3d X_WC = LookAtCameraPose(p_WC, p_WT);
  const Eigen::Vector3d p_C = X_WC.inverse() * p_WT;
  EXPECT_NEAR(p_C.x(), 0, 1e-12);
  EXPECT_NEAR(p_C.y(), 0, 1e-12);
  EXPECT_NEAR(p_C.z(), (p_WT - p_WC).norm(), 1e-12);
  EXPECT_NEAR(X_WC.linear().col(0).z(), 0, 1e-12);  // no roll
}

}  // namespace
}  // namespace agpush::sim
