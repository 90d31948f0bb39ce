#include "agpush/features/action_features.h"

namespace agpush::features {

Eigen::VectorXf ComputeActionFeatures(const DescriptorInput& input) {
  Eigen::VectorXf out(kActionDims);
  out << input.push.p_Wc.cast<float>(), input.push.n_W.cast<float>();
  return out;
}

std::vector<std::string> ActionFeatureNames() {
  return {"action.contact_x", "action.contact_y", "action.contact_z",
          "action.push_x",    "action.push_y",    "action.push_z"};
}

}  // namespace agpush::features
