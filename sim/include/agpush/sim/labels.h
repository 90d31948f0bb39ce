#pragma once
/// @file
/// Outcome labels of a push and the rules that derive them from the object's
/// motion (issue #3's label table).
///
/// Rules, checked in this order on the motion between the settled pose before
/// the push and the settled pose after it:
///  0. `roll`, only when the thresholds' classes hold it: the object turned
///     about horizontal axes by at least `roll_deg` net (the horizontal parts
///     of each step's rotation vector, summed as vectors, so that rocking to
///     and fro cancels), while its centre of mass stayed within
///     `roll_height_tolerance` of its start height at every step. A lying can
///     or a ball rolls so; a tipping box drops its centre of mass and a
///     rocking object gets nowhere.
///  1. `topple` when the object came to rest on another face: at rest the up
///     axis of its start pose is tilted by at least `rest_face_tilt_deg`. On a
///     plane an object at rest lies on a face, so a rest tilt of more than a
///     few degrees means it tipped or rolled onto another one. A curved object
///     that rocks far and falls back onto its face is not a topple, however
///     far it rocked: it is labelled by the rules below, like any push.
///  2. `rotate_left` / `rotate_right` when the yaw change (twist about +z,
///     accumulated over the recorded poses so that a spin past 180° keeps its
///     sign) is ≥ `rotate_yaw_deg` / ≤ −`rotate_yaw_deg`. Yaw increases
///     counter-clockwise seen from above.
///  3. `translate` when the object moved forward (its centre-of-mass
///     displacement along the horizontal push direction) ≥ `min_translation`.
///  4. Otherwise the sample is invalid with reason `no_effect`.
/// Before issue 15, rule 1 also counted any instant past `topple_tilt_deg`
/// (45°); scenario files that still set that key are refused, naming it.

#include "agpush/base/field_list.h"
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace agpush::sim {

/// kUnknown is the label of an invalid sample.
/// kRoll is optional (LabelThresholds::classes); kUnknown is the label of an
/// invalid sample.
enum class Label { kTopple, kTranslate, kRotateLeft, kRotateRight, kRoll, kUnknown };

/// "topple", "translate", "rotate_left", "rotate_right", "roll", "unknown".
std::string ToString(Label label);
/// The inverse of ToString; throws std::invalid_argument naming the value.
Label LabelFromString(const std::string& name);
/// The paper's class order, used by every CSV, confusion matrix and plot:
/// topple, translate, rotate_left, rotate_right.
const std::array<Label, 4>& PaperLabelOrder();
/// The names of PaperLabelOrder(), in that order.
std::vector<std::string> PaperLabelNames();
/// Every label a valid sample can have, in the order every CSV, matrix and
/// plot uses: the paper's four first, then any added since. A dataset's
/// classes are the ones of these its valid rows hold.
const std::vector<Label>& ClassLabels();
/// The position of `label` in ClassLabels(), or -1 for kUnknown.
int ClassLabelIndex(Label label);

enum class SampleStatus { kValid, kInvalid };

/// "valid", "invalid".
std::string ToString(SampleStatus status);
/// The inverse of ToString; throws std::invalid_argument naming the value.
SampleStatus SampleStatusFromString(const std::string& name);

/// Why a sample is invalid: its physics (push_simulation.h), its labels, its
/// segmentation (segmentation.h) or its rendering. Each word is samples.csv's
/// `reason`; a valid sample has kNone, written as an empty field.
enum class InvalidReason {
  kNone,                     ///< "" : the sample is valid
  kNotRun,                   ///< "not_run": the default of a result nobody computed
  kNoContact,                ///< "no_contact": the fingertip never touched the object
  kNoEffect,                 ///< "no_effect": touched, but no rule of the label table applies
  kLeftTable,                ///< "left_table": off the table or through it
  kBlowUp,                   ///< "blow_up": the physics diverged
  kNotSettled,               ///< "not_settled": not at rest before or after the push
  kNotRendered,              ///< "not_rendered": no settled scene to photograph
  kEmptyWorkspace,           ///< "empty_workspace": no point in the workspace box
  kNoTablePlane,             ///< "no_table_plane": RANSAC found no table
  kNoObjectInView,           ///< "no_object_in_view": no cluster above the table
  kCameraLooksStraightDown,  ///< "camera_looks_straight_down": the table frame has no forward axis
};

std::string ToString(InvalidReason reason);
/// The inverse of ToString; throws std::invalid_argument naming the value.
InvalidReason InvalidReasonFromString(const std::string& name);

/// Thresholds of the label rules (see the file comment). Angles in degrees,
/// lengths in metres.
struct LabelThresholds {
  double rest_face_tilt_deg = 20;  ///< tilt at rest that means another face, in (0, 180)
  double rotate_yaw_deg = 15;      ///< |yaw change| that means a rotation, in (0, 180)
  double min_translation = 0.02;   ///< forward motion that means a translation [m], > 0
  /// The labels a push may get: the paper's four (the default), or those
  /// and kRoll, in any order (each once).
  std::vector<Label> classes = {Label::kTopple, Label::kTranslate, Label::kRotateLeft, Label::kRotateRight};
  double roll_deg = 90;                 ///< summed turn about horizontal axes that means a roll, > 0
  double roll_height_tolerance = 0.005; ///< [m], > 0: how far the centre of mass may rise or sink
  bool rolls() const;                   ///< classes hold kRoll
  void Validate() const;                ///< throws std::invalid_argument naming the field
  /// The field list (base/field_list.h): the scenario's `labels:` keys.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(rest_face_tilt_deg));
    a->Visit(AGPUSH_NVP(rotate_yaw_deg));
    a->Visit(AGPUSH_NVP(min_translation));
    a->Visit(AGPUSH_NVP(classes));
    a->Visit(AGPUSH_NVP(roll_deg));
    a->Visit(AGPUSH_NVP(roll_height_tolerance));
  }
};

