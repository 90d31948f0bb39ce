#include "agpush/features/object_cloud.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/features/pcd_file.h"

#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace agpush::features {

Eigen::Isometry3d ViewpointToPose(const Eigen::Vector4f& sensor_origin, const Eigen::Quaternionf& sensor_orientation) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = sensor_orientation.cast<double>().normalized().toRotationMatrix();
  X.translation() = sensor_origin.head<3>().cast<double>();
  return X;
}

void ValidateObjectCloud(const ObjectCloud& cloud, const std::string& what) {
  if (!cloud.points) throw std::invalid_argument(what + ": no point cloud");
  if (cloud.points->empty()) throw std::invalid_argument(what + ": the cloud is empty");
  for (std::size_t i = 0; i < cloud.points->size(); ++i) {
    const auto& p = (*cloud.points)[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) +
                                  " is not finite (NaN or Inf); segmented object clouds must be dense");
    }
    if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate || std::abs(p.z) > kMaxCoordinate) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " (" + base::FormatG9(p.x) + ", " +
                                  base::FormatG9(p.y) + ", " + base::FormatG9(p.z) + ") lies beyond " +
                                  base::FormatG9(kMaxCoordinate) + " m of the table frame's origin; "
                                  "object clouds are in metres, in the table frame");
    }
  }
}

void ValidateViewpoint(const Eigen::Vector4f& o, const Eigen::Quaternionf& q, const std::string& what) {
  const std::string numbers = base::FormatG9(o.x()) + " " + base::FormatG9(o.y()) + " " + base::FormatG9(o.z()) + " " +
                              base::FormatG9(q.w()) + " " + base::FormatG9(q.x()) + " " + base::FormatG9(q.y()) + " " +
                              base::FormatG9(q.z());
  if (!o.head<3>().allFinite() || !q.coeffs().allFinite()) {
    throw std::invalid_argument(what + ": VIEWPOINT " + numbers + " is not finite (NaN or Inf); it is the camera "
                                "pose x y z qw qx qy qz, which orients the normals");
  }
  if (o.head<3>().cwiseAbs().maxCoeff() > kMaxCoordinate) {
    throw std::invalid_argument(what + ": VIEWPOINT " + numbers + ": the camera lies beyond " +
                                base::FormatG9(kMaxCoordinate) + " m of the table frame's origin");
  }
  if (q.norm() < 0.5f) {
    throw std::invalid_argument(what + ": VIEWPOINT " + numbers + ": the quaternion qw qx qy qz has norm " +
                                base::FormatG9(q.norm()) + "; it must be a unit quaternion");
  }
}

ObjectCloud MakeObjectCloud(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& X_WC) {
  auto copy = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(points);
  copy->sensor_origin_ = Eigen::Vector4f(X_WC.translation().x(), X_WC.translation().y(), X_WC.translation().z(), 0.f);
  copy->sensor_orientation_ = Eigen::Quaternionf(X_WC.linear().cast<float>());
  ObjectCloud cloud;
  cloud.points = copy;
  cloud.X_WC = X_WC;
  return cloud;
}

std::string EncodeCloudPcd(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& what) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  std::ostringstream out(std::ios::binary);
  pcl::PCDWriter writer;
  if (writer.writeBinaryCompressed(out, blob, cloud.sensor_origin_, cloud.sensor_orientation_) != 0) {
    throw std::runtime_error(what + ": cannot encode the cloud as PCD");
  }
  return out.str();
}

void WriteCloudPcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  base::WriteFileAtomically(path, EncodeCloudPcd(cloud, path));
}

ObjectCloud ParseObjectCloud(const std::string& bytes, const std::string& source) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  ParsePcd(bytes, source, &blob, &origin, &orientation);
  ValidateViewpoint(origin, orientation, source);
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::fromPCLPointCloud2(blob, points);
  ObjectCloud cloud = MakeObjectCloud(points, ViewpointToPose(origin, orientation));
  ValidateObjectCloud(cloud, source);
  cloud.source = source;
  return cloud;
}

ObjectCloud LoadObjectCloud(const std::string& pcd_path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(pcd_path, ec)) throw std::runtime_error(pcd_path + ": no such PCD file");
  return ParseObjectCloud(base::ReadTextFile(pcd_path, "PCD"), pcd_path);
}

}  // namespace agpush::features
