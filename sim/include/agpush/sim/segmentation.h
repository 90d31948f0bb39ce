#pragma once
/// @file
/// Table-top segmentation of the object to push, the same for rendered and
/// real clouds: crop to the workspace, find the table plane with RANSAC,
/// keep the points above it, cluster them, and keep the cluster nearest the
/// push line. Nothing here uses simulator ground truth.
///
/// Clustering is point-level Euclidean clustering (euclidean_clustering.h):
/// two objects come out apart whenever no point of one lies within
/// cluster_tolerance of a point of the other, as with PCL's
/// EuclideanClusterExtraction. (This clustered 1 cm voxel centroids before.
/// A centroid is the mean of its voxel's points, so two centroids can be
/// nearer or farther than the points of their voxels by up to about a voxel
/// diagonal where points are sparse and spread, and the clusters then differ
/// from PCL's both ways.)
///
/// Speed: stock PCL RANSAC on a full 640×480 cloud takes 60–85 ms and
/// Euclidean clustering 150 ms or more, so RANSAC runs on an even subsample of
/// the workspace points (at most plane_fit_max_points; the table dominates
/// them), its least-squares refit on another (plane_refit_max_points), and the
/// clustering works on cubes of the above-table points, comparing points only
/// along gaps. The object cloud keeps every input point (unless
/// output_leaf > 0), so its density is the sensor's.

#include "agpush/features/object_cloud.h"
#include "agpush/sim/labels.h"
#include "agpush/sim/table_surface.h"

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>
#include <vector>

