#pragma once
/// @file
/// AGOSF, action-grounded octree shape features (paper Sec. III), and its
/// non-grounded twin Non-AGOSF (Sec. IV-B).
///
/// The octree (see octree_cells.h) divides the cloud's tight bounding box in
/// the action frame, so cell edge lengths follow the cloud's extent per axis.
/// Every cell at every level gives 8 values, in this order:
///   normal_x, normal_y, normal_z  mean of the point normals in A, renormalised
///   centroid_x, centroid_y, centroid_z  mean point in A (grounded: relative to
///                                       p_c; Non-: relative to the centroid)
///   count        raw point count (or its fraction of the cloud, as an option)
///   curvature    mean point curvature
/// An empty cell is all zeros (the paper's choice). Dimensions: 8·Σ_{l<D} 8^l,
/// so agosf-2 = 72 and agosf-3 = 584 (the paper's "AGOSF-2" and "AGOSF-3").

#include "agpush/base/field_list.h"
#include "agpush/features/grounding.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::features {

struct AgosfOptions {
  bool count_as_fraction = false;  ///< false: raw counts as in the paper; true: count / N
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(count_as_fraction));
  }
};

constexpr int kAgosfValuesPerCell = 8;

/// The AGOSF vector for `levels` octree levels (1..kMaxOctreeLevels).
Eigen::VectorXf ComputeAgosf(const DescriptorInput& input, int levels, Grounding grounding, const AgosfOptions& options);

/// The same from shared parts: `cells`, AssignOctreeCells of p_A in its tight
/// box with at least `levels` rows (the first `levels` are used: a shallower
/// octree's cells are a deeper one's first rows), and the grounding origin in A.
Eigen::VectorXf ComputeAgosf(const DescriptorInput& input, const Eigen::MatrixXi& cells, int levels,
                             const Eigen::Vector3f& origin_A, const AgosfOptions& options);

/// The cells ComputeAgosf uses: the tight box of p_A.
Eigen::MatrixXi AgosfCells(const DescriptorInput& input, int levels);

/// Names "<prefix>.l<level>.c<cell>.<value>", e.g. "agosf-3.l2.c17.centroid_x".
std::vector<std::string> AgosfFeatureNames(const std::string& prefix, int levels);

}  // namespace agpush::features
