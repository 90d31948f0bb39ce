#pragma once
/// @file
/// Clutter: where distractor objects stand around the pushed one. Footprints
/// are the axis-aligned boxes, in the table's x–y plane, of each object's
/// collision hull at its start pose (resting pose, start yaw).
///
/// A distractor stands left of (−x), right of (+x) or behind (+y, away from
/// the camera) the pushed object, `gap` from its footprint, or from the
/// footprint of the last distractor already on that side. Beside the object
/// its footprint's front edge (smallest y) lines up with the object's;
/// behind it, it is centred on the object's x. So a distractor's front is
/// never nearer the camera (at y = 0, looking along +y) than the object's
/// front: none stands in the fingertip's approach from the camera side nor
/// between the camera and the object's centre.

#include "agpush/sim/object_model.h"
#include "agpush/sim/push_simulation.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::sim {

enum class DistractorSide { kLeft = 0, kRight = 1, kBehind = 2 };

/// "left", "right", "behind".
std::string ToString(DistractorSide side);

/// One distractor as a scenario draws it (pipeline's SampleSetupFor).
struct DistractorDraw {
  std::string object, pose;
  DistractorSide side = DistractorSide::kLeft;
  double gap = 0.05;    ///< between footprints [m], > 0
  double yaw_deg = 0;   ///< its start yaw
};

/// Min and max corners of the footprint of `model` in `pose` at start_xy and
/// start yaw (push_simulation.h's start pose), before it settles.
struct Footprint {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();
};
Footprint StartFootprint(const ObjectModel& model, const std::string& pose, const Eigen::Vector2d& start_xy,
                         double start_yaw_deg);

/// The distractors placed around the pushed object (the file comment), in the
/// order drawn; models[i] is draws[i]'s model. Throws std::invalid_argument
/// for mismatched sizes, a null model, an unknown pose or a gap <= 0.
std::vector<Distractor> PlaceDistractors(const ObjectModel& object, const PushSetup& setup,
                                         const std::vector<DistractorDraw>& draws,
                                         const std::vector<const ObjectModel*>& models);

}  // namespace agpush::sim
