#pragma once
/// @file
/// The paper's six "Action Features" (Sec. IV-B): the contact point and the
/// unit push vector, both in the table frame W.

#include "agpush/features/descriptor_input.h"

#include <string>
#include <vector>

namespace agpush::features {

constexpr int kActionDims = 6;

/// contact_x, contact_y, contact_z, push_x, push_y, push_z.
Eigen::VectorXf ComputeActionFeatures(const DescriptorInput& input);

/// "action.contact_x", ..., "action.push_z".
std::vector<std::string> ActionFeatureNames();

}  // namespace agpush::features
