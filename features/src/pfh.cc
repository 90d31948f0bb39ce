#include "agpush/features/pfh.h"

#include "agpush/features/octree_cells.h"

#include <pcl/features/pfh_tools.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace agpush::features {

void PfhOptions::Validate() const {
  if (max_pair_points < 2)
    throw std::invalid_argument("pfh options: max_pair_points must be >= 2, got " + std::to_string(max_pair_points));
}

std::vector<int> PfhSubsample(const DescriptorInput& input, int max_pair_points) {
  const auto& cloud = *input.cloud.points;
  std::vector<int> all(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) all[i] = static_cast<int>(i);
  if (cloud.size() <= static_cast<std::size_t>(max_pair_points)) return all;

  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = cloud[i].getVector3fMap();
  const CellBox box = TightBox(p);
  double leaf = std::max(1e-6, static_cast<double>(box.extent.norm()) / std::sqrt(static_cast<double>(max_pair_points)));
  while (true) {
    const Eigen::Vector3d dims = (box.extent.cast<double>() / leaf).array().floor() + 1.0;
    std::unordered_set<std::int64_t> seen;
    std::vector<int> picked;
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      const Eigen::Vector3d c = ((p.col(i) - box.min).cast<double>() / leaf).array().floor();
      const auto key = static_cast<std::int64_t>(c.x() + dims.x() * (c.y() + dims.y() * c.z()));
      if (seen.insert(key).second) picked.push_back(static_cast<int>(i));
      if (picked.size() > static_cast<std::size_t>(max_pair_points)) break;
    }
    if (picked.size() <= static_cast<std::size_t>(max_pair_points)) return picked;
    leaf *= 1.1;
  }
}

Eigen::VectorXf PfhOverAllPairs(const std::vector<Eigen::Vector4f>& points, const std::vector<Eigen::Vector4f>& normals) {
  Eigen::VectorXf hist = Eigen::VectorXf::Zero(kPfhDims);
  const std::size_t n = points.size();
  if (n < 2) return hist;
  const float hist_incr = 100.0f / static_cast<float>(n * (n - 1) / 2);
  const float d_pi = 1.0f / (2.0f * static_cast<float>(M_PI));
  const int s = kPfhSubdivisions;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      float f1, f2, f3, f4;
      if (!pcl::computePairFeatures(points[i], normals[i], points[j], normals[j], f1, f2, f3, f4)) continue;
      const int b1 = std::clamp(static_cast<int>(std::floor(s * ((f1 + M_PI) * d_pi))), 0, s - 1);
      const int b2 = std::clamp(static_cast<int>(std::floor(s * ((f2 + 1.0) * 0.5))), 0, s - 1);
      const int b3 = std::clamp(static_cast<int>(std::floor(s * ((f3 + 1.0) * 0.5))), 0, s - 1);
      hist[b1 + s * b2 + s * s * b3] += hist_incr;
    }
  }
  return hist;
}

Eigen::VectorXf ComputePfh(const DescriptorInput& input, PfhQuery query, const PfhOptions& options) {
  options.Validate();
  std::vector<Eigen::Vector4f> points, normals;
  if (query == PfhQuery::kCentroid) {
    Eigen::Vector3f mean_n = Eigen::Vector3f::Zero();
    for (const auto& n : *input.normals) mean_n += n.getNormalVector3fMap();
    points.push_back(Eigen::Vector4f(input.centroid_W.x(), input.centroid_W.y(), input.centroid_W.z(), 1.f));
    mean_n.normalize();
    normals.push_back(Eigen::Vector4f(mean_n.x(), mean_n.y(), mean_n.z(), 0.f));
  } else {
    const Eigen::Vector3f c = input.push.p_Wc.cast<float>();
    const Eigen::Vector3f n = input.push.n_W.cast<float>();
    points.push_back(Eigen::Vector4f(c.x(), c.y(), c.z(), 1.f));
    normals.push_back(Eigen::Vector4f(n.x(), n.y(), n.z(), 0.f));
  }
  for (int i : PfhSubsample(input, options.max_pair_points)) {
    points.push_back((*input.cloud.points)[static_cast<std::size_t>(i)].getVector4fMap());
    normals.push_back((*input.normals)[static_cast<std::size_t>(i)].getNormalVector4fMap());
  }
  return PfhOverAllPairs(points, normals);
}

std::vector<std::string> PfhFeatureNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (int k = 0; k < kPfhSubdivisions; ++k)
    for (int j = 0; j < kPfhSubdivisions; ++j)
      for (int i = 0; i < kPfhSubdivisions; ++i)
        names.push_back(prefix + ".theta" + std::to_string(i) + "_alpha" + std::to_string(j) + "_phi" + std::to_string(k));
  return names;
}

}  // namespace agpush::features
