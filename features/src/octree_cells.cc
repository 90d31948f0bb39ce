#include "agpush/features/octree_cells.h"
#include "agpush/base/check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agpush::features {

CellBox TightBox(const Eigen::Matrix3Xf& points) {
  AGPUSH_DEMAND(points.cols() > 0);
  CellBox box;
  box.min = points.rowwise().minCoeff();
  box.extent = points.rowwise().maxCoeff() - box.min;
  return box;
}

CellBox EnclosingCube(const Eigen::Matrix3Xf& points) {
  const CellBox tight = TightBox(points);
  const float side = tight.extent.maxCoeff();
  const Eigen::Vector3f centre = tight.min + 0.5f * tight.extent;
  CellBox cube;
  cube.min = centre - Eigen::Vector3f::Constant(0.5f * side);
  cube.extent = Eigen::Vector3f::Constant(side);
  return cube;
}

int OctreeCellCount(int levels) {
  if (levels < 1 || levels > kMaxOctreeLevels) {
    throw std::invalid_argument("octree: levels must be in [1, " + std::to_string(kMaxOctreeLevels) + "], got " +
                                std::to_string(levels));
  }
  return OctreeLevelOffset(levels);
}

int OctreeLevelOffset(int level) {
  int offset = 0;
  for (int l = 0; l < level; ++l) offset += 1 << (3 * l);
  return offset;
}

Eigen::MatrixXi AssignOctreeCells(const Eigen::Matrix3Xf& points, const CellBox& box, int levels) {
  OctreeCellCount(levels);  // validates levels
  const int deepest = levels - 1;
  const int n_deep = 1 << deepest;
  int offsets[kMaxOctreeLevels];
  for (int l = 0; l < levels; ++l) offsets[l] = OctreeLevelOffset(l);
  Eigen::MatrixXi cells(levels, points.cols());
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    int coord[3];
    for (int a = 0; a < 3; ++a) {
      int i = 0;
      if (box.extent[a] > 0) {
        // Scaling by a power of two is exact, so floor(u·2^l) equals the
        // deepest index shifted right: every level agrees on cell edges.
        const float u = (points(a, j) - box.min[a]) / box.extent[a];
        i = static_cast<int>(std::floor(u * static_cast<float>(n_deep)));
        i = std::clamp(i, 0, n_deep - 1);
      }
      coord[a] = i;
    }
    for (int l = 0; l < levels; ++l) {
      const int shift = deepest - l;
      const int n = 1 << l;
      const int c = (coord[0] >> shift) + n * ((coord[1] >> shift) + n * (coord[2] >> shift));
      cells(l, j) = offsets[l] + c;
    }
  }
  return cells;
}

std::string OctreeCellName(int global_cell) {
  int level = 0;
  while (OctreeLevelOffset(level + 1) <= global_cell) ++level;
  return "l" + std::to_string(level) + ".c" + std::to_string(global_cell - OctreeLevelOffset(level));
}

}  // namespace agpush::features
