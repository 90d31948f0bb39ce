#include "agpush/sim/segmentation.h"
#include "agpush/base/numbers.h"

#include "agpush/sim/euclidean_clustering.h"

#include <pcl/filters/voxel_grid.h>

#include "checks.h"
#include "plane_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace agpush::sim {
namespace {

using detail::Require;


SegmentationResult Fail(SegmentationResult r, InvalidReason reason) {
  r.ok = false;
  r.reason = reason;
  return r;
}

pcl::PointCloud<pcl::PointXYZ> Gather(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices) {
  pcl::PointCloud<pcl::PointXYZ> out;
  out.reserve(indices.size());
  for (int i : indices) out.push_back(cloud[static_cast<std::size_t>(i)]);
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return out;
}

pcl::PointCloud<pcl::PointXYZ> Downsample(const pcl::PointCloud<pcl::PointXYZ>& cloud, double leaf) {
  auto input = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(cloud);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(input);
  grid.setLeafSize(static_cast<float>(leaf), static_cast<float>(leaf), static_cast<float>(leaf));
  pcl::PointCloud<pcl::PointXYZ> out;
  grid.filter(out);
  return out;
}

// Smallest distance of the cluster's points to the infinite line.
double LineDistance(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices, const PushLine& line) {
  const Eigen::Vector3d dir = line.direction_W.normalized();
  double best = std::numeric_limits<double>::infinity();
  for (int i : indices) {
    const Eigen::Vector3d r = cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - line.point_W;
    best = std::min(best, (r - r.dot(dir) * dir).norm());
  }
  return best;
}

double CameraDistance(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                      const Eigen::Vector3d& p_WC) {
  double best = std::numeric_limits<double>::infinity();
  for (int i : indices) best = std::min(best, (cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>() - p_WC).norm());
  return best;
}

// Lowest height above `plane` and x–y bounds of each cluster; each
// floating cluster is merged into the standing one whose grown bounds hold
// its bounds (the nearest by bounds centre if several do).
void JoinFloatingParts(const pcl::PointCloud<pcl::PointXYZ>& cloud, const TableSurface& table,
                       const SegmentationOptions& options, std::vector<std::vector<int>>& clusters) {
  struct Extent {
    double lowest = std::numeric_limits<double>::infinity();
    Eigen::Array2d lo = Eigen::Array2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  };
  std::vector<Extent> extent(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (int i : clusters[c]) {
      const Eigen::Vector3d p = cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
      extent[c].lowest = std::min(extent[c].lowest, table.Height(p));
      extent[c].lo = extent[c].lo.min(p.head<2>().array());
      extent[c].hi = extent[c].hi.max(p.head<2>().array());
    }
  }
  auto standing = [&](std::size_t c) { return extent[c].lowest <= options.grounded_max_height; };
  std::vector<bool> merged(clusters.size(), false);
  for (std::size_t f = 0; f < clusters.size(); ++f) {
    if (standing(f)) continue;
    std::size_t host = clusters.size();
    double host_distance = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < clusters.size(); ++g) {
      if (!standing(g)) continue;
      const bool holds = (extent[f].lo >= extent[g].lo - options.cluster_tolerance).all() &&
                         (extent[f].hi <= extent[g].hi + options.cluster_tolerance).all();
      const double d = ((extent[f].lo + extent[f].hi) - (extent[g].lo + extent[g].hi)).matrix().norm() / 2;
      if (holds && d < host_distance) host = g, host_distance = d;
    }
    if (host == clusters.size()) continue;
    clusters[host].insert(clusters[host].end(), clusters[f].begin(), clusters[f].end());
    merged[f] = true;
  }
  std::vector<std::vector<int>> kept;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (merged[c]) continue;
    std::sort(clusters[c].begin(), clusters[c].end());
    kept.push_back(std::move(clusters[c]));
  }
  std::sort(kept.begin(), kept.end(), [](const std::vector<int>& a, const std::vector<int>& b) { return a.front() < b.front(); });
  clusters = std::move(kept);
}

}  // namespace

