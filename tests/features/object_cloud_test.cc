#include "agpush/features/object_cloud.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace agpush::features {
namespace {

TEST(ObjectCloud, LoadsMilkWorldWithItsViewpoint) {
  const ObjectCloud c = LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  ASSERT_EQ(c.points->size(), 13704u);
  // VIEWPOINT -0 0 0.464498 0.463412 -0.886142 -0.001025 -0.000536
  EXPECT_NEAR(c.X_WC.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(c.X_WC.translation().z(), 0.464498, 1e-6);
  // Table frame: the optical axis (camera z) projects onto +y and looks down.
  const Eigen::Vector3d optical = c.X_WC.linear().col(2);
  EXPECT_NEAR(optical.x(), 0.0, 2e-3);
  EXPECT_GT(optical.y(), 0.5);
  EXPECT_LT(optical.z(), -0.5);
  const Eigen::Quaterniond q(c.X_WC.linear());
  EXPECT_NEAR(std::abs(q.w()), 0.463412, 1e-5);
  EXPECT_NEAR(std::abs(q.x()), 0.886142, 1e-5);
}

TEST(ObjectCloud, MakeStoresThePoseInTheSensorFields) {
  pcl::PointCloud<pcl::PointXYZ> p;
  p.push_back({1, 2, 3});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.5, -0.25, 0.75);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ObjectCloud c = MakeObjectCloud(p, X);
  EXPECT_EQ(c.points->sensor_origin_.head<3>(), Eigen::Vector3f(0.5f, -0.25f, 0.75f));
  const Eigen::Isometry3d back = ViewpointToPose(c.points->sensor_origin_, c.points->sensor_orientation_);
  EXPECT_TRUE(back.isApprox(X, 1e-6));
}

TEST(ObjectCloud, AtomicPcdWriteRoundTripsAndAFailedOneKeepsTheOldFile) {
  const std::string dir = test::MakeScratchDir();
  pcl::PointCloud<pcl::PointXYZ> p;
  p.push_back({0.125f, -0.5f, 0.03125f});
  p.push_back({0.25f, 0.75f, 0.0625f});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.6);
  const ObjectCloud c = MakeObjectCloud(p, X);
  const std::string path = dir + "/c.pcd";
  WriteCloudPcdAtomically(path, *c.points);
  const ObjectCloud back = LoadObjectCloud(path);
  ASSERT_EQ(back.points->size(), 2u);
  EXPECT_EQ(back.points->at(1).getVector3fMap(), Eigen::Vector3f(0.25f, 0.75f, 0.0625f));
  EXPECT_TRUE(back.X_WC.isApprox(X, 1e-6));
  // A destination that cannot be renamed over (a non-empty directory) fails,
  // naming it, and leaves neither it nor a temporary file behind changed.
  const std::string blocked = dir + "/blocked.pcd";
  std::filesystem::create_directories(blocked + "/inside");
  EXPECT_THROW_MESSAGE(WriteCloudPcdAtomically(blocked, *c.points), std::runtime_error,
                       ::testing::StartsWith(blocked + ": cannot write"));
  EXPECT_TRUE(std::filesystem::is_directory(blocked + "/inside"));
  std::size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir)) files += f.is_regular_file();
  EXPECT_EQ(files, 1u);  // c.pcd only
}

