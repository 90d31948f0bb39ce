#include "agpush/features/grsd.h"

#include <pcl/features/grsd.h>

#include <stdexcept>

namespace agpush::features {

void GrsdOptions::Validate() const {
  if (!(radius > 0)) throw std::invalid_argument("grsd options: radius must be > 0, got " + std::to_string(radius));
}

const std::vector<std::string>& GrsdTypeNames() {
  static const std::vector<std::string> kNames = {"noise", "plane", "cylinder", "sphere", "edge", "empty"};
  return kNames;
}

Eigen::VectorXf ComputeGrsd(const DescriptorInput& input, const GrsdOptions& options) {
  options.Validate();
  pcl::GRSDEstimation<pcl::PointXYZ, pcl::Normal, pcl::GRSDSignature21> grsd;
  grsd.setInputCloud(input.cloud.points);
  grsd.setInputNormals(input.normals);
  grsd.setSearchMethod(input.tree);
  grsd.setRadiusSearch(options.radius);
  pcl::PointCloud<pcl::GRSDSignature21> out;
  grsd.compute(out);
  if (out.size() != 1) throw std::invalid_argument("grsd: PCL's GRSDEstimation produced no signature");
  return Eigen::Map<const Eigen::VectorXf>(out[0].histogram, kGrsdDims);
}

std::vector<std::string> GrsdFeatureNames(const std::string& prefix) {
  const auto& types = GrsdTypeNames();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < types.size(); ++i)
    for (std::size_t j = i; j < types.size(); ++j) names.push_back(prefix + "." + types[i] + "-" + types[j]);
  return names;
}

}  // namespace agpush::features
