#pragma once
/// @file
/// A recorded depth image as import-real reads it: a 16-bit PNG, metres per
/// unit (`depth_scale`), and the camera's pinhole with OpenCV's five
/// distortion coefficients (k1 k2 p1 p2 k3), inline in the manifest or in a
/// ROS `camera_info` YAML or OpenCV calibration YAML file. The image is
/// undistorted by nearest neighbour (OpenCV calib3d: no depths are blended
/// across edges) and back-projected by sim::BackProject, the code that turns
/// simulated depth into clouds, into an organised camera-frame cloud.

#include "agpush/pipeline/dataset/meta.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstdint>
#include <vector>
#include <string>

namespace agpush::pipeline {

struct DepthCamera {
  int width = 0, height = 0;  ///< [px]; 0 = the image's (inline intrinsics)
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 5> distortion{};  ///< k1 k2 p1 p2 k3; all 0 = none
  /// Throws std::invalid_argument "<what>: fx must be > 0, got -3" and so on.
  void Validate(const std::string& what) const;
  bool distorted() const;
};

/// A ROS camera_info YAML (image_width, image_height, camera_matrix,
/// distortion_coefficients, distortion_model plumb_bob) or an OpenCV
/// calibration YAML (%YAML:1.0: camera_matrix, distortion_coefficients,
/// image_width, image_height). Throws std::runtime_error for an unreadable
/// file, std::invalid_argument naming the file and field for a missing or
/// malformed one, or another distortion model.
DepthCamera ReadCameraFile(const std::string& path);

struct DepthFrame {
  pcl::PointCloud<pcl::PointXYZ> cloud_C;  ///< organised, NaN for 0-valued pixels
  DatasetMeta::Pinhole pinhole;            ///< of the (undistorted) image
};

/// Throws std::runtime_error naming the file when it is missing or not a PNG,
/// std::invalid_argument naming it when it is not 16-bit single-channel or
/// its size is not the camera's, or for a non-positive depth_scale.
DepthFrame LoadDepthFrame(const std::string& png, double depth_scale, const DepthCamera& camera);

/// The same from pixels in memory (a bag's depth Image), row-major from the
/// top: 16-bit units times depth_scale (0 = no depth), or metres as floats
/// (0 or NaN = no depth, sensor_msgs' 32FC1). `what` names the image in
/// errors, which are LoadDepthFrame's.
DepthFrame DepthFrameFromUnits(const std::vector<std::uint16_t>& units, int width, int height, double depth_scale,
                               const DepthCamera& camera, const std::string& what);
DepthFrame DepthFrameFromMetres(const std::vector<float>& metres, int width, int height, const DepthCamera& camera,
                                const std::string& what);

}  // namespace agpush::pipeline
