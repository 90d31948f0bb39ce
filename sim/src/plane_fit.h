#pragma once
// Private to agpush::sim: the RANSAC table-plane fit shared by SegmentObject
// (world-frame clouds) and EstimateTableFrame (camera-frame clouds).

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <vector>

namespace agpush::sim {

struct PlaneFitOptions {
  double distance_threshold = 0.01;  // RANSAC inlier band [m]
  int max_iterations = 200;
  int max_sample_points = 4000;      // RANSAC runs on an even subsample of this size
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // the plane normal must lie within max_tilt_deg of ±axis
  double max_tilt_deg = 25;
  int max_attempts = 3;
  int refits = 1;        // least-squares refits on the inlier band of the previous plane
  int max_refit_points = 0;  // the refits and the inlier fraction use an even subsample of this size; 0 = all  // planes found but too tilted (walls) are removed and the fit repeated
};

struct PlaneFit {
  Eigen::Vector4d coefficients;  // n·p + d = 0, |n| = 1, n·axis >= 0
  double inlier_fraction = 0;    // share of `indices` within distance_threshold of the refined plane
};

// RANSAC (PCL's plane model, with its fixed seed) on an even subsample of
// `indices`, then least-squares refits on the points of `indices` (or of an
// even subsample of them) within the band. Planes whose normal is too far from the axis are set aside and
// the next largest one is tried. nullopt when no acceptable plane is found.
//
// PCL's perpendicular-plane model is not used on purpose: when no plane
// qualifies it reports the failure on stderr, and a wall-only view is an
// expected per-sample outcome here, not an error.
std::optional<PlaneFit> FitPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                                 const PlaneFitOptions& options);

}  // namespace agpush::sim
