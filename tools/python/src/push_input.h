#pragma once
// The push a descriptor or a prediction is computed for, as the CLI takes it:
// a fingertip trajectory (with an optional explicit contact), or a planned
// push `(x, y, z, dx, dy)` (predict --push).

#include "arrays.h"

#include "agpush/features/descriptor_input.h"
#include "agpush/features/registry.h"
#include "agpush/pipeline/model/push_input.h"

#include <optional>

namespace agpush::python {

struct PushArguments {
  std::optional<features::Trajectory> trajectory;
  std::optional<Eigen::Vector3d> contact_W;
  std::optional<pipeline::PlannedPush> planned;
};

/// Reads the Python arguments (None = not given; needs the GIL). Throws
/// std::invalid_argument unless exactly one of trajectory and push is given,
/// or when contact comes without a trajectory.
PushArguments ReadPushArguments(const py::object& contact, const py::object& trajectory, const py::object& push);

/// The described input, as the CLI builds it (pipeline::PreparePushInput; no
/// Python objects: call it without the GIL).
features::DescriptorInput PrepareInput(const features::ObjectCloud& cloud, const PushArguments& push,
                                       const features::DescriptorOptions& options);

}  // namespace agpush::python
