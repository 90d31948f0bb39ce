#include "agpush/features/vfh.h"

#include <pcl/common/centroid.h>
#include <pcl/features/pfh_tools.h>
#include <pcl/pcl_macros.h>

#include <algorithm>
#include <cmath>

namespace agpush::features {
namespace {

constexpr int kAngleBins = 45;
constexpr int kViewBins = 128;

// Accumulates the four shape blocks with PCL's arithmetic, so that equal
// inputs give equal bins.
class ShapeHistogram {
 public:
  explicit ShapeHistogram(VfhAngleBinning binning) : binning_(binning), hist_(Eigen::VectorXf::Zero(4 * kAngleBins)) {}

  void Add(float f1, float f2, float f3, float f4) {
    Bump(0, std::floor(kAngleBins * ((f1 + M_PI) * d_pi_)));
    Bump(1, CosineBin(f2));
    Bump(2, CosineBin(f3));
    Bump(3, pcl_round(f4 * 100));
  }

  const Eigen::VectorXf& histogram() const { return hist_; }

 private:
  double CosineBin(float f) const {
    if (binning_ == VfhAngleBinning::kPcl111) return std::floor(kAngleBins * ((f + M_PI) * d_pi_));
    return std::floor(kAngleBins * ((f + 1.0) * 0.5));
  }
  void Bump(int block, double raw) {
    const int bin = std::clamp(static_cast<int>(raw), 0, kAngleBins - 1);
    hist_[block * kAngleBins + bin] += 1.f;
  }

  VfhAngleBinning binning_;
  const float d_pi_ = 1.0f / (2.0f * static_cast<float>(M_PI));
  Eigen::VectorXf hist_;
};

void AddViewBin(double cosine, Eigen::VectorXf* view) {
  const double alpha = (cosine + 1.0) * 0.5;
  const int bin = std::clamp(static_cast<int>(std::floor(alpha * kViewBins)), 0, kViewBins - 1);
  (*view)[bin] += 1.f;
}

Eigen::VectorXf Concatenate(const Eigen::VectorXf& shape, const Eigen::VectorXf& view) {
  Eigen::VectorXf out(kVfhDims);
  out << shape, view;
  return out;
}

}  // namespace

VfhShape ComputeVfhShape(const DescriptorInput& input, const VfhOptions& options) {
  const auto& cloud = *input.cloud.points;
  const auto& normals = *input.normals;
  Eigen::Vector4f centroid_p;
  pcl::compute3DCentroid(cloud, centroid_p);
  Eigen::Vector4f centroid_n = Eigen::Vector4f::Zero();
  for (const auto& n : normals) centroid_n.noalias() += n.getNormalVector4fMap();
  centroid_n /= static_cast<float>(normals.size());

  ShapeHistogram shape(options.binning);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    float f1, f2, f3, f4;
    if (!pcl::computePairFeatures(centroid_p, centroid_n, cloud[i].getVector4fMap(), normals[i].getNormalVector4fMap(),
                                  f1, f2, f3, f4)) {
      continue;
    }
    shape.Add(f1, f2, f3, f4);
  }
  return {shape.histogram(), centroid_p};
}

Eigen::VectorXf ComputeVfh(const DescriptorInput& input, const VfhShape& shape, VfhViewpoint viewpoint) {
  const Eigen::Vector3d vp =
      viewpoint == VfhViewpoint::kCamera ? input.cloud.X_WC.translation() : input.push.p_Wc;
  Eigen::Vector4f d_vp_p = Eigen::Vector4f(static_cast<float>(vp.x()), static_cast<float>(vp.y()),
                                           static_cast<float>(vp.z()), 0.f) - shape.centroid;
  d_vp_p.normalize();
  Eigen::VectorXf view = Eigen::VectorXf::Zero(kViewBins);
  for (const auto& n : *input.normals) {
    const Eigen::Vector4f normal(n.normal[0], n.normal[1], n.normal[2], 0);
    AddViewBin(normal.dot(d_vp_p), &view);
  }
  return Concatenate(shape.histogram, view);
}

Eigen::VectorXf ComputeVfh(const DescriptorInput& input, VfhViewpoint viewpoint, const VfhOptions& options) {
  return ComputeVfh(input, ComputeVfhShape(input, options), viewpoint);
}

Eigen::VectorXf ComputeAgvfh(const DescriptorInput& input, const VfhOptions& options) {
  // Angles and distances are rotation invariant, so the action frame's
  // coordinates serve: p_c is its origin.
  const Eigen::Vector3f u = (input.push.X_WA.linear().transpose() * input.push.n_W).cast<float>();
  ShapeHistogram shape(options.binning);
  Eigen::VectorXf view = Eigen::VectorXf::Zero(kViewBins);
  for (Eigen::Index j = 0; j < input.p_A.cols(); ++j) {
    const Eigen::Vector3f d = input.p_A.col(j);
    const Eigen::Vector3f n_j = input.n_A.col(j);
    AddViewBin(u.dot(n_j), &view);
    const float f4 = d.norm();
    if (f4 == 0.f) continue;  // p_c itself: no pair direction
    Eigen::Vector3f v = u.cross(d);
    const float v_norm = v.norm();
    if (v_norm == 0.f) continue;  // p_j on the push line
    v /= v_norm;
    const Eigen::Vector3f w = u.cross(v);
    shape.Add(std::atan2(w.dot(n_j), u.dot(n_j)), v.dot(n_j), u.dot(d) / f4, f4);
  }
  return Concatenate(shape.histogram(), view);
}

std::vector<std::string> VfhFeatureNames(const std::string& prefix) {
  std::vector<std::string> names;
  names.reserve(kVfhDims);
  for (const char* block : {"theta", "alpha", "phi", "dist"})
    for (int b = 0; b < kAngleBins; ++b) names.push_back(prefix + "." + block + ".b" + std::to_string(b));
  for (int b = 0; b < kViewBins; ++b) names.push_back(prefix + ".view.b" + std::to_string(b));
  return names;
}

}  // namespace agpush::features
