#pragma once
/// @file
/// AGSF, the authors' earlier 35-dimensional action-grounded shape feature
/// ([3] in the paper), which the paper does not define. This is agpush's
/// reconstruction of it.
///
/// Seven parts of the cloud, in the action frame A:
///   all            the whole cloud
///   x_lo, x_hi     the halves x < c_x and x >= c_x
///   y_lo, y_hi     likewise along y
///   z_lo, z_hi     likewise along z
/// where c is the cloud centroid in A (so the cutting planes are axis-aligned
/// planes of A through the centroid). Five values per part, 7 × 5 = 35:
///   centroid_x, centroid_y, centroid_z  mean point of the part in A
///                                       (grounded: relative to p_c; Non-AGSF:
///                                       relative to the cloud centroid)
///   curvature                           mean point curvature of the part
///   fraction                            the part's share of the cloud's points
/// An empty part is zeros.

#include "agpush/features/grounding.h"

#include <string>
#include <vector>

namespace agpush::features {

constexpr int kAgsfDims = 35;

Eigen::VectorXf ComputeAgsf(const DescriptorInput& input, Grounding grounding);

/// The same from shared origins in A: the centroid (it splits the halves) and
/// the grounding origin.
Eigen::VectorXf ComputeAgsf(const DescriptorInput& input, const Eigen::Vector3f& centroid_A, const Eigen::Vector3f& origin_A);

/// Names "<prefix>.<part>.<value>", e.g. "agsf.x_lo.centroid_x".
std::vector<std::string> AgsfFeatureNames(const std::string& prefix);

}  // namespace agpush::features
