#pragma once
/// @file
/// What every descriptor shares, computed once per (cloud, push): the kd-tree,
/// the surface normals and curvatures, the push action, and the cloud expressed
/// in the action frame.
///
/// Normals follow the paper (Sec. III, via Rusu's thesis pp. 45–50): PCL's
/// NormalEstimation plane fit (pcl::computePointNormal) over the k = 9 nearest
/// neighbours, oriented toward the camera position (the PCD VIEWPOINT).
/// Curvature is λ0/(λ0+λ1+λ2) of the neighbourhood covariance, as PCL computes
/// it. One difference from pcl::NormalEstimation: ties for the k-th nearest
/// neighbour are broken by point index, so that a rigidly moved cloud gets the
/// same neighbourhoods (PCL leaves ties to the kd-tree's shape). Without ties
/// the normals equal pcl::NormalEstimation's bit for bit. The neighbours come
/// from NeighbourSearch, in (squared distance, index) order.

#include "agpush/base/field_list.h"
#include "agpush/features/neighbour_search.h"
#include "agpush/features/push_action.h"

#include <Eigen/Core>
#include <pcl/point_types.h>

#include <optional>

namespace agpush::features {

struct NormalOptions {
  int k = 9;          ///< neighbours per normal (the paper's value), >= 3
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(k));
  }
  void Validate() const;
};

struct DescriptorInput {
  ObjectCloud cloud;                                   ///< the input cloud (table frame W)
  NeighbourSearch::Ptr tree;                           ///< indexes cloud.points
  pcl::PointCloud<pcl::Normal>::Ptr normals;           ///< one per point, unit, finite, oriented to the camera
  PushAction push;
  Eigen::Matrix3Xf p_A;       ///< points in the action frame A, one column per point
  Eigen::Matrix3Xf n_A;       ///< normals in A
  Eigen::VectorXf curvature;  ///< per point
  Eigen::Vector3f centroid_W = Eigen::Vector3f::Zero();

  std::size_t size() const { return static_cast<std::size_t>(p_A.cols()); }
};

/// Normals for a cloud with its kd-tree. Throws std::invalid_argument when the
/// cloud has fewer than k points, or when a neighbourhood is degenerate (all
/// its points coincide) so that no normal exists there.
pcl::PointCloud<pcl::Normal>::Ptr EstimateNormals(const ObjectCloud& cloud,
                                                  const NeighbourSearch::Ptr& tree,
                                                  const NormalOptions& options);

/// The push-independent part of a DescriptorInput: the validated cloud, its
/// kd-tree and normals (the costly part; a planner scoring many candidate
/// pushes on one cloud computes it once). push, p_A, n_A, curvature and
/// centroid_W are left empty until SetPush.
DescriptorInput PrepareCloudInput(const ObjectCloud& cloud, const NormalOptions& normal_options);

/// Sets the push and the action-frame coordinates of an input from
/// PrepareCloudInput (or replaces those of a complete one).
void SetPush(const PushAction& push, DescriptorInput* input);

/// Validates the cloud, builds the kd-tree and normals, estimates the push and
/// transforms everything into the action frame (PrepareCloudInput, then
/// EstimatePushAction and SetPush).
DescriptorInput PrepareDescriptorInput(const ObjectCloud& cloud, const Trajectory& trajectory,
                                       const std::optional<Eigen::Vector3d>& contact_W,
                                       const NormalOptions& normal_options, const PushActionOptions& push_options);

}  // namespace agpush::features
