#include "agpush/sim/solid.h"

#include "agpush/sim/primitive_meshes.h"
#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh Shifted(TriangleMesh mesh, const Eigen::Vector3d& by) {
  for (auto& v : mesh.vertices) v += by;
  return mesh;
}

// The box's 12 triangles each with vertices of their own, as a scan's
// texture seams leave them: closed once joined by position.
TriangleMesh Unshared(const TriangleMesh& mesh) {
  TriangleMesh out;
  for (const auto& t : mesh.triangles) {
    const int base = static_cast<int>(out.vertices.size());
    for (int c = 0; c < 3; ++c) out.vertices.push_back(mesh.vertices[t[c]]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

TEST(IsClosedSurface, ABoxIsClosedAndLosesItWithATriangle) {
  const TriangleMesh box = MakeBoxMesh({0.1, 0.2, 0.3});
  EXPECT_TRUE(IsClosedSurface(box));
  EXPECT_TRUE(IsClosedSurface(Unshared(box)));
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_FALSE(IsClosedSurface(open));
  // Two boxes touching along a face share its edges four times.
  TriangleMesh two = box;
  const TriangleMesh other = Shifted(box, {0.1, 0, 0});
  for (const auto& v : other.vertices) two.vertices.push_back(v);
  for (const auto& t : other.triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  EXPECT_FALSE(IsClosedSurface(two));
  // A flipped triangle winds one edge the same way as its neighbour.
  TriangleMesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(IsClosedSurface(flipped));
}

TEST(UnionMassProperties, ABoxIsMeasuredExactly) {
  const Eigen::Vector3d size(0.1, 0.2, 0.3);
  const TriangleMesh box = Shifted(MakeBoxMesh(size), {0.5, -0.2, 0.1});
  const MassProperties exact = ComputeMassProperties({box}, 2.0, "box");
  const MassProperties voxels = UnionMassProperties({box}, 2.0, "box");
  EXPECT_NEAR(voxels.volume, 0.006, 1e-12);
  EXPECT_NEAR((voxels.center_of_mass - exact.center_of_mass).norm(), 0, 1e-12);
  // By hand: I_xx = m (b² + c²) / 12.
  // By hand: I_xx = m (b² + c²) / 12; the sums of 2 M voxels round in the
  // 13th digit.
  EXPECT_NEAR(voxels.inertia(0, 0), 2.0 * (0.04 + 0.09) / 12, 1e-13);
  EXPECT_NEAR(voxels.inertia(1, 1), 2.0 * (0.01 + 0.09) / 12, 1e-13);
  EXPECT_NEAR(voxels.inertia(2, 2), 2.0 * (0.01 + 0.04) / 12, 1e-13);
  EXPECT_NEAR((voxels.inertia - exact.inertia).norm(), 0, 1e-13);
}

TEST(UnionMassProperties, OverlappingPiecesCountTheOverlapOnce) {
  // [0, 0.2] and [0.1, 0.3] along x: the union is one 0.3 x 0.1 x 0.1 box,
  // while the hulls' sum would count the middle 0.1 twice (0.004 m³).
  const TriangleMesh a = Shifted(MakeBoxMesh({0.2, 0.1, 0.1}), {0.1, 0.05, 0.05});
  const TriangleMesh b = Shifted(MakeBoxMesh({0.2, 0.1, 0.1}), {0.2, 0.05, 0.05});
  EXPECT_NEAR(ComputeMassProperties({a, b}, 1.0, "sum").volume, 0.004, 1e-12);
  const MassProperties u = UnionMassProperties({a, b}, 1.0, "union");
  EXPECT_NEAR(u.volume, 0.003, 1e-12);
  EXPECT_NEAR(u.center_of_mass.x(), 0.15, 1e-12);
  EXPECT_NEAR(u.center_of_mass.y(), 0.05, 1e-12);
  EXPECT_NEAR(u.inertia(2, 2), (0.09 + 0.01) / 12, 1e-12);
}

TEST(UnionMassProperties, ACylinderIsWithinAPercent) {
  // 64 segments: the polygon's area is within 0.2 % of the circle's.
  const double r = 0.04, h = 0.12;
  const TriangleMesh cylinder = MakeCylinderMesh(r, h, 64);
  const MassProperties u = UnionMassProperties({cylinder}, 0.3, "cylinder");
  EXPECT_NEAR(u.volume / (kPi * r * r * h), 1, 0.01);
  EXPECT_NEAR(u.inertia(2, 2) / (0.3 * r * r / 2), 1, 0.01);
  EXPECT_NEAR(u.inertia(0, 0) / (0.3 * (3 * r * r + h * h) / 12), 1, 0.01);
}

TEST(UnionMassProperties, BadInputNamesTheSource) {
  EXPECT_THROW_MESSAGE(UnionMassProperties({}, 1.0, "thing.obj"), std::invalid_argument, "thing.obj: no collision piece");
  EXPECT_THROW_MESSAGE(UnionMassProperties({MakeBoxMesh({0.1, 0.1, 0.1})}, 0, "thing.obj"), std::invalid_argument,
                       "thing.obj: mass must be > 0, got 0");
  UnionOptions coarse;
  coarse.cells_on_longest_side = 2;
  EXPECT_THROW_MESSAGE(UnionMassProperties({MakeBoxMesh({0.1, 0.1, 0.1})}, 1, "t", coarse), std::invalid_argument,
                       "union options: cells_on_longest_side must be in [4, 1000], got 2");
}

}  // namespace
}  // namespace agpush::sim
