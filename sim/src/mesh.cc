#include "agpush/sim/mesh.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <tuple>

namespace agpush::sim {
namespace {

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
             std::vector<TriangleMesh>* parts) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    TriangleMesh part;
    part.vertices.reserve(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      part.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      part.triangles.push_back({static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                                static_cast<int>(face.mIndices[2])});
    }
    if (!part.triangles.empty()) parts->push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) Collect(scene, *node.mChildren[c], transform, scale, parts);
}

}  // namespace

Eigen::Vector3d TriangleMesh::Min() const {
  Eigen::Vector3d m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMin(v);
  return m;
}

Eigen::Vector3d TriangleMesh::Max() const {
  Eigen::Vector3d m = vertices.front();
  for (const auto& v : vertices) m = m.cwiseMax(v);
  return m;
}

std::vector<TriangleMesh> LoadMeshParts(const std::string& path, const MeshLoadOptions& options) {
  if (!(options.scale > 0)) throw std::invalid_argument(path + ": mesh scale must be > 0, got " + std::to_string(options.scale));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such mesh file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  std::vector<TriangleMesh> parts;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), options.scale, &parts);
  if (parts.empty()) throw std::invalid_argument(path + ": the mesh has no triangles");
  return parts;
}

TriangleMesh MergeMeshes(const std::vector<TriangleMesh>& parts) {
  TriangleMesh all;
  for (const auto& p : parts) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return all;
}

TriangleMesh LoadMesh(const std::string& path, const MeshLoadOptions& options) {
  return MergeMeshes(LoadMeshParts(path, options));
}

TriangleMesh WeldVertices(const TriangleMesh& mesh) {
  // Position groups first, then output vertices in the order kept triangles
  // first use them.
  std::map<std::tuple<double, double, double>, int> groups;
  std::vector<int> group(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    group[i] = groups.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(groups.size())).first->second;
  }
  std::vector<int> output(groups.size(), -1);
  TriangleMesh out;
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> g{group[t[0]], group[t[1]], group[t[2]]};
    if (g[0] == g[1] || g[1] == g[2] || g[2] == g[0]) continue;
    std::array<int, 3> w{};
    for (std::size_t c = 0; c < 3; ++c) {
      int& o = output[static_cast<std::size_t>(g[c])];
      if (o < 0) {
        o = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[static_cast<std::size_t>(t[c])]);
      }
      w[c] = o;
    }
    out.triangles.push_back(w);
  }
  return out;
}

}  // namespace agpush::sim
