#pragma once
/// @file
/// OMS-EGI, the Oriented Multi-Scale Extended Gaussian Image of Mar et al.
/// (their code: robotology/tool-incorporation, toolFeatExt), as the paper used
/// it on partial segmented clouds.
///
/// The octree (see octree_cells.h: same subdivision rule and cell order as
/// AGOSF) divides a cube around the cloud's table-frame bounding box: same
/// centre, side = the longest edge. Every cell at every level holds an 8-bin
/// histogram of its points' table-frame normal octants, normalised to sum to 1
/// over the cell; an empty cell is zeros. The octant of a normal n is
/// b = [n_x < 0] + 2·[n_y < 0] + 4·[n_z < 0], named by the signs of x, y, z:
/// b = 0 is "+++", b = 1 "-++", ..., b = 7 "---".
/// Dimensions: 8·Σ_{l<D} 8^l (omsegi-2 = 72, omsegi-3 = 584).

#include "agpush/features/descriptor_input.h"

#include <string>
#include <vector>

namespace agpush::features {

Eigen::VectorXf ComputeOmsEgi(const DescriptorInput& input, int levels);

/// The same from shared cells (OmsEgiCells with at least `levels` rows).
Eigen::VectorXf ComputeOmsEgi(const DescriptorInput& input, const Eigen::MatrixXi& cells, int levels);

/// The cells ComputeOmsEgi uses: the cube enclosing the cloud in the table frame.
Eigen::MatrixXi OmsEgiCells(const DescriptorInput& input, int levels);

/// Names "<prefix>.l<level>.c<cell>.n<signs>", e.g. "omsegi-3.l1.c5.n+-+".
std::vector<std::string> OmsEgiFeatureNames(const std::string& prefix, int levels);

}  // namespace agpush::features
