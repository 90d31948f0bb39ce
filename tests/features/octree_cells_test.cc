#include "agpush/features/octree_cells.h"

#include <gtest/gtest.h>

namespace agpush::features {
namespace {

TEST(OctreeCells, CountsAndOffsets) {
  EXPECT_EQ(OctreeCellCount(1), 1);
  EXPECT_EQ(OctreeCellCount(2), 9);
  EXPECT_EQ(OctreeCellCount(3), 73);
  EXPECT_EQ(OctreeCellCount(4), 585);
  EXPECT_EQ(OctreeLevelOffset(3), 73);
  EXPECT_THROW(OctreeCellCount(0), std::invalid_argument);
  EXPECT_THROW(OctreeCellCount(kMaxOctreeLevels + 1), std::invalid_argument);
}

TEST(OctreeCells, IndicesByHand) {
  Eigen::Matrix3Xf p(3, 3);
  p.col(0) << 0.3f, 0.6f, 0.9f;  // ix, iy, iz at level 2 (n = 4): 1, 2, 3
  p.col(1) << 1.0f, 1.0f, 1.0f;  // the upper corner belongs to the last cell
  p.col(2) << 0.0f, 0.5f, 0.25f; // on cell edges: half-open, so the upper cell
  CellBox box;
  box.extent = Eigen::Vector3f::Ones();
  const Eigen::MatrixXi cells = AssignOctreeCells(p, box, 3);
  // Level 0: one cell. Level 1 (offset 1): c = ix + 2(iy + 2 iz).
  EXPECT_EQ(cells(0, 0), 0);
  EXPECT_EQ(cells(1, 0), 1 + (0 + 2 * (1 + 2 * 1)));
  EXPECT_EQ(cells(2, 0), 9 + (1 + 4 * (2 + 4 * 3)));
  EXPECT_EQ(cells(1, 1), 1 + 7);
  EXPECT_EQ(cells(2, 1), 9 + 63);
  EXPECT_EQ(cells(1, 2), 1 + (0 + 2 * (1 + 2 * 0)));
  EXPECT_EQ(cells(2, 2), 9 + (0 + 4 * (2 + 4 * 1)));
  EXPECT_EQ(OctreeCellName(9 + 57), "l2.c57");
  EXPECT_EQ(OctreeCellName(0), "l0.c0");
  EXPECT_EQ(OctreeCellName(8), "l1.c7");
}

TEST(OctreeCells, ZeroExtentAxisUsesCellZero) {
  Eigen::Matrix3Xf p(3, 2);
  p << 0.f, 1.f,   //
      0.f, 1.f,    //
      0.5f, 0.5f;  // a flat cloud
  const CellBox box = TightBox(p);
  EXPECT_EQ(box.extent.z(), 0.f);
  const Eigen::MatrixXi cells = AssignOctreeCells(p, box, 2);
  EXPECT_EQ(cells(1, 0), 1 + 0);
  EXPECT_EQ(cells(1, 1), 1 + 3);
}

TEST(OctreeCells, EnclosingCubeIsCentredOnTheBox) {
  Eigen::Matrix3Xf p(3, 2);
  p << 0.f, 0.4f,  //
      0.f, 0.2f,   //
      0.f, 0.1f;
  const CellBox cube = EnclosingCube(p);
  EXPECT_TRUE(cube.extent.isApprox(Eigen::Vector3f::Constant(0.4f)));
  EXPECT_TRUE(cube.min.isApprox(Eigen::Vector3f(0.f, -0.1f, -0.15f)));
}

}  // namespace
}  // namespace agpush::features
