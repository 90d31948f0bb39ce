#include "agpush/features/omsegi.h"

#include "agpush/features/octree_cells.h"

namespace agpush::features {

Eigen::MatrixXi OmsEgiCells(const DescriptorInput& input, int levels) {
  const std::size_t n = input.size();
  Eigen::Matrix3Xf p_W(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) p_W.col(static_cast<Eigen::Index>(i)) = (*input.cloud.points)[i].getVector3fMap();
  return AssignOctreeCells(p_W, EnclosingCube(p_W), levels);
}

Eigen::VectorXf ComputeOmsEgi(const DescriptorInput& input, int levels) {
  return ComputeOmsEgi(input, OmsEgiCells(input, levels), levels);
}

Eigen::VectorXf ComputeOmsEgi(const DescriptorInput& input, const Eigen::MatrixXi& cells, int levels) {
  const int n_cells = OctreeCellCount(levels);
  const std::size_t n = input.size();

  Eigen::MatrixXf hist = Eigen::MatrixXf::Zero(8, n_cells);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& nn = (*input.normals)[i];
    const int b = (nn.normal_x < 0 ? 1 : 0) + (nn.normal_y < 0 ? 2 : 0) + (nn.normal_z < 0 ? 4 : 0);
    for (int l = 0; l < levels; ++l) hist(b, cells(l, static_cast<Eigen::Index>(i))) += 1.f;
  }
  for (int c = 0; c < n_cells; ++c) {
    const float total = hist.col(c).sum();
    if (total > 0) hist.col(c) /= total;
  }
  return Eigen::Map<Eigen::VectorXf>(hist.data(), hist.size());
}

std::vector<std::string> OmsEgiFeatureNames(const std::string& prefix, int levels) {
  std::vector<std::string> names;
  const int n_cells = OctreeCellCount(levels);
  for (int c = 0; c < n_cells; ++c) {
    for (int b = 0; b < 8; ++b) {
      std::string signs = "n";
      for (int a = 0; a < 3; ++a) signs += (b >> a) & 1 ? '-' : '+';
      names.push_back(prefix + "." + OctreeCellName(c) + "." + signs);
    }
  }
  return names;
}

}  // namespace agpush::features
