#pragma once
/// @file
/// Depth image to point cloud.

#include "agpush/sim/camera.h"
#include "agpush/sim/depth_image.h"

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace agpush::sim {

/// The ORGANISED cloud of a depth image in W: width × height points, point
/// (u, v) at index v * width + u (the image layout), NaN for invalid pixels,
/// is_dense = false, sensor_origin_ / sensor_orientation_ = X_WC (the PCD
/// VIEWPOINT). Pixel (u, v) with z-depth z is p_C = ((u - cx) z / fx,
/// (v - cy) z / fy, z) in the camera frame. Throws std::invalid_argument when
/// the image size differs from the intrinsics or the intrinsics are invalid.
pcl::PointCloud<pcl::PointXYZ> BackProject(const DepthImage& image, const CameraIntrinsics& intrinsics,
                                           const Eigen::Isometry3d& X_WC);

}  // namespace agpush::sim
