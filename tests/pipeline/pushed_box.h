#pragma once
/// @file
/// A valid sample drawn by hand for the tests of sample pictures and 3-D
/// views: sample 3, a box pushed at its bottom along +y, labelled translate.

#include "agpush/pipeline/dataset/sample_picture.h"

#include <Eigen/Geometry>

#include <vector>

namespace agpush::test {

/// A cloud of `points` seen from a camera at X_WC.
features::ObjectCloud CloudOf(const std::vector<Eigen::Vector3f>& points,
                              const Eigen::Isometry3d& X_WC = Eigen::Isometry3d::Identity());

/// Two cloud points whose x-y bounding box has its middle at (0, 0.75), a
/// contact 2 cm in front of it and a push along +y; the object moves by
/// (0.05, 0.05) in 1 s without turning (two poses); no depth image, no
/// trajectory.
pipeline::SampleContent PushedBox();

}  // namespace agpush::test
