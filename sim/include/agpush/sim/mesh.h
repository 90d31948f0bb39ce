#pragma once
/// @file
/// Triangle meshes loaded from files (OBJ, STL, PLY, glTF, ... through
/// assimp), shared by the physics (collision shapes, mass properties) and the
/// depth renderer. Coordinates are metres in the mesh's own frame.

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace agpush::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< indices into vertices, counter-clockwise seen from outside

  Eigen::Vector3d Min() const;  ///< bounding-box corners; the mesh must not be empty
  Eigen::Vector3d Max() const;
};

struct MeshLoadOptions {
  double scale = 1.0;  ///< applied to every coordinate, > 0
};

/// Every part of a mesh file, one TriangleMesh per assimp mesh (an OBJ object
/// or group, a glTF primitive), node transforms applied. Convex-piece
/// collision files (such as YCB's collision_vhacd.obj) give one part per piece.
/// Throws std::runtime_error naming the file when it is missing or unreadable,
/// and std::invalid_argument naming it when it holds no triangle.
std::vector<TriangleMesh> LoadMeshParts(const std::string& path, const MeshLoadOptions& options = {});

/// All parts of a mesh file merged into one mesh.
TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options = {});

/// Merges parts into one mesh (vertices concatenated, indices offset).
TriangleMesh MergeMeshes(const std::vector<TriangleMesh>& parts);

/// The mesh with vertices at equal positions joined (scans split them along
/// texture seams), unused ones dropped and triangles that collapse (two
/// equal corners) removed; vertices in first-use order.
TriangleMesh WeldVertices(const TriangleMesh& mesh);

}  // namespace agpush::sim
