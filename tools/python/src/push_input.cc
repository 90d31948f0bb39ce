#include "push_input.h"

#include "agpush/features/push_action.h"

#include <stdexcept>

namespace agpush::python {

PushArguments ReadPushArguments(const py::object& contact, const py::object& trajectory, const py::object& push) {
  if (trajectory.is_none() == push.is_none()) {
    throw std::invalid_argument("give exactly one of trajectory (an (M, 4) array t, x, y, z) and push (x, y, z, dx, dy)");
  }
  if (!contact.is_none() && trajectory.is_none()) {
    throw std::invalid_argument("contact goes with a trajectory; a planned push gives its contact itself");
  }
  PushArguments a;
  if (!trajectory.is_none()) a.trajectory = TrajectoryFromArray(trajectory.cast<DoubleArray>(), "trajectory");
  if (!contact.is_none()) a.contact_W = VectorFrom(contact.cast<DoubleArray>(), 3, "contact (x, y, z)");
  if (!push.is_none()) {
    const Eigen::VectorXd p = VectorFrom(push.cast<DoubleArray>(), 5, "push (x, y, z, dx, dy)");
    a.planned_contact_W = p.head<3>();
    a.planned_direction_xy = p.tail<2>();
  }
  return a;
}

features::DescriptorInput PrepareInput(const features::ObjectCloud& cloud, const PushArguments& push,
                                       const features::DescriptorOptions& options) {
  if (push.trajectory) {
    return features::PrepareDescriptorInput(cloud, *push.trajectory, push.contact_W, options.normals, options.push);
  }
  features::DescriptorInput input = features::PrepareCloudInput(cloud, options.normals);
  features::SetPush(features::PlannedPushAction(cloud, *input.tree, *push.planned_contact_W, push.planned_direction_xy,
                                                options.push),
                    &input);
  return input;
}

}  // namespace agpush::python
