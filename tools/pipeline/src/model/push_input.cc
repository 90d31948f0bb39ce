#include "agpush/pipeline/model/push_input.h"

#include "agpush/features/push_action.h"

namespace agpush::pipeline {

features::DescriptorInput PreparePushInput(const features::ObjectCloud& cloud, const features::Trajectory& trajectory,
                                           const std::optional<Eigen::Vector3d>& contact_W,
                                           const features::DescriptorOptions& options) {
  return features::PrepareDescriptorInput(cloud, trajectory, contact_W, options.normals, options.push);
}

features::DescriptorInput PreparePushInput(const features::ObjectCloud& cloud, const PlannedPush& push,
                                           const features::DescriptorOptions& options) {
  // The action is snapped on the input's own kd-tree, so the cloud part
  // comes first.
  features::DescriptorInput input = features::PrepareCloudInput(cloud, options.normals);
  features::SetPush(features::PlannedPushAction(cloud, *input.tree, push.contact_W, push.direction_xy, options.push),
                    &input);
  return input;
}

}  // namespace agpush::pipeline
