// EstimateTableFrame and SegmentCameraCloud of segmentation.h: real
// camera-frame clouds into the table frame.
#include "agpush/sim/segmentation.h"

#include "checks.h"
#include "plane_fit.h"

#include <pcl/common/transforms.h>

#include <cmath>

namespace agpush::sim {

void TableFrameOptions::Validate() const {
  const std::string what = "table frame options";
  detail::Require(std::isfinite(plane_distance_threshold) && plane_distance_threshold > 0, what,
                  "plane_distance_threshold", "> 0", plane_distance_threshold);
  detail::Require(plane_max_iterations > 0, what, "plane_max_iterations", "> 0", plane_max_iterations);
  detail::Require(plane_fit_max_points >= 3, what, "plane_fit_max_points", ">= 3", plane_fit_max_points);
  detail::Require(std::isfinite(min_depth) && min_depth >= 0, what, "min_depth", ">= 0", min_depth);
  detail::Require(std::isfinite(max_depth) && max_depth > min_depth, what, "max_depth", "> min_depth", max_depth);
  detail::Require(up_hint_C.allFinite() && up_hint_C.norm() > 1e-9, what, "up_hint_C", "a non-zero vector, norm",
                  up_hint_C.norm());
  detail::Require(max_tilt_deg > 0 && max_tilt_deg < 90, what, "max_tilt_deg", "in (0, 90)", max_tilt_deg);
  detail::Require(min_table_fraction > 0 && min_table_fraction <= 1, what, "min_table_fraction", "in (0, 1]",
                  min_table_fraction);
}

void CameraCloudOptions::Validate() const {
  table_frame.Validate();
  segmentation.Validate();
}

TableFrameResult EstimateTableFrame(const pcl::PointCloud<pcl::PointXYZ>& cloud_C, const TableFrameOptions& options) {
  options.Validate();
  TableFrameResult result;
  std::vector<int> considered;
  for (std::size_t i = 0; i < cloud_C.size(); ++i) {
    const auto& p = cloud_C[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.z >= options.min_depth &&
        p.z <= options.max_depth) {
      considered.push_back(static_cast<int>(i));
    }
  }
  PlaneFitOptions fit;
  fit.distance_threshold = options.plane_distance_threshold;
  fit.max_iterations = options.plane_max_iterations;
  fit.max_sample_points = options.plane_fit_max_points;
  fit.axis = options.up_hint_C.normalized();
  fit.max_tilt_deg = options.max_tilt_deg;
  fit.refits = 2;
  const std::optional<PlaneFit> plane = FitPlane(cloud_C, considered, fit);
  if (!plane || plane->inlier_fraction < options.min_table_fraction) {
    result.reason = InvalidReason::kNoTablePlane;
    return result;
  }
  // Orient the normal toward the camera (the origin of C): the camera is above
  // the table, so that is up, and d becomes the camera's height.
  Eigen::Vector4d n = plane->coefficients;
  if (n[3] < 0) n = -n;
  const Eigen::Vector3d z_W = n.head<3>();
  const Eigen::Vector3d axis_on_table = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(z_W) * z_W;
  if (axis_on_table.norm() < 1e-3) {
    result.reason = InvalidReason::kCameraLooksStraightDown;
    result.table_plane_C = n;
    return result;
  }
  const Eigen::Vector3d y_W = axis_on_table.normalized();
  const Eigen::Vector3d x_W = y_W.cross(z_W);
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear().col(0) = x_W;
  X_CW.linear().col(1) = y_W;
  X_CW.linear().col(2) = z_W;
  X_CW.translation() = -n[3] * z_W;  // the camera's foot point on the table
  result.ok = true;
  result.reason = InvalidReason::kNone;
  result.table_plane_C = n;
  result.X_WC = X_CW.inverse();
  result.camera_height = n[3];
  return result;
}

PushLine OpticalAxisLine(const Eigen::Isometry3d& X_WC) { return {X_WC.translation(), X_WC.linear().col(2)}; }

SegmentationResult SegmentCameraCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud_C, const std::optional<PushLine>& line_W,
                                      const CameraCloudOptions& options) {
  options.Validate();
  const TableFrameResult frame = EstimateTableFrame(cloud_C, options.table_frame);
  if (!frame.ok) {
    SegmentationResult failed;
    failed.reason = frame.reason;
    return failed;
  }
  pcl::PointCloud<pcl::PointXYZ> cloud_W;
  pcl::transformPointCloud(cloud_C, cloud_W, frame.X_WC.cast<float>().matrix());
  const PushLine line = line_W ? *line_W : OpticalAxisLine(frame.X_WC);
  return SegmentObject(cloud_W, frame.X_WC, line, options.segmentation);
}

}  // namespace agpush::sim
