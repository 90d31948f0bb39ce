#pragma once
/// @file
/// The table as the sensor saw it: the fitted plane plus a smooth correction
/// on a coarse grid in the plane, so that heights are measured above the
/// table under each point rather than above one plane.
///
/// Why: a Kinect's depth carries a low-frequency error (its disparity
/// distortion pattern, depth_noise.h) that lifts or sinks the table by
/// several millimetres over patches a few centimetres to decimetres across
/// (σ 2.8 mm at 1 m, 4.7 mm at 1.3 m). Against one plane, table points in
/// the gap between two objects then stand more than object_min_height above
/// it, bridge the objects and form clusters of their own. The correction is
/// the table's own level in each cell, so points of a lifted patch have
/// their true height again, to the local noise (1–2 mm).
///
/// How: every table candidate (within `band` of the plane) falls into a cell
/// of side `cell_size` and a histogram bin of its height (band / 10 wide).
/// A cell's level is where most of its candidates are: the mean of the
/// candidates in the fullest window of 5 bins, refined once as the mean of
/// those within 4 bins of it. The lower rims of objects (0 to `band` high,
/// spread evenly) add a flat floor to the histogram that this mode-seeking
/// mean ignores, unlike a median. Cells with fewer than min_cell_points
/// candidates in that window (under objects, in shadows, beyond the view)
/// take the mean of their known neighbours, ring by ring outwards. Between
/// cell centres the correction is bilinear.

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace agpush::sim {

/// Units: metres.
struct TableSurfaceOptions {
  /// Side of the grid cells [m], >= 0.005. The distortion pattern's knots
  /// are 48 px apart (6 cm on the table at 0.7 m, more farther away); 3 cm
  /// cells follow it and still hold tens of table points at 1.5 m.
  double cell_size = 0.03;
  /// Points within this of the plane are table candidates [m], > 0 (the
  /// plane fit's inlier band).
  double band = 0.01;
  int min_cell_points = 8;  ///< candidates near its mode for a cell to be measured, >= 1
  /// The candidates come from an even subsample of at most this many of the
  /// points given, >= 1 (a 640×480 cloud has ~250 000 in the workspace).
  int max_fit_points = 60000;
  void Validate() const;  ///< throws std::invalid_argument naming the bad field
};

/// The plane n·p + d = 0 plus `offset` along n at the centres of a
/// rows × cols grid in the plane's (e1, e2) coordinates.
struct TableSurface {
  Eigen::Vector4d plane_W = Eigen::Vector4d(0, 0, 1, 0);  ///< n a unit normal pointing up
  Eigen::Vector3d e1_W = Eigen::Vector3d::UnitX(), e2_W = Eigen::Vector3d::UnitY();  ///< in-plane axes
  Eigen::Vector2d first_centre = Eigen::Vector2d::Zero();  ///< (e1, e2) coordinates of cell (0, 0)'s centre [m]
  double cell_size = 1;
  int cols = 1, rows = 1;
  std::vector<float> offset = {0};  ///< [m], row-major (row along e2), rows × cols
  float min_offset = 0, max_offset = 0;  ///< bounds of `offset` [m]

  /// Height of p_W above the table under it: n·p + d minus the bilinear
  /// offset there (clamped to the grid's border cells outside it).
  double Height(const Eigen::Vector3d& p_W) const;
  double Offset(const Eigen::Vector3d& p_W) const;  ///< the correction at p_W's foot point [m]
};

/// The points of cloud[indices], in their order, that stand at least
/// `min_height` above the table: whose n·p + d under `plane_W` (the caller's
/// coefficients, in double as written) minus surface.Offset(p) is >=
/// min_height. The same set as testing every point so; faster because the
/// offset's bounds near each cell, found in float, settle every point that
/// clears them by more than float's rounding (micrometres), and only the
/// rest (~4 % of a kinect-v1 view) pay for Offset.
/// `indices` must hold finite points inside the cloud.
std::vector<int> PointsAboveSurface(const TableSurface& surface, const Eigen::Vector4d& plane_W,
                                    const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                                    double min_height);

/// Fits the correction to the points cloud[indices] near `plane_W` (n up).
/// NaN points are not allowed in `indices`. With no cell measured, the offset
/// is 0 everywhere (the plane itself). Throws std::invalid_argument for bad
/// options or an index outside the cloud.
TableSurface FitTableSurface(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                             const Eigen::Vector4d& plane_W, const TableSurfaceOptions& options);

}  // namespace agpush::sim