namespace agpush::sim {

/// Units: metres, degrees.
struct SegmentationOptions {
  /// Workspace box in W (inclusive). It must include the table surface
  /// around the object, which the plane fit needs.
  Eigen::Vector3d workspace_min_W{-0.5, 0.3, -0.05};
  Eigen::Vector3d workspace_max_W{0.5, 1.5, 0.5};
  double plane_distance_threshold = 0.01;  ///< RANSAC inlier band, > 0
  int plane_max_iterations = 200;          ///< > 0 (PCL stops earlier once confident)
  int plane_fit_max_points = 4000;         ///< RANSAC sample size, >= 3
  int plane_refit_max_points = 20000;      ///< least-squares refit sample size, >= 3
  double plane_max_tilt_deg = 25;          ///< table normal vs +z_W, in (0, 90)
  /// Share of the workspace points within the inlier band of the fitted plane
  /// below which the cloud is said to show no table, in (0, 1].
  double min_table_fraction = 0.1;
  /// Heights are measured above the table surface, the fitted plane plus a
  /// smooth correction on a grid of table_surface.cell_size cells
  /// (table_surface.h), rather than above the plane: a Kinect's
  /// low-frequency depth error lifts the table by several millimetres over
  /// patches centimetres across (σ 4.7 mm at 1.3 m). false measures above
  /// the plane alone.
  bool local_table_surface = true;
  TableSurfaceOptions table_surface;
  /// Points at least this high above the table are object candidates, >= 0.
  /// Well below the inlier band, so that an object keeps most of its lower
  /// rim, and above the table's local noise: above the local surface,
  /// kinect-v1 puts table points within ~1.5 mm (σ) of it at 1.3 m.
  double object_min_height = 0.005;
  /// A cluster whose highest point is less than this above the table is a
  /// patch of table the correction missed, not an object, and is dropped
  /// [m], >= object_min_height. Everything pushed stands taller (the
  /// thinnest object, the book, is 3 cm).
  double min_cluster_height = 0.015;
  /// Above-table points at most this far apart are in one cluster [m],
  /// >= 0.001; objects closer than this merge. PCL's table-top recipe says
  /// 2 cm; 1.8 cm keeps objects 2 cm apart separate under kinect-v1 noise at
  /// 0.7–1.3 m (segmentation_test's gap table), and still joins the Clorox
  /// bottle's handle (2.15 cm off) through join_floating_parts.
  double cluster_tolerance = 0.018;
  /// Clusters whose push-line distances are within this of the nearest one's
  /// are tied [m], >= 0; the tie goes to the cluster nearer the camera (the
  /// one the fingertip, coming from the camera side, reaches first). The
  /// fingertip's radius (1 cm) touches anything that close to its line.
  double line_tie_distance = 0.01;
  /// Every object stands on the table, so a cluster whose lowest point is
  /// more than grounded_max_height above the plane is part of an object whose
  /// connection the camera did not see (the Clorox bottle's handle in PCL's
  /// milk scene comes out 2.15 cm from its body). With join_floating_parts it
  /// joins the standing cluster whose footprint (x–y bounds grown by
  /// cluster_tolerance) holds its footprint; without such a cluster it stays
  /// apart (e.g. the top of an object hidden behind another one).
  bool join_floating_parts = true;
  double grounded_max_height = 0.02;  ///< [m], >= object_min_height
  /// Points, >= 1. 500 points is ~15 cm² of surface at 1 m:
  /// smaller clusters are sensor speckle (the stereo mug scene has some).
  int min_cluster_points = 500;
  int max_cluster_points = 500000;  ///< >= min_cluster_points
  double output_leaf = 0;           ///< > 0 voxel-downsamples the clusters; 0 keeps every point
  void Validate() const;            ///< throws std::invalid_argument naming the bad field
};

/// The line the fingertip travels (W). Only the line matters, not its length.
struct PushLine {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitY();  ///< non-zero
};

/// The camera's optical axis as a line in W: SegmentObject with it keeps the
/// cluster nearest the image centre (a scene with no push yet).
PushLine OpticalAxisLine(const Eigen::Isometry3d& X_WC);

/// The outcome; `ok` false with a reason is an expected per-sample failure:
/// kEmptyWorkspace (fewer than 3 finite points in the workspace),
/// kNoTablePlane (no near-horizontal plane holding min_table_fraction),
/// kNoObjectInView (no cluster of min_cluster_points above the table).
struct SegmentationResult {
  bool ok = false;
  InvalidReason reason = InvalidReason::kNotRun;  ///< kNone when ok
  features::ObjectCloud object;  ///< dense, W, VIEWPOINT = X_WC; equals clusters[0]
  /// Indices into the input cloud of the object's points (ascending; before
  /// output_leaf). For an organised cloud these are pixel indices v * width + u.
  std::vector<int> object_indices;
  /// Fitted table plane n·p + d = 0 in W, n a unit normal pointing up; set
  /// whenever a plane was found (also when no object was).
  Eigen::Vector4d table_plane_W = Eigen::Vector4d::Zero();
  /// Every cluster kept. clusters[0] is the object: of the clusters within
  /// line_tie_distance of the smallest line distance, the one nearest the
  /// camera. The others follow by line distance (then camera distance).
  std::vector<features::ObjectCloud> clusters;
  std::vector<std::vector<int>> cluster_indices;  ///< parallel to clusters, like object_indices
  std::vector<double> cluster_line_distance;      ///< smallest point-to-line distance of each cluster [m]
  std::vector<double> cluster_camera_distance;    ///< smallest distance of each cluster's points to the camera [m]
};

/// The table and the clusters above it, before a push line picks one.
struct TableClusters {
  bool ok = false;
  InvalidReason reason = InvalidReason::kNotRun;  ///< as in SegmentationResult
  Eigen::Vector4d table_plane_W = Eigen::Vector4d::Zero();  ///< as in SegmentationResult
  /// The table the heights were measured above (the plane with zero offset
  /// without local_table_surface); set whenever a plane was found.
  TableSurface table_surface;
  /// Every cluster of min_cluster_points to max_cluster_points points, as
  /// ascending indices into the input cloud, ordered by smallest index.
  std::vector<std::vector<int>> clusters;
};

/// Steps 1–5 of SegmentObject: crop, table plane, points above it, Euclidean
/// clusters with the size filter, floating parts joined to the clusters they
/// stand over. Organised or not; NaN points are skipped.
/// Throws std::invalid_argument for bad options.
TableClusters SegmentClusters(const pcl::PointCloud<pcl::PointXYZ>& cloud_W, const SegmentationOptions& options);

/// Segments the object nearest `line` from a cloud in W (organised or not;
/// NaN points are skipped). X_WC becomes the VIEWPOINT of the outputs.
/// Deterministic: PCL's RANSAC runs with its fixed seed. Throws
/// std::invalid_argument for bad options or a zero line direction.
SegmentationResult SegmentObject(const pcl::PointCloud<pcl::PointXYZ>& cloud_W, const Eigen::Isometry3d& X_WC,
                                 const PushLine& line, const SegmentationOptions& options);

/// Units: metres, degrees. Defaults reproduce the fit behind milk_world.pcd.
struct TableFrameOptions {
  double plane_distance_threshold = 0.015;  ///< RANSAC inlier band, > 0
  int plane_max_iterations = 1000;          ///< > 0
  int plane_fit_max_points = 20000;         ///< RANSAC sample size, >= 3
  double min_depth = 0.3, max_depth = 3.0;  ///< camera-frame z of the points considered, 0 <= min < max
  /// Roughly "up" in the camera frame (an upright camera's -y): the table
  /// normal must lie within max_tilt_deg of it, which keeps walls out.
  Eigen::Vector3d up_hint_C{0, -1, 0};
  double max_tilt_deg = 60;         ///< in (0, 90)
  double min_table_fraction = 0.1;  ///< share of the considered points on the plane, in (0, 1]
  void Validate() const;            ///< throws std::invalid_argument naming the bad field
};

/// The table frame of a real camera-frame cloud; `ok` false with reason
/// kNoTablePlane or kCameraLooksStraightDown (+y of W undefined).
struct TableFrameResult {
  bool ok = false;
  InvalidReason reason = InvalidReason::kNotRun;  ///< kNone when ok
  /// n·p + d = 0 in C, n the unit normal pointing up (toward the camera), so
  /// d is the camera's height above the table.
  Eigen::Vector4d table_plane_C = Eigen::Vector4d::Zero();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose in the table frame W (features/object_cloud.h)
  double camera_height = 0;                                ///< [m]
};

/// Fits the table plane of a camera-frame cloud (C: z along the optical axis,
/// x right, y down) with RANSAC on an even subsample, refines it by least
/// squares on every inlier, and builds W: z up along the normal, origin at
/// the camera's foot point, +y the optical axis projected on the table,
/// +x = y × z. The cloud's own sensor_origin_/orientation_ are ignored.
TableFrameResult EstimateTableFrame(const pcl::PointCloud<pcl::PointXYZ>& cloud_C, const TableFrameOptions& options);

struct CameraCloudOptions {
  TableFrameOptions table_frame;
  SegmentationOptions segmentation;
  void Validate() const;
};

/// A real camera-frame cloud to the segmented object in W: EstimateTableFrame,
/// carry the cloud into W, SegmentObject. Without a push line the object is the
/// cluster nearest the optical axis (the image centre). A failed table frame
/// gives ok = false with its reason; `object.X_WC` and the VIEWPOINTs hold the
/// estimated camera pose.
SegmentationResult SegmentCameraCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud_C, const std::optional<PushLine>& line_W,
                                      const CameraCloudOptions& options);

}  // namespace agpush::sim
