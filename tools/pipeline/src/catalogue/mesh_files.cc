#include "agpush/pipeline/catalogue/mesh_files.h"

#include "agpush/base/numbers.h"

#include <meshoptimizer.h>

#include <stdexcept>

namespace agpush::pipeline {

std::string FormatObj(const std::vector<sim::TriangleMesh>& parts, const std::string& name) {
  std::string out;
  int base = 1;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    out += "o " + name + "_" + std::to_string(p) + "\n";
    for (const auto& v : parts[p].vertices) {
      out += "v " + base::FormatG9(v.x()) + " " + base::FormatG9(v.y()) + " " + base::FormatG9(v.z()) + "\n";
    }
    for (const auto& t : parts[p].triangles) {
      out += "f " + std::to_string(t[0] + base) + " " + std::to_string(t[1] + base) + " " + std::to_string(t[2] + base) + "\n";
    }
    base += static_cast<int>(parts[p].vertices.size());
  }
  return out;
}

sim::TriangleMesh SimplifyMesh(const sim::TriangleMesh& mesh, int max_triangles) {
  if (max_triangles < 4) throw std::invalid_argument("simplify: max_triangles must be >= 4, got " + std::to_string(max_triangles));
  const sim::TriangleMesh welded = sim::WeldVertices(mesh);
  if (static_cast<int>(welded.triangles.size()) <= max_triangles) return welded;
  std::vector<float> positions;
  positions.reserve(3 * welded.vertices.size());
  for (const auto& v : welded.vertices) {
    positions.insert(positions.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
  }
  std::vector<unsigned int> indices;
  indices.reserve(3 * welded.triangles.size());
  for (const auto& t : welded.triangles) {
    for (int c : t) indices.push_back(static_cast<unsigned int>(c));
  }
  std::vector<unsigned int> kept(indices.size());
  float error = 0;
  // Target error 1 (the whole mesh's extent): the triangle count alone stops it.
  const std::size_t n = meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(),
                                         welded.vertices.size(), 3 * sizeof(float),
                                         3 * static_cast<std::size_t>(max_triangles), 1.0f, 0, &error);
  kept.resize(n);
  // Keep only the vertices the simplified triangles use, in first-use order
  // (the original coordinates, not float copies).
  std::vector<int> remap(welded.vertices.size(), -1);
  sim::TriangleMesh out;
  for (std::size_t k = 0; k < kept.size(); k += 3) {
    std::array<int, 3> t{};
    for (int c = 0; c < 3; ++c) {
      int& r = remap[kept[k + static_cast<std::size_t>(c)]];
      if (r < 0) {
        r = static_cast<int>(out.vertices.size());
        out.vertices.push_back(welded.vertices[kept[k + static_cast<std::size_t>(c)]]);
      }
      t[static_cast<std::size_t>(c)] = r;
    }
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace agpush::pipeline
