#pragma once
/// @file
/// One simulated push: an object settles on the table, a kinematic fingertip
/// pushes it along a straight line, the object settles again, and the motion
/// is labelled (labels.h). Everything is in the table frame W (README
/// "Frames"): z up, table at z = 0, +y away from the camera.
///
/// The push, for a settled object whose collision geometry spans the
/// axis-aligned box [x0, x1] × [y0, y1] × [0, h] in W:
///  - direction n = +y rotated about +z by `direction_jitter_deg`
///    (counter-clockwise positive);
///  - target on the visible (−y, camera-facing) face: x = centre of [x0, x1],
///    moved by ∓ side_offset · half-width for left / right (camera-left is
///    −x), plus `lateral_offset`; z = the category's height fraction of h
///    plus `vertical_offset`, never below fingertip radius + min_clearance;
///    y = y0;
///  - the fingertip (a sphere) starts where its surface is
///    `approach_distance` in front of y0 and moves along n at `speed` until it
///    is `distance_past_contact` past its first touch of the object (or,
///    without one, past the far side of the box: reason `no_contact`);
///  - then it withdraws and the object settles.
/// Pushing the right (+x) side turns the object counter-clockwise
/// (rotate_left); pushing high on a tall object topples it.
///
/// Instead of a category a push may follow an explicit line (PushSetup::line,
/// category kNone), as a planner chooses one: the fingertip centre moves along
/// the straight line through the given point p along the given horizontal
/// direction n. Let [s0, s1] be the settled object's collision hull
/// projected on n, measured from p. The fingertip starts at p + (s0 − r −
/// approach_distance) n, so its front is approach_distance short of the
/// object's nearest extent along n and it cannot touch the object at the
/// start, whatever the lateral offset. It then moves like a category push,
/// with `no_contact` after s1 + r. Like a category's target, p is lifted to
/// z = fingertip radius + min_clearance if it is lower, so that the fingertip
/// never ploughs the table. The category kRandom resolves its fractions on the
/// settled object into such a line (RandomPushLine).
///
/// SimulatePush builds a fresh PhysicsWorld per call and shares nothing
/// mutable, so it may run concurrently on one ObjectModel from many threads;
/// the same (model, setup, options) give bit-identical outcomes.

#include "agpush/features/trajectory.h"
#include "agpush/sim/labels.h"
#include "agpush/sim/object_model.h"
#include "agpush/sim/physics_world.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::sim {

/// Where on the object the push aims, as seen from the camera. The first five
/// are the paper's. kRandom is a line drawn per sample across the object
/// (PushSetup::random_*; training data for a planner). kNone is a push with no
/// category: a recorded one nobody categorised (import-real's optional
/// push_category), or one along an explicit PushSetup::line.
enum class PushCategory { kTop, kBottom, kLeft, kRight, kCentre, kRandom, kNone };

/// "top", "bottom", "left", "right", "centre", "random", "none".
std::string ToString(PushCategory category);
/// The inverse of ToString for the six simulated categories (never kNone,
/// which samples.csv writes as an empty field); throws std::invalid_argument
/// "unknown push category '<name>' (known: top, bottom, left, right, centre, random)".
PushCategory PushCategoryFromString(const std::string& name);
/// top, bottom, left, right, centre: the paper's five, in its order (neither
/// kRandom nor kNone is one).
const std::array<PushCategory, 5>& AllPushCategories();
/// The names of AllPushCategories(), in that order.
std::vector<std::string> PushCategoryNames();

