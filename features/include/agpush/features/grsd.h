#pragma once
/// @file
/// GRSD, the Global Radius-based Surface Descriptor (Marton et al. 2010), by
/// pcl::GRSDEstimation over the object cloud and its shared normals.
///
/// PCL voxelises the cloud with leaf = `radius`, estimates RSD principal radii
/// at every voxel from the neighbours within `radius`, classifies each voxel
/// (PCL's thresholds: plane if r_min > 0.1 m, cylinder if r_max > 0.175 m,
/// noise/corner if r_min < 0.015 m, sphere if r_max − r_min < 0.05 m, else
/// edge) and counts type transitions between each voxel and its 26
/// neighbours, "empty" included. The 21 values are those counts over the
/// unordered type pairs, types in PCL's order: noise, plane, cylinder, sphere,
/// edge, empty.
///
/// agpush's radius is 2 cm: large enough that Kinect noise (σ_z ≈ 1.5–3 mm at
/// 0.6–1 m) does not turn every plane into "noise", small enough that a
/// yoghurt bottle (r ≈ 3.5 cm) still reads as a cylinder.

#include "agpush/base/field_list.h"
#include "agpush/features/descriptor_input.h"

#include <string>
#include <vector>

namespace agpush::features {

struct GrsdOptions {
  double radius = 0.02;  ///< voxel leaf and RSD search radius [m], > 0
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(radius));
  }
  void Validate() const;
};

constexpr int kGrsdDims = 21;

/// PCL's surface type names, in its index order (5 is "empty").
const std::vector<std::string>& GrsdTypeNames();

Eigen::VectorXf ComputeGrsd(const DescriptorInput& input, const GrsdOptions& options);

/// Names "<prefix>.<type>-<type>", e.g. "grsd.plane-empty".
std::vector<std::string> GrsdFeatureNames(const std::string& prefix);

}  // namespace agpush::features
