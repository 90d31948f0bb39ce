#include "plane_fit.h"

#include <pcl/common/centroid.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace agpush::sim {
namespace {

double Distance(const Eigen::Vector4d& plane, const pcl::PointXYZ& p) {
  return std::abs(plane[0] * p.x + plane[1] * p.y + plane[2] * p.z + plane[3]);
}

// Least-squares plane through the points (smallest principal direction),
// accumulated in double.
std::optional<Eigen::Vector4d> Refit(const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::Indices& indices) {
  if (indices.size() < 3) return std::nullopt;
  Eigen::Matrix3d covariance;
  Eigen::Vector4d centroid;
  if (pcl::computeMeanAndCovarianceMatrix(cloud, indices, covariance, centroid) < 3) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d n = solver.eigenvectors().col(0).normalized();
  return Eigen::Vector4d(n.x(), n.y(), n.z(), -n.dot(centroid.head<3>()));
}

// Every k-th index, k chosen so that at most `limit` remain (all for 0).
std::vector<int> EvenSubsample(const std::vector<int>& indices, int limit) {
  if (limit <= 0 || indices.size() <= static_cast<std::size_t>(limit)) return indices;
  const std::size_t stride = (indices.size() + static_cast<std::size_t>(limit) - 1) / static_cast<std::size_t>(limit);
  std::vector<int> out;
  out.reserve(indices.size() / stride + 1);
  for (std::size_t k = 0; k < indices.size(); k += stride) out.push_back(indices[k]);
  return out;
}

}  // namespace

std::optional<PlaneFit> FitPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& all_indices,
                                 const PlaneFitOptions& options) {
  if (all_indices.size() < 3) return std::nullopt;
  auto sample = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i : EvenSubsample(all_indices, options.max_sample_points)) sample->push_back(cloud[static_cast<std::size_t>(i)]);
  const std::vector<int> indices = EvenSubsample(all_indices, options.max_refit_points);
  const double cos_max_tilt = std::cos(options.max_tilt_deg * M_PI / 180.0);
  const Eigen::Vector3d axis = options.axis.normalized();

  for (int attempt = 0; attempt < options.max_attempts && sample->size() >= 3; ++attempt) {
    auto model = std::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(sample);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.distance_threshold);
    ransac.setMaxIterations(options.max_iterations);
    if (!ransac.computeModel()) return std::nullopt;
    Eigen::VectorXf c;
    ransac.getModelCoefficients(c);
    Eigen::Vector4d plane = c.cast<double>();
    if (plane.head<3>().dot(axis) < 0) plane = -plane;

    // Least-squares refits on every point of the band, repeated so the band
    // settles on the refined plane rather than on the RANSAC sample's.
    for (int refit = 0; refit < options.refits; ++refit) {
      pcl::Indices inliers;
      for (int i : indices) {
        if (Distance(plane, cloud[static_cast<std::size_t>(i)]) <= options.distance_threshold) inliers.push_back(i);
      }
      const auto refined = Refit(cloud, inliers);
      if (!refined) break;
      plane = *refined;
      if (plane.head<3>().dot(axis) < 0) plane = -plane;
    }
    if (plane.head<3>().dot(axis) >= cos_max_tilt) {
      std::size_t within = 0;
      for (int i : indices) within += Distance(plane, cloud[static_cast<std::size_t>(i)]) <= options.distance_threshold;
      return PlaneFit{plane, static_cast<double>(within) / static_cast<double>(indices.size())};
    }
    // A wall or another steep plane: set its points aside and look again.
    pcl::Indices sample_inliers;
    ransac.getInliers(sample_inliers);
    std::vector<bool> drop(sample->size(), false);
    for (int i : sample_inliers) drop[static_cast<std::size_t>(i)] = true;
    auto rest = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (std::size_t i = 0; i < sample->size(); ++i)
      if (!drop[i]) rest->push_back((*sample)[i]);
    sample = rest;
  }
  return std::nullopt;
}

}  // namespace agpush::sim
