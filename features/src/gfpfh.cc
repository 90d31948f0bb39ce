#include "agpush/features/gfpfh.h"

#include <pcl/features/gfpfh.h>
#include <pcl/octree/octree_search.h>

#include <cmath>
#include <stdexcept>

namespace agpush::features {

void GfpfhOptions::Validate() const {
  if (!(octree_leaf > 0))
    throw std::invalid_argument("gfpfh options: octree_leaf must be > 0, got " + std::to_string(octree_leaf));
  if (!(edge_curvature > 0 && edge_curvature <= 1.0 / 3.0))
    throw std::invalid_argument("gfpfh options: edge_curvature must be in (0, 1/3], got " + std::to_string(edge_curvature));
}

std::vector<std::uint32_t> GfpfhSurfaceClasses(const DescriptorInput& input, const GfpfhOptions& options) {
  options.Validate();
  const float cos30 = static_cast<float>(std::cos(M_PI / 6));
  std::vector<std::uint32_t> classes(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    const auto& n = (*input.normals)[i];
    std::uint32_t c;
    if (n.curvature >= options.edge_curvature) c = 5;
    else if (n.normal_z >= cos30) c = 1;
    else if (n.normal_z >= 0.5f) c = 2;
    else if (n.normal_z > -0.5f) c = 3;
    else c = 4;
    classes[i] = c;
  }
  return classes;
}

Eigen::VectorXf ComputeGfpfh(const DescriptorInput& input, const GfpfhOptions& options) {
  const std::vector<std::uint32_t> classes = GfpfhSurfaceClasses(input, options);
  {
    pcl::octree::OctreePointCloudSearch<pcl::PointXYZ> octree(options.octree_leaf);
    octree.setInputCloud(input.cloud.points);
    octree.addPointsFromInputCloud();
    if (octree.getLeafCount() < 2) {
      throw std::invalid_argument("gfpfh: the cloud occupies " + std::to_string(octree.getLeafCount()) +
                                  " octree leaf of " + std::to_string(options.octree_leaf) +
                                  " m; at least 2 are needed for a line histogram");
    }
  }
  auto labels = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  labels->resize(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    const auto& p = (*input.cloud.points)[i];
    (*labels)[i].x = p.x;
    (*labels)[i].y = p.y;
    (*labels)[i].z = p.z;
    (*labels)[i].label = classes[i];
  }
  pcl::GFPFHEstimation<pcl::PointXYZ, pcl::PointXYZL, pcl::GFPFHSignature16> gfpfh;
  gfpfh.setInputCloud(input.cloud.points);
  gfpfh.setInputLabels(labels);
  gfpfh.setOctreeLeafSize(options.octree_leaf);
  gfpfh.setNumberOfClasses(kGfpfhClasses);
  gfpfh.setSearchMethod(input.tree);
  gfpfh.setKSearch(1);  // unused by GFPFH, but PCL's initCompute insists on a search parameter
  pcl::PointCloud<pcl::GFPFHSignature16> out;
  gfpfh.compute(out);
  if (out.size() != 1) throw std::invalid_argument("gfpfh: PCL's GFPFHEstimation produced no signature");
  return Eigen::Map<const Eigen::VectorXf>(out[0].histogram, kGfpfhDims);
}

std::vector<std::string> GfpfhFeatureNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (int b = 0; b < kGfpfhDims; ++b) names.push_back(prefix + ".b" + std::to_string(b));
  return names;
}

}  // namespace agpush::features
