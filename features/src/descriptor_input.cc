#include "agpush/features/descriptor_input.h"

#include <pcl/common/centroid.h>
#include <pcl/features/normal_3d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace agpush::features {

void NormalOptions::Validate() const {
  if (k < 3) throw std::invalid_argument("normal options: k must be >= 3, got " + std::to_string(k));
}

namespace {

// Why a plane fit gave no normal: all neighbours at one place, or squares of
// coordinates beyond float's range; anything else left is a line of points
// that PCL's solver could not resolve.
std::string WhyDegenerate(const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& chosen) {
  const auto p0 = points[static_cast<std::size_t>(chosen.front())].getVector3fMap();
  bool coincide = true;
  float largest = 0;
  for (const auto j : chosen) {
    const auto p = points[static_cast<std::size_t>(j)].getVector3fMap();
    coincide = coincide && p == p0;
    largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  if (coincide) return "its neighbours coincide (duplicate points)";
  if (largest > 1e18f) return "its coordinates overflow the plane fit (above 1e18)";
  return "its neighbours are collinear";
}

}  // namespace

pcl::PointCloud<pcl::Normal>::Ptr EstimateNormals(const ObjectCloud& cloud,
                                                  const NeighbourSearch::Ptr& tree,
                                                  const NormalOptions& options) {
  options.Validate();
  if (cloud.points->size() < static_cast<std::size_t>(options.k)) {
    throw std::invalid_argument("normals: the cloud has " + std::to_string(cloud.points->size()) +
                                " points, fewer than k = " + std::to_string(options.k));
  }
  // pcl::NormalEstimation's plane fit and viewpoint flip, with one change:
  // a tie for the k-th neighbour is broken by point index, and neighbours at
  // equal distance are summed in index order (NeighbourSearch's order). PCL
  // leaves both to the kd-tree's shape, so a rigidly moved copy of a cloud
  // could get other neighbours and visibly different normals; here it gets
  // the same ones.
  if (tree->getInputCloud() != cloud.points) tree->setInputCloud(cloud.points);
  const auto& points = *cloud.points;
  const std::size_t n = points.size();
  const Eigen::Vector3d vp = cloud.X_WC.translation();
  const float vx = static_cast<float>(vp.x()), vy = static_cast<float>(vp.y()), vz = static_cast<float>(vp.z());
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  normals->resize(n);
  pcl::Indices chosen;
  std::vector<float> d2;
  for (std::size_t i = 0; i < n; ++i) {
    tree->nearestKSearch(points[i], options.k, chosen, d2);
    auto& out = (*normals)[i];
    Eigen::Vector4f plane;
    pcl::computePointNormal(points, chosen, plane, out.curvature);  // NaN when degenerate
    out.normal_x = plane[0];
    out.normal_y = plane[1];
    out.normal_z = plane[2];
    pcl::flipNormalTowardsViewpoint(points[i], vx, vy, vz, out.normal_x, out.normal_y, out.normal_z);
    if (!std::isfinite(out.normal_x) || !std::isfinite(out.normal_y) || !std::isfinite(out.normal_z) ||
        !std::isfinite(out.curvature)) {
      throw std::invalid_argument((cloud.source.empty() ? "" : cloud.source + ": ") + "normals: point " + std::to_string(i) + " has a degenerate " +
                                  std::to_string(options.k) + "-neighbourhood: " + WhyDegenerate(points, chosen) +
                                  "; no normal exists");
    }
  }
  return normals;
}

DescriptorInput PrepareCloudInput(const ObjectCloud& cloud, const NormalOptions& normal_options) {
  ValidateObjectCloud(cloud);
  DescriptorInput in;
  in.cloud = cloud;
  in.tree = std::make_shared<NeighbourSearch>();
  in.tree->setInputCloud(cloud.points);
  in.normals = EstimateNormals(cloud, in.tree, normal_options);
  return in;
}

DescriptorInput PrepareDescriptorInput(const ObjectCloud& cloud, const Trajectory& trajectory,
                                       const std::optional<Eigen::Vector3d>& contact_W,
                                       const NormalOptions& normal_options, const PushActionOptions& push_options) {
  DescriptorInput in = PrepareCloudInput(cloud, normal_options);
  SetPush(EstimatePushAction(cloud, *in.tree, trajectory, contact_W, push_options), &in);
  return in;
}

void SetPush(const PushAction& push, DescriptorInput* input) {
  DescriptorInput& in = *input;
  const ObjectCloud& cloud = in.cloud;
  in.push = push;
  const std::size_t n = cloud.points->size();
  // In double so that moving cloud and push together changes p_A only by the
  // final rounding to float.
  const Eigen::Matrix3d R_AW = in.push.X_WA.linear().transpose();
  const Eigen::Vector3d& p_Wc = in.push.p_Wc;
  in.p_A.resize(3, static_cast<Eigen::Index>(n));
  in.n_A.resize(3, static_cast<Eigen::Index>(n));
  in.curvature.resize(static_cast<Eigen::Index>(n));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = (*cloud.points)[i].getVector3fMap().cast<double>();
    const auto& nn = (*in.normals)[i];
    sum += p;
    in.p_A.col(static_cast<Eigen::Index>(i)) = (R_AW * (p - p_Wc)).cast<float>();
    in.n_A.col(static_cast<Eigen::Index>(i)) =
        (R_AW * Eigen::Vector3d(nn.normal_x, nn.normal_y, nn.normal_z)).cast<float>();
    in.curvature[static_cast<Eigen::Index>(i)] = nn.curvature;
  }
  in.centroid_W = (sum / static_cast<double>(n)).cast<float>();
}

}  // namespace agpush::features
