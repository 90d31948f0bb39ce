#pragma once
/// @file
/// The depth camera: pinhole intrinsics and the default pose of the human
/// setup (paper Sec. IV: a Kinect above and behind the table, looking at the
/// object the fingertip pushes away from it).
///
/// Pixel convention (the same for rendering, noise and back-projection): pixel
/// (u, v) is column u, row v; row 0 is the top of the image; images are stored
/// row-major (index v * width + u). Integer (u, v) are pixel CENTRES: a point
/// p_C in the camera frame C (z along the optical axis, x right, y down)
/// projects to u = fx * x / z + cx, v = fy * y / z + cy, so cx = (width - 1) / 2
/// puts the principal point at the centre of the image.

#include "agpush/base/field_list.h"
#include <Eigen/Geometry>

namespace agpush::sim {

/// Kinect v1 depth camera by default (640×480, fx = fy = 570.3 px: the
/// OpenNI default for the Kinect's IR camera). Units: pixels and metres.
struct CameraIntrinsics {
  int width = 640, height = 480;   ///< [px], > 0
  double fx = 570.3, fy = 570.3;   ///< focal lengths [px], > 0
  double cx = 319.5, cy = 239.5;   ///< principal point [px], inside the image
  double near = 0.5, far = 4.0;    ///< measurable z-depth range [m], 0 < near < far
  /// The field list (base/field_list.h): the scenario's `camera: intrinsics`.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(width));
    a->Visit(AGPUSH_NVP(height));
    a->Visit(AGPUSH_NVP(fx));
    a->Visit(AGPUSH_NVP(fy));
    a->Visit(AGPUSH_NVP(cx));
    a->Visit(AGPUSH_NVP(cy));
    a->Visit(AGPUSH_NVP(near));
    a->Visit(AGPUSH_NVP(far));
  }
  /// Throws std::invalid_argument naming the bad field and its value.
  void Validate() const;
};

/// The camera of the human setup in the table frame W: on the z axis of W at
/// `height` above the table, optical axis through the table point
/// (0, look_at_distance, 0), image x along +x_W (no roll). The object stands
/// about 0.6–0.9 m ahead, so the default aims at 0.75 m. Both arguments in
/// metres and > 0 (std::invalid_argument otherwise).
Eigen::Isometry3d DefaultCameraPose(double height = 0.6, double look_at_distance = 0.75);

/// The camera at p_WC with its optical axis through p_WT and image x
/// horizontal (perpendicular to +z_W), image y pointing downwards.
/// Throws std::invalid_argument when the optical axis would be vertical or
/// the two points coincide.
Eigen::Isometry3d LookAtCameraPose(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WT);

}  // namespace agpush::sim