/// The continuous outcome of a push, also kept for regression.
struct Motion {
  Eigen::Vector3d displacement_W = Eigen::Vector3d::Zero();  ///< centre of mass, end − start [m]
  double forward_m = 0;       ///< displacement along the horizontal push direction [m]
  double yaw_change_deg = 0;  ///< accumulated twist about +z, counter-clockwise positive [deg]
  double tilt_deg = 0;        ///< tilt of the start pose's up axis at the end, [0, 180]
  double max_tilt_deg = 0;    ///< the largest tilt over the recorded poses, ≥ tilt_deg
  double roll_deg = 0;        ///< net turn about horizontal axes (rule 0) [deg], >= 0
  double max_height_change_m = 0;  ///< largest |centre-of-mass height − start height| over the recorded poses [m]
  double travel_m = 0;        ///< horizontal path length of the centre of mass [m]
};

/// Angle [deg] between the world up axis and where the rotation from q_start
/// to q_end (R_end R_start⁻¹) carries it: 0 when the object kept its up axis.
double TiltDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end);

/// Twist [deg] about +z of R_end R_start⁻¹ (swing–twist decomposition), in
/// (−180, 180]; counter-clockwise seen from above is positive. 0 when the
/// rotation is a half-turn about a horizontal axis (no twist is defined).
double YawChangeDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end);

/// The x and y components [deg] of the rotation vector (axis × angle, the
/// angle in [0, 180]) of R_end R_start⁻¹ in W: its turn about horizontal
/// axes. Summed over small steps, their length is rule 0's roll.
Eigen::Vector2d HorizontalTurnDeg(const Eigen::Quaterniond& q_WO_start, const Eigen::Quaterniond& q_WO_end);

/// The motion between two poses of the object frame O (origin at the centre
/// of mass) when no trajectory is known: yaw is not accumulated, max_tilt_deg
/// equals tilt_deg, roll_deg the length of HorizontalTurnDeg, max_height_change_m
/// their height difference and travel_m the horizontal distance. `push_direction_W`
/// needs a horizontal component.
Motion MeasureMotion(const Eigen::Isometry3d& X_WO_start, const Eigen::Isometry3d& X_WO_end,
                     const Eigen::Vector3d& push_direction_W);

struct LabelResult {
  SampleStatus status = SampleStatus::kInvalid;
  InvalidReason reason = InvalidReason::kNotRun;  ///< kNone when valid, else kNoEffect
  Label label = Label::kUnknown;                  ///< kUnknown when invalid
};

/// Applies the rules of the file comment. Throws std::invalid_argument when
/// the thresholds are invalid.
LabelResult LabelMotion(const Motion& motion, const LabelThresholds& thresholds);

}  // namespace agpush::sim