// The in-memory encoder writes the bytes of PCL's own file writer for the
// templated cloud (what the files layout always wrote), and the in-memory
// reader gives what LoadObjectCloud gives from that file.
TEST(ObjectCloud, InMemoryPcdEqualsPclsFileBytesAndReadsBack) {
  const std::string dir = test::MakeScratchDir();
  const ObjectCloud milk = LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  const std::string pcl_file = dir + "/pcl.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(pcl_file, *milk.points), 0);
  const std::string bytes = EncodeCloudPcd(*milk.points, "milk");
  EXPECT_EQ(bytes, base::ReadTextFile(pcl_file, "pcd"));
  const ObjectCloud back = ParseObjectCloud(bytes, "pack.tar:00000001.cloud.pcd");
  EXPECT_EQ(back.source, "pack.tar:00000001.cloud.pcd");
  ASSERT_EQ(back.points->size(), milk.points->size());
  for (std::size_t i = 0; i < back.points->size(); i += 997) {
    EXPECT_EQ(back.points->at(i).getVector3fMap(), milk.points->at(i).getVector3fMap()) << i;
  }
  EXPECT_TRUE(back.X_WC.isApprox(LoadObjectCloud(pcl_file).X_WC, 0.0));
  // An ascii PCD in memory reads as it does from a file.
  pcl::PointCloud<pcl::PointXYZ> two;
  two.push_back({0.125f, -0.5f, 0.25f});
  two.push_back({1.5f, 0.75f, 0.0625f});
  ASSERT_EQ(pcl::io::savePCDFileASCII(dir + "/a.pcd", two), 0);
  const ObjectCloud ascii = ParseObjectCloud(base::ReadTextFile(dir + "/a.pcd", "pcd"), "a");
  ASSERT_EQ(ascii.points->size(), 2u);
  EXPECT_EQ(ascii.points->at(1).getVector3fMap(), Eigen::Vector3f(1.5f, 0.75f, 0.0625f));
  // A truncated member names its source.
  EXPECT_THROW_MESSAGE(ParseObjectCloud(bytes.substr(0, bytes.size() / 2), "p.tar:x.cloud.pcd"), std::invalid_argument,
                       ::testing::StartsWith("p.tar:x.cloud.pcd: truncated"));
}

TEST(ObjectCloud, MissingFileNamesTheFile) {
  EXPECT_THROW_MESSAGE(LoadObjectCloud("/nonexistent/cloud.pcd"), std::runtime_error,
                       "/nonexistent/cloud.pcd: no such PCD file");
}

TEST(ObjectCloud, CorruptFilesNameTheFile) {
  const std::string dir = test::MakeScratchDir();
  // Refused by agpush's header check (pcd_file.h) before PCL sees them.
  base::WriteFileAtomically(dir + "/headless.pcd", "VERSION 0.7\nFIELDS x y z\nthis is not a pcd\n");
  EXPECT_THROW_MESSAGE(LoadObjectCloud(dir + "/headless.pcd"), std::invalid_argument,
                       dir + "/headless.pcd:3: unknown PCD header key 'this'");
  base::WriteFileAtomically(dir + "/truncated.pcd",
                      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\n"
                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 100\nDATA binary\n0123456789");
  EXPECT_THROW_MESSAGE(LoadObjectCloud(dir + "/truncated.pcd"), std::invalid_argument,
                       dir + "/truncated.pcd: truncated: 100 points need 1200 bytes of binary data, the file has 10");
  // A well-formed header with no points passes the check; the cloud is empty.
  base::WriteFileAtomically(dir + "/empty.pcd",
                      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  test::AllowStderr();  // PCL's reader may report the empty cloud on its console
  EXPECT_THROW_MESSAGE(LoadObjectCloud(dir + "/empty.pcd"), std::invalid_argument, dir + "/empty.pcd: the cloud is empty");
}

TEST(ObjectCloud, RejectsEmptyAndNonFiniteClouds) {
  pcl::PointCloud<pcl::PointXYZ> empty;
  EXPECT_THROW_MESSAGE(ValidateObjectCloud(MakeObjectCloud(empty, Eigen::Isometry3d::Identity()), "scene.pcd"),
                       std::invalid_argument, "scene.pcd: the cloud is empty");
  pcl::PointCloud<pcl::PointXYZ> nan;
  nan.push_back({0, 0, 0});
  nan.push_back({std::numeric_limits<float>::quiet_NaN(), 0, 0});
  EXPECT_THROW_MESSAGE(ValidateObjectCloud(MakeObjectCloud(nan, Eigen::Isometry3d::Identity()), "scene.pcd"),
                       std::invalid_argument,
                       "scene.pcd: point 1 is not finite (NaN or Inf); segmented object clouds must be dense");
}

TEST(ObjectCloud, LoadRejectsANanCloudFromDisk) {
  const std::string path = test::MakeScratchDir() + "/nan.pcd";
  pcl::PointCloud<pcl::PointXYZ> c;
  c.push_back({0.f, 0.f, 0.f});
  c.push_back({std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f});
  c.width = 2;
  c.height = 1;
  c.is_dense = false;
  ASSERT_EQ(pcl::io::savePCDFileASCII(path, c), 0);
  EXPECT_THROW_MESSAGE(LoadObjectCloud(path), std::invalid_argument,
                       path + ": point 1 is not finite (NaN or Inf); segmented object clouds must be dense");
}

}  // namespace
}  // namespace agpush::features
