#pragma once
/// @file
/// The octree subdivision shared by AGOSF and OMS-EGI (same rule, same order).
///
/// A box is split into n = 2^l cells per axis at level l (levels 0..D-1, so D
/// counts levels and level 0 is the whole box). Cells are half-open intervals
/// [lo, hi) along each axis, except that the last cell also holds the box's
/// upper face so that the extreme points are counted. An axis of zero extent
/// puts every point in cell 0. Within a level the cell index is
/// c = ix + n·(iy + n·iz) (x fastest); levels are concatenated, level 0 first.

#include <Eigen/Core>

#include <string>

namespace agpush::features {

struct CellBox {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();
  Eigen::Vector3f extent = Eigen::Vector3f::Zero();  ///< >= 0 per axis
};

/// Largest supported octree depth D (levels); D = 8 already means 2.4 M cells.
constexpr int kMaxOctreeLevels = 8;

/// The tight axis-aligned bounding box of the columns of `points` (non-empty).
CellBox TightBox(const Eigen::Matrix3Xf& points);

/// The cube with the tight box's centre and side equal to its longest edge.
CellBox EnclosingCube(const Eigen::Matrix3Xf& points);

/// Σ_{l=0}^{levels-1} 8^l: cells in an octree of `levels` levels.
int OctreeCellCount(int levels);

/// Index of a level's first cell in the concatenated order.
int OctreeLevelOffset(int level);

/// For every point, its global cell index at each level: a levels × N matrix.
Eigen::MatrixXi AssignOctreeCells(const Eigen::Matrix3Xf& points, const CellBox& box, int levels);

/// "l<level>.c<cell>" for a global cell index, e.g. "l2.c17".
std::string OctreeCellName(int global_cell);

}  // namespace agpush::features
