#pragma once
/// @file
/// The solid an object's mass, centre of mass and inertia come from, when a
/// scan offers two imperfect ones: a visual mesh that is closed (then the
/// divergence theorem is exact, mass_properties.h) or, failing that, the
/// union of convex collision pieces that overlap (V-HACD output does: summing
/// their hulls would count every overlap twice). The union is measured on a
/// voxel grid, each voxel counted once however many pieces hold its centre.

#include "agpush/sim/mass_properties.h"
#include "agpush/sim/mesh.h"

#include <string>
#include <vector>

namespace agpush::sim {

/// Whether `mesh` bounds a solid: after joining vertices at equal positions
/// (scans split them along texture seams), every directed edge appears once
/// and its reverse once, so each edge joins exactly two consistently wound
/// triangles. Degenerate triangles (two equal corners) are ignored.
bool IsClosedSurface(const TriangleMesh& mesh);

struct UnionOptions {
  /// Voxels along the union's longest side; the others get as many as keep
  /// the cells near cubic. 160 bounds the volume error of a smooth object to
  /// well under 1 % and the grid to 4 M cells.
  int cells_on_longest_side = 160;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// Mass properties of the union of convex `hulls` (closed, outward-wound, as
/// ComputeConvexHull gives) holding `mass` kg at uniform density: each voxel
/// whose centre lies in some hull is a cube of that density (its own inertia
/// included). Throws std::invalid_argument naming `what` when the union holds
/// no voxel (pieces thinner than a cell) or the mass is not > 0.
MassProperties UnionMassProperties(const std::vector<TriangleMesh>& hulls, double mass, const std::string& what,
                                   const UnionOptions& options = {});

}  // namespace agpush::sim
