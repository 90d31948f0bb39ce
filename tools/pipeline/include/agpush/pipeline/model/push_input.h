#pragma once
/// @file
/// The described input of one cloud and one push, as the front ends take the
/// push (`agpush describe` and `predict`, agpush.describe and
/// Model.predict): a recorded fingertip trajectory, with an optional explicit
/// contact, or a planned push (contact point and horizontal direction). One
/// place, so that the CLI and the Python module describe the same push alike
/// and as the dataset path does (describe_sample.h).

#include "agpush/features/descriptor_input.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/registry.h"
#include "agpush/features/trajectory.h"

#include <Eigen/Core>

#include <optional>

namespace agpush::pipeline {

/// A push with no trajectory (`predict --push x,y,z,dx,dy`). Table frame W.
struct PlannedPush {
  Eigen::Vector3d contact_W = Eigen::Vector3d::Zero();     ///< snapped to the nearest cloud point [m]
  Eigen::Vector2d direction_xy = Eigen::Vector2d::Zero();  ///< horizontal push direction, non-zero
};

/// A recorded push: the contact is estimated from the trajectory unless
/// `contact_W` is given (features::EstimatePushAction). With no contact this
/// is the input DescribeSample builds for a dataset sample. Throws
/// std::invalid_argument when the cloud or the push cannot be described.
features::DescriptorInput PreparePushInput(const features::ObjectCloud& cloud, const features::Trajectory& trajectory,
                                           const std::optional<Eigen::Vector3d>& contact_W,
                                           const features::DescriptorOptions& options);

/// A planned push (features::PlannedPushAction). Throws
/// std::invalid_argument when the contact is too far from the cloud or the
/// direction is zero or not finite.
features::DescriptorInput PreparePushInput(const features::ObjectCloud& cloud, const PlannedPush& push,
                                           const features::DescriptorOptions& options);

}  // namespace agpush::pipeline
