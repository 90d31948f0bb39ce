#pragma once
/// @file
/// GFPFH, the Global Fast Point Feature Histogram (Rusu et al. 2009), over
/// the object cloud: pcl::GFPFHEstimation's values, computed without its
/// per-line allocations and repeated leaf lookups (each voxel's label is
/// found once, on PCL's own octree keys).
///
/// GFPFH needs a surface class per point; the paper does not say how its
/// points were labelled. agpush's rule uses the shared k = 9 normals (oriented
/// toward the camera) and curvatures, classes numbered from 1 because PCL
/// reserves 0 for empty cells:
///   5 edge     curvature >= edge_curvature (default 0.05: corners, rims, noise)
///   1 up       n_z >= cos 30°             (tops, the table-parallel faces)
///   2 inclined 0.5 <= n_z < cos 30°
///   3 side     −0.5 < n_z < 0.5           (walls facing the camera or sideways)
///   4 down     n_z <= −0.5
/// GFPFH then builds an octree (leaf `octree_leaf`), labels each occupied leaf
/// by its dominant class, walks the line between every pair of occupied
/// leaves, and histograms (16 bins, min..max) the histogram-intersection
/// distance of each line's class-transition histogram to the mean one.
/// The 2 cm leaf keeps the O(cells²) line walk at a few milliseconds.

#include "agpush/base/field_list.h"
#include "agpush/features/descriptor_input.h"

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::features {

struct GfpfhOptions {
  double octree_leaf = 0.02;     ///< [m], > 0
  double edge_curvature = 0.05;  ///< curvature at or above which a point is "edge", in (0, 1/3]
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(octree_leaf));
    a->Visit(AGPUSH_NVP(edge_curvature));
  }
  void Validate() const;
};

constexpr int kGfpfhDims = 16;
constexpr int kGfpfhClasses = 5;

/// The surface class (1..5, see the file comment) of every point.
std::vector<std::uint32_t> GfpfhSurfaceClasses(const DescriptorInput& input, const GfpfhOptions& options);

/// Throws std::invalid_argument when the cloud occupies fewer than 2 leaves.
Eigen::VectorXf ComputeGfpfh(const DescriptorInput& input, const GfpfhOptions& options);

/// Names "<prefix>.b<bin>".
std::vector<std::string> GfpfhFeatureNames(const std::string& prefix);

}  // namespace agpush::features