/// An explicit push line in W (a planned push): the fingertip centre travels
/// along the straight line through point_W along direction_W (file comment).
struct ExplicitLine {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  ///< on the line, e.g. the intended contact p_c [m]; finite
  /// Horizontal unit vector: z == 0 and |n| within 1e-6 of 1 (not normalised
  /// here, so that a wrong vector is an error rather than a different push).
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitY();
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// A Polhemus-like tracker: what is recorded is the sensor, a fixed offset
/// from the fingertip centre, with white position jitter.
struct TrackerNoise {
  double position_stddev = 0;  ///< Gaussian jitter per axis and sample [m], >= 0
  Eigen::Vector3d sensor_offset_W = Eigen::Vector3d::Zero();  ///< sensor − fingertip centre, fixed [m]
  void Validate() const;       ///< throws std::invalid_argument naming the field
};

/// One push with concrete values; the generator samples them from its
/// scenario with its own random generator. Lengths in metres, angles in
/// degrees.
struct PushSetup {
  std::string pose = "upright";         ///< resting pose name of the object's catalogue entry
  Eigen::Vector2d start_xy{0.0, 0.7};   ///< centre of mass on the table before settling, inside the table
  double start_yaw_deg = 0;             ///< about +z, applied after the pose rotation
  PushCategory category = PushCategory::kCentre;  ///< kNone exactly when `line` is set
  double lateral_offset = 0;            ///< contact-target jitter along +x (camera right), sampled; categories only
  double vertical_offset = 0;           ///< contact-target jitter along +z, sampled; categories only
  double direction_jitter_deg = 0;      ///< push direction from +y about +z, |.| <= 45; not used with `line`
  /// kRandom: where the line crosses the settled object (RandomPushLine), in
  /// [0, 1]: across its width seen along the push (0 = its left edge as the
  /// pusher sees it), and of its height. Other categories ignore them.
  double random_lateral_fraction = 0.5;
  double random_height_fraction = 0.5;
  /// An explicit line instead of a category (category must be kNone);
  /// lateral_offset, vertical_offset and direction_jitter_deg must then be 0.
  std::optional<ExplicitLine> line;
  double speed = 0.15;                  ///< fingertip speed [m/s], > 0 (human pushes: 0.1–0.2)
  double distance_past_contact = 0.12;  ///< push length after first contact, > 0 (0.10–0.15)
  double approach_distance = 0.03;      ///< gap between fingertip and object at the start, >= 0
  std::optional<double> friction;       ///< object–table coefficient replacing the model's, >= 0
  TrackerNoise tracker;
  std::uint64_t noise_seed = 0;         ///< seeds the tracker jitter (any value; no value means "random")
  void Validate() const;                ///< throws std::invalid_argument naming the field
};

/// Heights of the five categories as fractions of the object's height h, and
/// the lateral offset of left/right as a fraction of its half-width.
struct PushTargets {
  double top_height = 0.85;
  double bottom_height = 0.15;
  double centre_height = 0.5;
  /// Left/right aim low enough that a tall object turns rather than tips.
  double side_height = 0.35;
  double side_offset = 0.7;        ///< in (0, 1)
  double min_clearance = 0.002;    ///< fingertip bottom above the table [m], >= 0
  void Validate() const;           ///< fractions in [0, 1]; throws std::invalid_argument naming the field
};

struct SimOptions {
  WorldSettings world;              ///< time step (default 1/240 s), gravity, solver
  double record_rate_hz = 60;       ///< fingertip and pose samples [Hz]; the step rate must be a multiple
  double fingertip_radius = 0.01;   ///< [m], > 0
  double fingertip_friction = 0.5;  ///< Bullet multiplies it by the object's friction
  PushTargets targets;
  /// Settled: over the last settle_steps steps no pose strayed from the
  /// current one by more than the speed thresholds times settle_steps ×
  /// time_step (single-step contact jitter does not count, a slow rock
  /// through a turning point does), and the object rests stably: its centre
  /// of mass lies over the support polygon (the hull vertices within
  /// support_tolerance of the lowest) by at least support_margin. An object
  /// that is still but not so supported (nearly balanced on an edge, or held
  /// on one by rolling friction) must stay within the same limits for
  /// unsupported_settle_steps.
  double settle_linear_speed = 0.005;  ///< [m/s], > 0
  double settle_angular_speed = 0.05;  ///< [rad/s], > 0
  int settle_steps = 24;               ///< >= 1 (0.1 s at 240 Hz)
  int unsupported_settle_steps = 240;  ///< >= settle_steps (1 s at 240 Hz)
  double support_tolerance = 0.002;    ///< [m], in (0, 0.01)
  double support_margin = 0.001;       ///< [m], >= 0
  double max_settle_time = 2.0;        ///< before the push; longer is `not_settled` [s]
  double max_post_push_time = 3.0;     ///< after the fingertip withdraws; longer is `not_settled` [s]
  double blow_up_speed = 5.0;          ///< faster is `blow_up` [m/s]
  double blow_up_angular_speed = 100;  ///< [rad/s]
  Eigen::Vector2d table_min_xy{-0.6, 0.2};  ///< the table top [m]: leaving it is `left_table`
  Eigen::Vector2d table_max_xy{0.6, 1.4};
  double fall_through_depth = 0.05;    ///< centre of mass below −this is `left_table` [m]
  LabelThresholds labels;
  void Validate() const;               ///< throws std::invalid_argument naming the field
};

struct PoseSample {
  double t = 0;                                             ///< [s], 0 at the start of the push
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();           ///< centre of mass in W [m]
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();
};

/// Starts "not run"; when status == kValid every field has its meaning.
struct PushOutcome {
  SampleStatus status = SampleStatus::kInvalid;
  /// kNone when valid; else kNoContact, kNoEffect, kLeftTable, kBlowUp or kNotSettled.
  InvalidReason reason = InvalidReason::kNotRun;
  Label label = Label::kUnknown;
  features::Trajectory fingertip;       ///< as tracked (offset + jitter), record rate, W, from the push start to its end
  features::Trajectory fingertip_true;  ///< the fingertip centre at the same instants
  std::vector<PoseSample> object_poses; ///< record rate, from the push start until settled again
  bool has_contact = false;
  Eigen::Vector3d contact_true_W = Eigen::Vector3d::Zero();  ///< Bullet's first contact point, on the object
  double contact_time = 0;              ///< [s] since the push start
  Eigen::Vector3d push_direction_W = Eigen::Vector3d::UnitY();
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();  ///< the aim point: on the visible face, or the line's (lifted) point
  Eigen::Isometry3d X_WO_settled = Eigen::Isometry3d::Identity();  ///< before the push: the renderer draws this
  std::vector<Eigen::Isometry3d> distractors_settled;  ///< the distractors at that instant (drawn too)
  std::vector<Eigen::Isometry3d> distractors_final;    ///< and when the object settled again (a valid push)
  Eigen::Isometry3d X_WO_final = Eigen::Isometry3d::Identity();    ///< after settling again
  Eigen::Vector3d displacement_W = Eigen::Vector3d::Zero();  ///< final − settled centre of mass [m]
  double forward_m = 0;       ///< displacement along the horizontal push direction [m]
  double yaw_change_deg = 0;  ///< accumulated, counter-clockwise positive
  double tilt_deg = 0;        ///< final tilt of the settled up axis
  double max_tilt_deg = 0;
  double roll_deg = 0;        ///< turn about horizontal axes, summed over the steps (labels.h Motion)
  double max_height_change_m = 0;  ///< largest |centre-of-mass height − its settled height| [m]
  double travel_m = 0;        ///< horizontal path length of the centre of mass [m]
  long steps = 0;             ///< Bullet steps simulated
};

/// Another object standing near the pushed one (clutter): placed like it, in
/// one of its resting poses at start_xy and yaw, with its catalogue friction.
/// It is physical (the pushed object can hit it and it settles with the
/// scene) but the fingertip never touches it, and the labels and stillness
/// checks read the pushed object alone.
struct Distractor {
  const ObjectModel* model = nullptr;  ///< not owned; must outlive the call
  std::string pose;
  Eigen::Vector2d start_xy = Eigen::Vector2d::Zero();
  double start_yaw_deg = 0;
};

/// Simulates one push (see the file comment). Bad options, setup or pose name
/// throw std::invalid_argument; expected per-sample failures are outcomes
/// with a reason (a line that misses the object is `no_contact`).
PushOutcome SimulatePush(const ObjectModel& model, const PushSetup& setup, const SimOptions& options,
                         const std::vector<Distractor>& distractors = {});

/// Where an object in `pose` starts, before settling: the pose's rotation,
/// then `yaw_deg` about +z, its centre of mass above xy and its lowest point
/// on the table.
Eigen::Isometry3d StartPoseOnTable(const PoseGeometry& pose, const Eigen::Vector2d& xy, double yaw_deg);

/// The same scene and push parameters (pose, start, speed, distances,
/// friction, tracker) pushed along `line` instead of setup's category or line:
/// category kNone, and the category-only offsets and jitter zeroed.
PushSetup WithExplicitLine(const PushSetup& setup, const ExplicitLine& line);

/// The scene before the push: the object placed at setup's pose and start
/// and settled, exactly as SimulatePush settles it (bit-identical
/// X_WO_settled, since the fingertip does not exist yet), without pushing.
struct SettledObject {
  InvalidReason reason = InvalidReason::kNotRun;  ///< kNone, or kBlowUp, kLeftTable, kNotSettled
  Eigen::Isometry3d X_WO_settled = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> distractors_settled;  ///< per distractor, at the same instant
};
/// Throws std::invalid_argument like SimulatePush; the push fields of setup
/// are validated but unused.
SettledObject SettleObject(const ObjectModel& model, const PushSetup& setup, const SimOptions& options,
                           const std::vector<Distractor>& distractors = {});

/// The line of a kRandom push on the object at X_WO (SimulatePush passes the
/// settled pose): direction n = +y turned by setup.direction_jitter_deg about
/// +z; across the collision hull's extent perpendicular to n, at
/// setup.random_lateral_fraction from its left end (looking along n) to its
/// right; at setup.random_height_fraction of the hull's top z (the table is
/// z = 0). point_W lies where the line enters the hull's extent along n: the
/// contact point when the near face there is perpendicular to n.
/// SimulatePush lifts it like any line's point (file comment).
ExplicitLine RandomPushLine(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const PushSetup& setup);

}  // namespace agpush::sim
