#pragma once
/// @file
/// The segmented object cloud every descriptor consumes, and its PCD I/O.
///
/// Frames (Drake monogram notation): W is the table frame. z is up along the
/// table normal and the table surface is z = 0; the origin is the camera's foot
/// point (its orthogonal projection onto the table); +y is the camera's optical
/// axis projected onto the table; +x = y × z. C is the camera frame (z along the
/// optical axis, x right, y down in the image), stored as the PCD VIEWPOINT.

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace agpush::features {

/// A segmented object cloud in the table frame W.
struct ObjectCloud {
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr points;  ///< non-empty, all finite
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose in W (PCD VIEWPOINT)
  std::string source;  ///< the file it was read from, "" otherwise: later errors about the cloud name it
};

/// Reads a PCD file (any point type with x, y, z fields) into an ObjectCloud.
/// VIEWPOINT becomes X_WC. Throws std::runtime_error naming the file when it is
/// missing or unreadable, and std::invalid_argument when the cloud fails
/// ValidateObjectCloud (the message names the file).
ObjectCloud LoadObjectCloud(const std::string& pcd_path);

/// Writes `cloud` to `path` as binary_compressed PCD (its sensor pose becomes
/// VIEWPOINT) through base::WriteFileAtomically, so that a reader never sees
/// a truncated file. Throws std::runtime_error naming the
/// path; the temporary file is removed and an existing `path` left untouched.
void WriteCloudPcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud);

/// LoadObjectCloud of a PCD held in memory (a tar member); `source` names it
/// in errors and becomes ObjectCloud::source.
ObjectCloud ParseObjectCloud(const std::string& bytes, const std::string& source);

/// The bytes WriteCloudPcdAtomically writes (PCL's binary_compressed writer,
/// in memory). Throws std::runtime_error naming `what` when PCL refuses.
std::string EncodeCloudPcd(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& what);

/// Builds an ObjectCloud from points and a camera pose (copies the points and
/// stores X_WC in the cloud's sensor origin/orientation as well).
ObjectCloud MakeObjectCloud(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3d& X_WC);

/// No coordinate of a cloud agpush describes lies farther than this from the
/// table frame's origin [m]. Far beyond any tabletop, and far below the
/// magnitudes (about 1e19 and up) at which FLANN's kd-tree distances overflow
/// to Inf and its search aborts.
constexpr double kMaxCoordinate = 1e4;

/// Throws std::invalid_argument when the cloud is null, empty, or holds a
/// non-finite point or one with a coordinate beyond ±kMaxCoordinate (the
/// first such point is named); `what` prefixes the message (the file name).
void ValidateObjectCloud(const ObjectCloud& cloud, const std::string& what = "object cloud");

/// Throws std::invalid_argument unless a PCD VIEWPOINT is usable: all seven
/// numbers finite, the position within kMaxCoordinate, and the quaternion's
/// norm at least 0.5 (it is normalised; a zero quaternion has no rotation).
/// `what` prefixes the message.
void ValidateViewpoint(const Eigen::Vector4f& sensor_origin, const Eigen::Quaternionf& sensor_orientation,
                       const std::string& what);

/// The camera pose a PCD VIEWPOINT (sensor origin + orientation) stands for.
Eigen::Isometry3d ViewpointToPose(const Eigen::Vector4f& sensor_origin, const Eigen::Quaternionf& sensor_orientation);

}  // namespace agpush::features
