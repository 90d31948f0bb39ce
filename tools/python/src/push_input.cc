#include "push_input.h"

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
    a.planned = pipeline::PlannedPush{p.head<3>(), p.tail<2>()};
  }
  return a;
}

features::DescriptorInput PrepareInput(const features::ObjectCloud& cloud, const PushArguments& push,
                                       const features::DescriptorOptions& options) {
  if (push.trajectory) return pipeline::PreparePushInput(cloud, *push.trajectory, push.contact_W, options);
  return pipeline::PreparePushInput(cloud, *push.planned, options);
}

}  // namespace agpush::python
