#include "agpush/features/agsf.h"

namespace agpush::features {
namespace {
constexpr int kParts = 7;
constexpr int kValuesPerPart = 5;
}  // namespace

Eigen::VectorXf ComputeAgsf(const DescriptorInput& input, Grounding grounding) {
  return ComputeAgsf(input, GroundingOrigin_A(input, Grounding::kCentroid), GroundingOrigin_A(input, grounding));
}

Eigen::VectorXf ComputeAgsf(const DescriptorInput& input, const Eigen::Vector3f& c_A, const Eigen::Vector3f& origin) {
  Eigen::Matrix<double, kValuesPerPart, kParts> sums = Eigen::Matrix<double, kValuesPerPart, kParts>::Zero();
  for (Eigen::Index j = 0; j < input.p_A.cols(); ++j) {
    const Eigen::Vector3f p = input.p_A.col(j);
    const Eigen::Vector3d q = (p - origin).cast<double>();
    const double k = input.curvature[j];
    auto add = [&](int part) {
      sums.col(part).head<3>() += q;
      sums(3, part) += k;
      sums(4, part) += 1.0;
    };
    add(0);
    for (int a = 0; a < 3; ++a) add(1 + 2 * a + (p[a] < c_A[a] ? 0 : 1));
  }
  Eigen::VectorXf out = Eigen::VectorXf::Zero(kAgsfDims);
  const double total = static_cast<double>(input.p_A.cols());
  for (int part = 0; part < kParts; ++part) {
    const double count = sums(4, part);
    if (count == 0) continue;
    auto o = out.segment<kValuesPerPart>(part * kValuesPerPart);
    o.head<3>() = (sums.col(part).head<3>() / count).cast<float>();
    o[3] = static_cast<float>(sums(3, part) / count);
    o[4] = static_cast<float>(count / total);
  }
  return out;
}

std::vector<std::string> AgsfFeatureNames(const std::string& prefix) {
  static const char* kPartNames[kParts] = {"all", "x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  static const char* kValues[kValuesPerPart] = {"centroid_x", "centroid_y", "centroid_z", "curvature", "fraction"};
  std::vector<std::string> names;
  for (const char* part : kPartNames)
    for (const char* v : kValues) names.push_back(prefix + "." + part + "." + v);
  return names;
}

}  // namespace agpush::features
