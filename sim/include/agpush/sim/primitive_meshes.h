#pragma once
/// @file
/// Closed triangle meshes of boxes and cylinders built in code, for the paper's
/// box-like and cylindrical objects, tests and benchmarks. Each is centred on
/// the origin of its mesh frame with its height along z; triangles are
/// counter-clockwise seen from outside. Units: metres.

#include "agpush/sim/mesh.h"

#include <Eigen/Core>

namespace agpush::sim {

/// A box of size (x, y, z): 8 vertices, 12 triangles. Throws
/// std::invalid_argument unless every side is > 0.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size);

/// A cylinder of the given radius and height around the z axis, its side
/// approximated by `segments` >= 3 flat facets whose vertices lie on the true
/// circle: 2 * segments + 2 vertices, 4 * segments triangles. Throws
/// std::invalid_argument for a non-positive size or segments < 3.
TriangleMesh MakeCylinderMesh(double radius, double height, int segments = 48);

}  // namespace agpush::sim
