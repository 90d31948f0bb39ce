#include "agpush/sim/primitive_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace agpush::sim {
namespace {

// Signed volume by the divergence theorem: positive only when every triangle
// is counter-clockwise seen from outside.
double SignedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

// A closed, consistently wound mesh uses every directed edge exactly once and
// its reverse exactly once.
bool IsClosedAndConsistent(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

TEST(PrimitiveMeshes, BoxIsClosedOutwardAndCentred) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.24, 0.17, 0.03));
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_TRUE(box.Min().isApprox(Eigen::Vector3d(-0.12, -0.085, -0.015)));
  EXPECT_TRUE(box.Max().isApprox(Eigen::Vector3d(0.12, 0.085, 0.015)));
  EXPECT_NEAR(SignedVolume(box), 0.24 * 0.17 * 0.03, 1e-15);
  EXPECT_TRUE(IsClosedAndConsistent(box));
}

TEST(PrimitiveMeshes, CylinderIsClosedOutwardWithExactPolygonVolume) {
  const int n = 48;
  const TriangleMesh c = MakeCylinderMesh(0.035, 0.16, n);
  EXPECT_EQ(c.vertices.size(), 2u * n + 2);
  EXPECT_EQ(c.triangles.size(), 4u * n);
  // The cross-section is the regular n-gon inscribed in the circle.
  const double area = 0.5 * n * 0.035 * 0.035 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(SignedVolume(c), area * 0.16, 1e-15);
  EXPECT_TRUE(IsClosedAndConsistent(c));
  EXPECT_NEAR(c.Min().z(), -0.08, 1e-15);
  EXPECT_NEAR(c.Max().z(), 0.08, 1e-15);
  for (std::size_t i = 0; i + 2 < c.vertices.size(); ++i) EXPECT_NEAR(c.vertices[i].head<2>().norm(), 0.035, 1e-15);
}

TEST(PrimitiveMeshes, BadSizes) {
  EXPECT_THROW(MakeBoxMesh(Eigen::Vector3d(0.1, 0, 0.1)), std::invalid_argument);
  EXPECT_THROW(MakeCylinderMesh(-0.1, 0.1), std::invalid_argument);
  EXPECT_THROW(MakeCylinderMesh(0.1, 0.1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::sim
