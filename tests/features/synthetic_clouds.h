#pragma once
/// @file
/// Analytic clouds for the feature tests: sampled boxes, cylinders, spheres and
/// planes, with a camera pose, plus rigid motions of cloud, push and camera.

#include "agpush/features/descriptor_input.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"

#include <Eigen/Geometry>

namespace agpush::test {

/// The visible faces (−y front, +z top, ±x sides) of an axis-aligned box
/// [x0, x0+sx] × [y0, y0+sy] × [0, sz] on a regular grid of spacing `step`.
pcl::PointCloud<pcl::PointXYZ> SampleBoxFaces(const Eigen::Vector3d& min, const Eigen::Vector3d& size, double step);

/// `n` points on the same visible faces, uniformly at random (seeded), so
/// that neighbour distances practically never tie: a rotated copy then has
/// the same k-nearest neighbourhoods. (Grid-like samplings, and quasi-random
/// lattices too, are full of near-ties.)
pcl::PointCloud<pcl::PointXYZ> SampleBoxFacesRandom(const Eigen::Vector3d& min, const Eigen::Vector3d& size, int n,
                                                    std::uint64_t seed);

/// Every point of a regular grid inside the box (a solid, for octree counts).
pcl::PointCloud<pcl::PointXYZ> SampleBoxGrid(const Eigen::Vector3d& min, const Eigen::Vector3d& size, int nx, int ny,
                                             int nz);

/// The side of a vertical cylinder, axis through (cx, cy), z in [0, height],
/// on a regular (angle, height) grid; only angles in [a0, a1] (radians).
pcl::PointCloud<pcl::PointXYZ> SampleCylinderSide(const Eigen::Vector2d& centre, double radius, double height,
                                                  int n_angle, int n_height, double a0, double a1);

/// A sphere cap: directions with polar angle from +axis at most `max_polar`,
/// near-uniform (Fibonacci lattice over the whole sphere, then cropped).
pcl::PointCloud<pcl::PointXYZ> SampleSphereCap(const Eigen::Vector3d& centre, double radius, int n_sphere,
                                               const Eigen::Vector3d& axis, double max_polar);

/// A horizontal square grid at height z.
pcl::PointCloud<pcl::PointXYZ> SamplePlane(const Eigen::Vector2d& min, double side, int n, double z);

/// A camera at `position` looking at `target` (z along the optical axis).
Eigen::Isometry3d LookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

/// A straight push from `start` along `direction` (normalised), `samples`
/// samples `step` apart at 60 Hz.
features::Trajectory StraightPush(const Eigen::Vector3d& start, const Eigen::Vector3d& direction, double step,
                                  int samples);

/// Applies X to every point, to the camera pose and to the trajectory.
features::ObjectCloud Transform(const features::ObjectCloud& cloud, const Eigen::Isometry3d& X);
features::Trajectory Transform(const features::Trajectory& trajectory, const Eigen::Isometry3d& X);

/// Rounds every coordinate to a multiple of 2^-20 m (about 1 µm), so that a
/// quarter turn and a translation by binary fractions (0.5, 0.25, ...) move
/// every float coordinate exactly: invariance tests then see the same
/// differences between points, bit for bit.
features::ObjectCloud Quantize(const features::ObjectCloud& cloud);
features::Trajectory Quantize(const features::Trajectory& trajectory);

/// The Kinect milk carton and its push, quantised and moved by X (camera too).
struct MilkScene {
  features::ObjectCloud cloud;
  features::Trajectory trajectory;
};
MilkScene QuantizedMilk(const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity());

/// A solid 4 × 4 × 4 grid filling [−0.04, 0.04] × [0.7, 0.78] × [0, 0.08]
/// (points at x ∈ {±0.01, ±0.03}, y ∈ {0.71 .. 0.77}, z ∈ {0.01 .. 0.07}),
/// pushed along +y with the explicit contact (0, 0.71, 0.01), so that the
/// action frame is the table frame shifted by the contact: octree cells and
/// part centroids can be written down by hand.
features::DescriptorInput GridPushInput();

/// A yaw about z by `yaw` radians followed by a translation.
Eigen::Isometry3d YawThenTranslate(double yaw, const Eigen::Vector3d& t);

}  // namespace agpush::test
