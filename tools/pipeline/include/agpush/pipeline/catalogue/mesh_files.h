#pragma once
/// @file
/// Meshes written for a catalogue: Wavefront OBJ text (positions and faces
/// only: agpush renders depth, never textures) and simplification of a
/// scanned visual mesh by meshoptimizer, after joining the vertices a scan
/// splits along its texture seams, so that the simplified surface keeps the
/// scan's topology.

#include "agpush/sim/mesh.h"

#include <string>
#include <vector>

namespace agpush::pipeline {

/// OBJ text of the parts, one `o` group per part (`name`_0, `name`_1, ...),
/// coordinates with 9 significant digits.
std::string FormatObj(const std::vector<sim::TriangleMesh>& parts, const std::string& name);

/// At most `max_triangles` triangles (sim::WeldVertices's mesh when it has
/// no more), by meshoptimizer's edge-collapse simplifier with no error
/// bound but the triangle count.
sim::TriangleMesh SimplifyMesh(const sim::TriangleMesh& mesh, int max_triangles);

}  // namespace agpush::pipeline
