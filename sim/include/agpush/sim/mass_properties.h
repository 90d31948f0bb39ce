#pragma once
/// @file
/// Convex hulls and the mass properties of closed triangle meshes at uniform
/// density, used to give every simulated object the centre of mass and
/// inertia of its collision geometry (not of a bounding box, and not the
/// placeholder inertia of a URDF).

#include "agpush/sim/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace agpush::sim {

/// Volume, centre of mass and inertia of a solid of uniform density.
struct MassProperties {
  double volume = 0;                                          ///< [m³]
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();   ///< in the mesh frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();          ///< about the centre of mass, mesh axes [kg m²]
};

/// Mass properties of the union of closed, outward-wound (counter-clockwise
/// seen from outside), non-overlapping meshes holding `mass` kg at uniform
/// density, by summing signed tetrahedra from the origin (divergence theorem).
/// Throws std::invalid_argument when the total volume is not positive or the
/// mass is not > 0; `what` names the source in the message.
MassProperties ComputeMassProperties(const std::vector<TriangleMesh>& solids, double mass, const std::string& what);

/// The convex hull of `points` as an outward-wound closed mesh (polygonal
/// faces fanned into triangles), computed by Bullet's btConvexHullComputer.
/// Coplanar or collinear input yields a flat hull of zero volume.
/// Throws std::invalid_argument when `points` is empty.
TriangleMesh ComputeConvexHull(const std::vector<Eigen::Vector3d>& points);

/// The hull shrunk inwards by up to `shrink` [m] along every face normal
/// (clamped to a quarter of the hull's inner radius), and the amount actually
/// used. Bullet's convex shapes add a collision margin around their vertices;
/// giving it the shrunk vertices with that margin keeps the simulated surface
/// on the true hull instead of inflating it.
struct ShrunkHull {
  std::vector<Eigen::Vector3d> vertices;
  double shrink = 0;  ///< [m], in [0, requested]
};
ShrunkHull ShrinkConvexHull(const std::vector<Eigen::Vector3d>& points, double shrink);

}  // namespace agpush::sim
