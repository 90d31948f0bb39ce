#pragma once
/// @file
/// Action-grounded versus non-grounded variants (paper Sec. IV-B).
///
/// Both express the cloud in the action frame's orientation. The grounded
/// variant keeps the action frame's origin, the contact point p_c; the
/// non-grounded ("Non-") variant translates the cloud so that its centroid is
/// the origin before extraction.

#include "agpush/features/descriptor_input.h"

namespace agpush::features {

enum class Grounding { kAction, kCentroid };

/// The origin, in A coordinates, that points are measured from: zero for
/// kAction, the cloud centroid in A for kCentroid.
Eigen::Vector3f GroundingOrigin_A(const DescriptorInput& input, Grounding grounding);

}  // namespace agpush::features
