#pragma once
/// @file
/// PFH (Rusu et al. 2008) used as a global descriptor, as in the paper's
/// "Object Centroid PFH" and "Contact Point PFH" rows.
///
/// One 125-bin histogram (5 subdivisions of each of PCL's pair features
/// theta, alpha, phi) over every pair of points of the pair set, binned and
/// weighted exactly like pcl::PFHEstimation (each pair adds 100 / C(n, 2)).
/// The pair set is the query point followed by a deterministic subsample of
/// the cloud: every cloud point when there are at most `max_pair_points`, else
/// the first point (in cloud order) of each occupied cell of a voxel grid
/// anchored at the cloud's bounding-box minimum, whose leaf starts at
/// diagonal/√max_pair_points and grows by 10 % until at most max_pair_points
/// cells are occupied. All pairs of 5 k points would take seconds.
///
/// Query points: `pfh-centroid` uses the centroid with the renormalised mean
/// normal; `pfh-contact` uses p_c with n_c as its normal.

#include "agpush/base/field_list.h"
#include "agpush/features/descriptor_input.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace agpush::features {

enum class PfhQuery { kCentroid, kContact };

struct PfhOptions {
  int max_pair_points = 500;  ///< cap on the subsample, >= 2
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(max_pair_points));
  }
  void Validate() const;
};

constexpr int kPfhSubdivisions = 5;
constexpr int kPfhDims = kPfhSubdivisions * kPfhSubdivisions * kPfhSubdivisions;

/// Indices into the cloud of the subsample (see the file comment).
std::vector<int> PfhSubsample(const DescriptorInput& input, int max_pair_points);

/// The bin (0..124) pcl::PFHEstimation gives the pair (p1, n1), (p2, n2), or
/// -1 when PCL skips it (coincident points, or p2 − p1 parallel to the normal).
int PfhPairBin(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1, const Eigen::Vector4f& p2, const Eigen::Vector4f& n2);

/// The PFH of every pair among `points` with `normals` (w components ignored),
/// pairs (i, j) for j < i, exactly as pcl::PFHEstimation::computePointPFHSignature.
Eigen::VectorXf PfhOverAllPairs(const std::vector<Eigen::Vector4f>& points, const std::vector<Eigen::Vector4f>& normals);

/// The part of a PFH that does not depend on the query point: the subsample
/// and the bin counts of every pair within it. Both PFH rows of a sample share
/// it; only the pairs with their query point differ.
struct PfhPairSet {
  std::vector<Eigen::Vector4f> points, normals;  ///< the subsample, in PfhSubsample order
  std::array<int, kPfhDims> counts{};            ///< pairs (i, j), j < i, of the subsample per bin
};

PfhPairSet CountPfhPairs(const DescriptorInput& input, const PfhOptions& options);

/// The query point and its normal (w = 1 and 0).
std::pair<Eigen::Vector4f, Eigen::Vector4f> PfhQueryPoint(const DescriptorInput& input, PfhQuery query);

/// The PFH of the pair set {query} ∪ subsample. Equal to PfhOverAllPairs of
/// that set bit for bit: every pair adds the same increment, so a bin's value
/// is that increment added count times, whatever the order of the pairs.
Eigen::VectorXf PfhWithQuery(const PfhPairSet& pairs, const Eigen::Vector4f& query_point,
                             const Eigen::Vector4f& query_normal);

Eigen::VectorXf ComputePfh(const DescriptorInput& input, PfhQuery query, const PfhOptions& options);

/// Names "<prefix>.theta<i>_alpha<j>_phi<k>", PCL's bin order (theta fastest).
std::vector<std::string> PfhFeatureNames(const std::string& prefix);

}  // namespace agpush::features
