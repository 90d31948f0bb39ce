#include "agpush/sim/mesh.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <set>

namespace agpush::sim {
namespace {

// A unit cube written by hand: 8 vertices, 12 triangles.
const char* kCubeObj =
    "o cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

TEST(Mesh, LoadsAnObjWithScale) {
  const std::string path = test::MakeScratchDir() + "/cube.obj";
  base::WriteFileAtomically(path, kCubeObj);
  MeshLoadOptions o;
  o.scale = 0.1;
  const TriangleMesh m = LoadMesh(path, o);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(m.Min().isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(m.Max().isApprox(Eigen::Vector3d::Constant(0.1)));
}

TEST(Mesh, ConvexPiecesAreSeparateParts) {
  const auto parts = LoadMeshParts(test::SharedDataPath("ycb/YcbMustardBottle/collision_vhacd.obj"));
  EXPECT_EQ(parts.size(), 4u);  // four "o ..._hull_N" objects
  // assimp splits vertices by texture coordinate; the distinct positions are
  // the file's 57 "v" lines.
  std::set<std::array<double, 3>> positions;
  for (const auto& p : parts)
    for (const auto& v : p.vertices) positions.insert({v.x(), v.y(), v.z()});
  EXPECT_EQ(positions.size(), 57u);
  const TriangleMesh visual = LoadMesh(test::SharedDataPath("ycb/YcbMustardBottle/textured_simple_reoriented.obj"));
  EXPECT_EQ(visual.triangles.size(), 15728u);
}

TEST(Mesh, MissingAndCorruptFilesNameTheFile) {
  EXPECT_THROW_MESSAGE(LoadMesh("/nonexistent/cup.obj"), std::runtime_error, "/nonexistent/cup.obj: no such mesh file");
  const std::string path = test::MakeScratchDir() + "/corrupt.stl";
  base::WriteFileAtomically(path, "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n");
  EXPECT_THROW_MESSAGE(LoadMesh(path), std::exception, ::testing::StartsWith(path + ": "));
}

TEST(WeldVertices, JoinsEqualPositionsAndDropsCollapsedTriangles) {
  TriangleMesh m;
  // Two triangles of a square split along their shared edge, as a texture
  // seam leaves them, and one collapsed triangle.
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {5, 5, 5}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 5, 1}};
  const TriangleMesh w = WeldVertices(m);
  ASSERT_EQ(w.vertices.size(), 4u);
  EXPECT_EQ(w.vertices[3], Eigen::Vector3d(0, 1, 0));
  ASSERT_EQ(w.triangles.size(), 2u);
  EXPECT_EQ(w.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(w.triangles[1], (std::array<int, 3>{2, 3, 0}));
}

}  // namespace
}  // namespace agpush::sim
