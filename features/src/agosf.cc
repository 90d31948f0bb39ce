#include "agpush/features/agosf.h"

#include "agpush/features/octree_cells.h"

namespace agpush::features {

Eigen::MatrixXi AgosfCells(const DescriptorInput& input, int levels) {
  // The box is translation-equivariant, so both groundings share the cells.
  return AssignOctreeCells(input.p_A, TightBox(input.p_A), levels);
}

Eigen::VectorXf ComputeAgosf(const DescriptorInput& input, int levels, Grounding grounding, const AgosfOptions& options) {
  return ComputeAgosf(input, AgosfCells(input, levels), levels, GroundingOrigin_A(input, grounding), options);
}

Eigen::VectorXf ComputeAgosf(const DescriptorInput& input, const Eigen::MatrixXi& cells, int levels,
                             const Eigen::Vector3f& origin, const AgosfOptions& options) {
  const int n_cells = OctreeCellCount(levels);

  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(kAgosfValuesPerCell, n_cells);
  for (Eigen::Index j = 0; j < input.p_A.cols(); ++j) {
    const Eigen::Vector3d n = input.n_A.col(j).cast<double>();
    const Eigen::Vector3d p = (input.p_A.col(j) - origin).cast<double>();
    const double k = input.curvature[j];
    for (int l = 0; l < levels; ++l) {
      auto s = sums.col(cells(l, j));
      s.segment<3>(0) += n;
      s.segment<3>(3) += p;
      s[6] += 1.0;
      s[7] += k;
    }
  }

  Eigen::VectorXf out = Eigen::VectorXf::Zero(static_cast<Eigen::Index>(n_cells) * kAgosfValuesPerCell);
  const double total = static_cast<double>(input.p_A.cols());
  for (int c = 0; c < n_cells; ++c) {
    const auto s = sums.col(c);
    const double count = s[6];
    if (count == 0) continue;
    auto o = out.segment<kAgosfValuesPerCell>(static_cast<Eigen::Index>(c) * kAgosfValuesPerCell);
    const Eigen::Vector3d mean_normal = s.segment<3>(0);
    const double norm = mean_normal.norm();
    if (norm > 0) o.segment<3>(0) = (mean_normal / norm).cast<float>();
    o.segment<3>(3) = (s.segment<3>(3) / count).cast<float>();
    o[6] = static_cast<float>(options.count_as_fraction ? count / total : count);
    o[7] = static_cast<float>(s[7] / count);
  }
  return out;
}

std::vector<std::string> AgosfFeatureNames(const std::string& prefix, int levels) {
  static const char* kValues[kAgosfValuesPerCell] = {"normal_x",   "normal_y",   "normal_z", "centroid_x",
                                                     "centroid_y", "centroid_z", "count",    "curvature"};
  std::vector<std::string> names;
  const int n_cells = OctreeCellCount(levels);
  names.reserve(static_cast<std::size_t>(n_cells) * kAgosfValuesPerCell);
  for (int c = 0; c < n_cells; ++c) {
    const std::string cell = prefix + "." + OctreeCellName(c) + ".";
    for (const char* v : kValues) names.push_back(cell + v);
  }
  return names;
}

}  // namespace agpush::features