void SegmentationOptions::Validate() const {
  const std::string what = "segmentation options";
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(workspace_min_W[a]) && std::isfinite(workspace_max_W[a]) &&
          workspace_min_W[a] < workspace_max_W[a])) {
      throw std::invalid_argument(what + ": workspace_min_W must be below workspace_max_W on every axis, axis " +
                                  std::to_string(a) + " has " + base::FormatG9(workspace_min_W[a]) + " and " +
                                  base::FormatG9(workspace_max_W[a]));
    }
  }
  Require(std::isfinite(plane_distance_threshold) && plane_distance_threshold > 0, what, "plane_distance_threshold", "> 0",
          plane_distance_threshold);
  Require(plane_max_iterations > 0, what, "plane_max_iterations", "> 0", plane_max_iterations);
  Require(plane_fit_max_points >= 3, what, "plane_fit_max_points", ">= 3", plane_fit_max_points);
  Require(plane_refit_max_points >= 3, what, "plane_refit_max_points", ">= 3", plane_refit_max_points);
  Require(plane_max_tilt_deg > 0 && plane_max_tilt_deg < 90, what, "plane_max_tilt_deg", "in (0, 90)",
          plane_max_tilt_deg);
  Require(min_table_fraction > 0 && min_table_fraction <= 1, what, "min_table_fraction", "in (0, 1]",
          min_table_fraction);
  Require(std::isfinite(object_min_height) && object_min_height >= 0, what, "object_min_height", ">= 0",
          object_min_height);
  Require(std::isfinite(cluster_tolerance) && cluster_tolerance >= 0.001, what, "cluster_tolerance", ">= 0.001",
          cluster_tolerance);
  Require(std::isfinite(line_tie_distance) && line_tie_distance >= 0, what, "line_tie_distance", ">= 0",
          line_tie_distance);
  table_surface.Validate();
  Require(std::isfinite(min_cluster_height) && min_cluster_height >= object_min_height, what, "min_cluster_height",
          ">= object_min_height", min_cluster_height);
  Require(std::isfinite(grounded_max_height) && grounded_max_height >= object_min_height, what, "grounded_max_height",
          ">= object_min_height", grounded_max_height);
  Require(min_cluster_points >= 1, what, "min_cluster_points", ">= 1", min_cluster_points);
  Require(max_cluster_points >= min_cluster_points, what, "max_cluster_points", ">= min_cluster_points",
          max_cluster_points);
  Require(std::isfinite(output_leaf) && (output_leaf == 0 || output_leaf >= 0.001), what, "output_leaf",
          "0 or >= 0.001", output_leaf);
  // The clustering's cube keys hold 21 bits per axis (euclidean_clustering.h).
  const double extent = (workspace_max_W - workspace_min_W).maxCoeff();
  Require(extent / (cluster_tolerance / std::sqrt(3.0)) < 2e6, what, "cluster_tolerance",
          "large enough for the workspace (< 2e6 cubes of tolerance / sqrt(3) per axis)", cluster_tolerance);
}

namespace {

// Step 1: the indices of the points inside the workspace box, ascending. In
// blocks: a pass the compiler vectorises, then the compaction. A NaN or
// infinite coordinate fails its comparison with the finite bounds, so the
// box test alone excludes them.
std::vector<int> CropToWorkspace(const pcl::PointCloud<pcl::PointXYZ>& cloud_W, const SegmentationOptions& options) {
  const Eigen::Array3f lo = options.workspace_min_W.cast<float>().array();
  const Eigen::Array3f hi = options.workspace_max_W.cast<float>().array();
  std::vector<int> workspace(cloud_W.size());
  std::size_t inside = 0;
  constexpr std::size_t kBlock = 256;
  alignas(16) std::uint8_t in_box[kBlock];
  const float x0 = lo[0], x1 = hi[0], y0 = lo[1], y1 = hi[1], z0 = lo[2], z1 = hi[2];
  for (std::size_t start = 0; start < cloud_W.size(); start += kBlock) {
    const std::size_t m = std::min(kBlock, cloud_W.size() - start);
    const pcl::PointXYZ* p = &cloud_W[start];
    for (std::size_t k = 0; k < m; ++k) {
      const int x = static_cast<int>(p[k].x >= x0) & static_cast<int>(p[k].x <= x1);
      const int y = static_cast<int>(p[k].y >= y0) & static_cast<int>(p[k].y <= y1);
      const int z = static_cast<int>(p[k].z >= z0) & static_cast<int>(p[k].z <= z1);
      in_box[k] = static_cast<std::uint8_t>(x & y & z);
    }
    for (std::size_t k = 0; k < m; ++k) {
      workspace[inside] = static_cast<int>(start + k);
      inside += in_box[k];
    }
  }
  workspace.resize(inside);
  return workspace;
}

PlaneFitOptions TablePlaneFit(const SegmentationOptions& options) {
  PlaneFitOptions fit;
  fit.distance_threshold = options.plane_distance_threshold;
  fit.max_iterations = options.plane_max_iterations;
  fit.max_sample_points = options.plane_fit_max_points;
  fit.axis = Eigen::Vector3d::UnitZ();
  fit.max_tilt_deg = options.plane_max_tilt_deg;
  fit.max_refit_points = options.plane_refit_max_points;
  return fit;
}

// Step 4: Euclidean clusters of `above`, then the size filter and the
// flat-patch filter. `above` is ascending, so each cluster is too and the
// clusters come by smallest index.
std::vector<std::vector<int>> ObjectSizedClusters(const pcl::PointCloud<pcl::PointXYZ>& cloud_W,
                                                  const std::vector<int>& above, const TableSurface& table,
                                                  const SegmentationOptions& options) {
  EuclideanClusterOptions clustering;
  clustering.tolerance = options.cluster_tolerance;
  auto tall_enough = [&](const std::vector<int>& c) {
    return std::any_of(c.begin(), c.end(), [&](int i) {
      return table.Height(cloud_W[static_cast<std::size_t>(i)].getVector3fMap().cast<double>()) >=
             options.min_cluster_height;
    });
  };
  std::vector<std::vector<int>> kept;
  for (std::vector<int>& c : EuclideanClusters(cloud_W, above, clustering)) {
    const auto size = static_cast<long>(c.size());
    if (size >= options.min_cluster_points && size <= options.max_cluster_points && tall_enough(c))
      kept.push_back(std::move(c));
  }
  return kept;
}

}  // namespace

