#include "agpush/sim/primitive_meshes.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace agpush::sim {

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  if (!(size.allFinite() && size.minCoeff() > 0)) {
    throw std::invalid_argument("box mesh: every side must be > 0, got " + std::to_string(size.x()) + " x " +
                                std::to_string(size.y()) + " x " + std::to_string(size.z()));
  }
  const Eigen::Vector3d h = 0.5 * size;
  TriangleMesh m;
  // Vertex i has x = +h.x when bit 0 is set, y = +h.y for bit 1, z = +h.z for bit 2.
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // z-
                 {4, 5, 7}, {4, 7, 6},   // z+
                 {0, 1, 5}, {0, 5, 4},   // y-
                 {2, 6, 7}, {2, 7, 3},   // y+
                 {0, 4, 6}, {0, 6, 2},   // x-
                 {1, 3, 7}, {1, 7, 5}};  // x+
  return m;
}

TriangleMesh MakeCylinderMesh(double radius, double height, int segments) {
  if (!(std::isfinite(radius) && radius > 0 && std::isfinite(height) && height > 0)) {
    throw std::invalid_argument("cylinder mesh: radius and height must be > 0, got " + std::to_string(radius) + " and " +
                                std::to_string(height));
  }
  if (segments < 3) throw std::invalid_argument("cylinder mesh: segments must be >= 3, got " + std::to_string(segments));
  TriangleMesh m;
  const double h = 0.5 * height;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);  // 2i: bottom rim
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);   // 2i + 1: top rim
  }
  const int bottom = 2 * segments, top = bottom + 1;
  m.vertices.emplace_back(0, 0, -h);
  m.vertices.emplace_back(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({top, t0, t1});
  }
  return m;
}

}  // namespace agpush::sim
