#pragma once
/// @file
/// VFH (Rusu et al. 2010) as PCL computes it, and AGVFH, the paper's
/// action-grounded VFH (Sec. II).
///
/// Both give 308 unnormalised bins (scale variance, as in CVFH: counts, not
/// percentages), in PCL's block order:
///   theta  45  f1 = atan2(w·n_j, u·n_j)
///   alpha  45  f2 = v·n_j
///   phi    45  f3 = u·(p_j − p_r)/‖p_j − p_r‖
///   dist   45  f4 = ‖p_j − p_r‖, one bin per centimetre (normalize_distances off)
///   view  128  viewpoint component
///
/// VFH (`vfh-origin`, `vfh-contact`) reproduces pcl::VFHEstimation with
/// setNormalizeBins(false), setNormalizeDistance(false) and
/// setFillSizeComponent(true): reference point the centroid with the plain
/// (not renormalised) mean normal, PCL's pair features (with their
/// source/target swap), and a viewpoint component binning n_j · d, where d is
/// the viewpoint-to-centroid direction. Like PCL, d is normalised as a
/// homogeneous 4-vector whose w is −1 (compute3DCentroid sets w = 1), which
/// scales every cosine by ‖v‖/√(‖v‖²+1); kept so that results match PCL-based
/// work such as the paper's.
///
/// Binning of f2 and f3: PCL ≤ 1.10 (the paper's era) maps a cosine f to bin
/// floor(45·(f+1)/2). PCL ≥ 1.11 bins them with the angle formula
/// floor(45·(f+π)/2π), which squeezes [−1, 1] into the middle third: a
/// regression. agpush matches ≤ 1.10 by default; kPcl111 exists to compare
/// against the installed PCL bin for bin.
///
/// AGVFH: the reference point is the contact p_c and u = n_c (the push
/// vector); every cloud point p_j is paired with it without PCL's swap:
/// v = u × (p_j − p_c) / ‖u × (p_j − p_c)‖, w = u × v (eqs. 3–4). The
/// viewpoint component bins the cosine n_c · n_j.

#include "agpush/base/field_list.h"
#include "agpush/features/descriptor_input.h"

#include <string>
#include <vector>

namespace agpush::features {

enum class VfhAngleBinning {
  kPcl110,  ///< f2, f3 binned as (f+1)/2 (PCL ≤ 1.10, the paper's era); the default
  kPcl111,  ///< f2, f3 binned as (f+π)/2π (PCL ≥ 1.11)
};

enum class VfhViewpoint {
  kCamera,   ///< the camera position from the PCD VIEWPOINT (`vfh-origin`)
  kContact,  ///< the contact point p_c (`vfh-contact`)
};

struct VfhOptions {
  VfhAngleBinning binning = VfhAngleBinning::kPcl110;
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(binning));
  }
};

constexpr int kVfhDims = 308;

/// The viewpoint-free part of a VFH: the 180 shape bins (pairs of the
/// centroid with each point) and the centroid. `vfh-origin` and `vfh-contact`
/// of one sample share it.
struct VfhShape {
  Eigen::VectorXf histogram;
  Eigen::Vector4f centroid;
};

VfhShape ComputeVfhShape(const DescriptorInput& input, const VfhOptions& options);

/// The shape bins followed by the 128 viewpoint bins.
Eigen::VectorXf ComputeVfh(const DescriptorInput& input, const VfhShape& shape, VfhViewpoint viewpoint);

Eigen::VectorXf ComputeVfh(const DescriptorInput& input, VfhViewpoint viewpoint, const VfhOptions& options);
Eigen::VectorXf ComputeAgvfh(const DescriptorInput& input, const VfhOptions& options);

/// Names "<prefix>.<block>.b<bin>", e.g. "agvfh.phi.b12".
std::vector<std::string> VfhFeatureNames(const std::string& prefix);

}  // namespace agpush::features