TableClusters SegmentClusters(const pcl::PointCloud<pcl::PointXYZ>& cloud_W, const SegmentationOptions& options) {
  options.Validate();
  TableClusters result;

  // 1. Crop to the workspace.
  const std::vector<int> workspace = CropToWorkspace(cloud_W, options);
  if (workspace.size() < 3) {
    result.reason = InvalidReason::kEmptyWorkspace;
    return result;
  }

  // 2. The table plane, near-horizontal.
  const std::optional<PlaneFit> plane = FitPlane(cloud_W, workspace, TablePlaneFit(options));
  if (!plane || plane->inlier_fraction < options.min_table_fraction) {
    result.reason = InvalidReason::kNoTablePlane;
    return result;
  }
  const Eigen::Vector4d n = plane->coefficients;  // normal up
  result.table_plane_W = n;

  // 3. Points above the table: above the plane plus its local correction.
  if (options.local_table_surface) {
    result.table_surface = FitTableSurface(cloud_W, workspace, n, options.table_surface);
  } else {
    result.table_surface.plane_W = n;
  }
  const TableSurface& table = result.table_surface;
  const std::vector<int> above = PointsAboveSurface(table, n, cloud_W, workspace, options.object_min_height);

  // 4. Clusters of object size.
  result.clusters = ObjectSizedClusters(cloud_W, above, table, options);
  if (result.clusters.empty()) {
    result.reason = InvalidReason::kNoObjectInView;
    return result;
  }

  // 5. Floating parts join the standing cluster they are over.
  if (options.join_floating_parts) JoinFloatingParts(cloud_W, result.table_surface, options, result.clusters);
  result.ok = true;
  result.reason = InvalidReason::kNone;
  return result;
}

SegmentationResult SegmentObject(const pcl::PointCloud<pcl::PointXYZ>& cloud_W, const Eigen::Isometry3d& X_WC,
                                 const PushLine& line, const SegmentationOptions& options) {
  options.Validate();
  if (!(line.direction_W.allFinite() && line.direction_W.norm() > 1e-9 && line.point_W.allFinite())) {
    throw std::invalid_argument("segmentation: the push line needs a finite point and a non-zero direction");
  }
  SegmentationResult result;
  result.object.X_WC = X_WC;
  TableClusters found = SegmentClusters(cloud_W, options);
  result.table_plane_W = found.table_plane_W;
  if (!found.ok) return Fail(result, found.reason);

  // 6. Order by distance to the push line; among the clusters tied with the
  // nearest, the one nearest the camera is the object.
  struct Kept {
    std::vector<int> indices;
    double line_distance, camera_distance;
  };
  std::vector<Kept> kept;
  for (auto& c : found.clusters) {
    const double to_line = LineDistance(cloud_W, c, line);
    const double to_camera = CameraDistance(cloud_W, c, X_WC.translation());
    kept.push_back({std::move(c), to_line, to_camera});
  }
  std::sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) {
    if (a.line_distance != b.line_distance) return a.line_distance < b.line_distance;
    if (a.camera_distance != b.camera_distance) return a.camera_distance < b.camera_distance;
    return a.indices.front() < b.indices.front();  // disjoint clusters: a total order
  });
  std::size_t object = 0;
  for (std::size_t k = 1; k < kept.size() && kept[k].line_distance <= kept[0].line_distance + options.line_tie_distance; ++k)
    if (kept[k].camera_distance < kept[object].camera_distance) object = k;
  std::rotate(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(object),
              kept.begin() + static_cast<std::ptrdiff_t>(object) + 1);
  for (Kept& k : kept) {
    pcl::PointCloud<pcl::PointXYZ> points = Gather(cloud_W, k.indices);
    if (options.output_leaf > 0) points = Downsample(points, options.output_leaf);
    result.clusters.push_back(features::MakeObjectCloud(points, X_WC));
    result.cluster_line_distance.push_back(k.line_distance);
    result.cluster_camera_distance.push_back(k.camera_distance);
    result.cluster_indices.push_back(std::move(k.indices));
  }
  result.object = result.clusters.front();
  result.object_indices = result.cluster_indices.front();
  result.ok = true;
  result.reason = InvalidReason::kNone;
  return result;
}

}  // namespace agpush::sim
