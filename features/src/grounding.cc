#include "agpush/features/grounding.h"

namespace agpush::features {

Eigen::Vector3f GroundingOrigin_A(const DescriptorInput& input, Grounding grounding) {
  if (grounding == Grounding::kAction) return Eigen::Vector3f::Zero();
  return (input.p_A.cast<double>().rowwise().mean()).cast<float>();
}

}  // namespace agpush::features
