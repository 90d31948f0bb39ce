#pragma once
/// @file
/// Scenario files (`scenarios/*.yaml`): everything that determines a dataset,
/// loaded strictly (an unknown key or a bad value is an error naming the file,
/// the line and the key). Sample i of a scenario depends only on (scenario,
/// seed, i): see SampleSetupFor.
///
/// ```yaml
/// name: paper                      # [A-Za-z0-9_-]+
/// seed: 1                          # master seed (uint64); `agpush generate --seed` overrides it
/// catalogue: ../assets/objects.yaml  # relative to this file; default: agpush's own assets/objects.yaml
/// # Either an explicit arrangement, sample after sample in this order ...
/// samples:
///   - {object: cookie_pack, pose: flat, pushes: {centre: 6, left: 6, right: 6}}
///   - {object: marshmallow_box, pose: upright, pushes: {top: 12}, start: {yaw_deg: [-5, 5]}}
/// # ... or a random mixture (weights need not sum to 1):
/// mixture:
///   count: 10000
///   objects:
///     - {object: book, weight: 1, poses: {flat: 1}}
///   categories: {top: 1, bottom: 1, left: 1, right: 1, centre: 1}   # and random (kRandomHeightRange)
/// start:                           # uniform ranges [lo, hi] (a single number is fixed)
///   x: [-0.05, 0.05]               # centre of mass on the table [m]
///   y: [0.72, 0.8]
///   yaw_deg: [-15, 15]
/// push:
///   speed: [0.12, 0.18]            # fingertip [m/s]
///   distance_past_contact: [0.10, 0.14]  # [m]
///   approach_distance: 0.03        # [m]
///   direction_jitter_deg: 2        # uniform in ±this
///   lateral_jitter: 0.004          # contact-target jitter [m], uniform in ±this
///   vertical_jitter: 0.004
///   tracker_jitter: 0.0            # Polhemus-like position noise σ [m]
///   tracker_offset: [0, 0, 0]      # sensor − fingertip centre [m]
/// physics: {time_step: 0.004166666666666667}
/// labels: {rest_face_tilt_deg: 20, rotate_yaw_deg: 15, min_translation: 0.02}
///   # optional: classes: [topple, translate, rotate_left, rotate_right, roll], roll_deg: 90,
///   # roll_height_tolerance: 0.005 (sim/labels.h); topple_tilt_deg is retired (kRetiredToppleTilt)
/// randomisation:                   # uniform multipliers of the catalogue values
///   friction: [1, 1]
///   mass: [1, 1]
///   scale: [1, 1]                  # size
/// camera:
///   height: 0.6                    # above the table, on its z axis [m]
///   look_at_distance: 0.75         # the point on the table it looks at, along +y [m]
///   intrinsics: {width: 640, height: 480, fx: 570.3, fy: 570.3, cx: 319.5, cy: 239.5, near: 0.5, far: 4.0}
/// noise: {model: kinect-v1, scale: 1.0}   # none | gaussian | kinect-v1
/// distractors: {count: [0, 3], objects: [book, coffee_cup], gap: [0.02, 0.10]}  # clutter; none by default
/// ```
/// `start`, `push`, `randomisation` and `distractors` may also appear inside
/// a `samples` entry or a mixture object, overriding the top-level values key
/// by key. Distractors at their default (none) are left out of the resolved
/// YAML, so scenarios without them keep their ScenarioHash.

#include "agpush/base/field_list.h"
#include "agpush/sim/camera.h"
#include "agpush/sim/catalogue.h"
#include "agpush/sim/clutter.h"
#include "agpush/sim/depth_noise.h"
#include "agpush/sim/push_simulation.h"
#include "agpush/sim/segmentation.h"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// A uniform range; lo == hi is a fixed value.
struct Range {
  double lo = 0, hi = 0;
};

// Each struct below names its fields once (base/field_list.h): the scenario
// reader, the resolved YAML and the sweep read that list, and its Validate()
// holds every check of its values.

struct StartRanges {
  Range x{-0.05, 0.05}, y{0.72, 0.80}, yaw_deg{-15, 15};
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(x));
    a->Visit(AGPUSH_NVP(y));
    a->Visit(AGPUSH_NVP(yaw_deg));
  }
};

struct PushRanges {
  Range speed{0.12, 0.18};
  Range distance_past_contact{0.10, 0.14};
  double approach_distance = 0.03;
  double direction_jitter_deg = 2;
  double lateral_jitter = 0.004;
  double vertical_jitter = 0.004;
  double tracker_jitter = 0.0;
  Eigen::Vector3d tracker_offset = Eigen::Vector3d::Zero();
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(speed));
    a->Visit(AGPUSH_NVP(distance_past_contact));
    a->Visit(AGPUSH_NVP(approach_distance));
    a->Visit(AGPUSH_NVP(direction_jitter_deg));
    a->Visit(AGPUSH_NVP(lateral_jitter));
    a->Visit(AGPUSH_NVP(vertical_jitter));
    a->Visit(AGPUSH_NVP(tracker_jitter));
    a->Visit(AGPUSH_NVP(tracker_offset));
  }
  /// Speeds and distances > 0, jitters >= 0, direction jitter <= 45°.
  void Validate() const;
};

struct Randomisation {
  Range friction{1, 1}, mass{1, 1}, scale{1, 1};
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(friction));
    a->Visit(AGPUSH_NVP(mass));
    a->Visit(AGPUSH_NVP(scale));
  }
  void Validate() const;  ///< every multiplier > 0
};

/// Clutter: other catalogue objects standing near the pushed one
/// (sim::PlaceDistractors), each in its first resting pose with a yaw
/// uniform in ±180°, left of, right of or behind the object (one of the
/// three uniformly), `gap` between their footprints.
struct DistractorRanges {
  int count_lo = 0, count_hi = 0;     ///< how many: uniform in [lo, hi], 0..8
  std::vector<std::string> objects;   ///< drawn uniformly; required when count_hi > 0
  Range gap{0.02, 0.10};              ///< [m], lo > 0
};

/// What one sample group or mixture object may override.
struct SampleRanges {
  StartRanges start;
  PushRanges push;
  Randomisation randomisation;
  DistractorRanges distractors;
};

struct SampleGroup {
  std::string object, pose;
  std::vector<std::pair<sim::PushCategory, int>> pushes;  ///< in the paper's category order, then random
  SampleRanges ranges;
};

struct MixtureObject {
  std::string object;
  double weight = 1;
  std::vector<std::pair<std::string, double>> poses;  ///< pose name, weight
  SampleRanges ranges;
};

struct Mixture {
  std::int64_t count = 0;
  std::vector<MixtureObject> objects;
  std::vector<std::pair<sim::PushCategory, double>> categories;
};

/// Where the camera stands (sim::DefaultCameraPose) and its intrinsics.
struct CameraSettings {
  double height = 0.6;             ///< above the table [m]
  double look_at_distance = 0.75;  ///< the table point on the optical axis, ahead of the camera's foot [m]
  sim::CameraIntrinsics intrinsics;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(height));
    a->Visit(AGPUSH_NVP(look_at_distance));
    a->Visit(AGPUSH_NVP(intrinsics));
  }
  void Validate() const;  ///< height and look_at_distance > 0 (intrinsics check themselves)
};

struct Scenario {
  std::string source;     ///< the file it came from ("" when built in code)
  std::string name;
  std::uint64_t seed = 1;
  std::string catalogue;  ///< absolute path
  std::vector<SampleGroup> samples;  ///< explicit arrangement, or empty with a mixture
  std::optional<Mixture> mixture;
  SampleRanges defaults;
  double time_step = 1.0 / 240.0;
  sim::LabelThresholds labels;
  CameraSettings camera;
  sim::NoiseOptions noise;  ///< every field settable under `noise:` (`scale` is noise_scale)

  /// Samples in the scenario: the sum of the pushes, or the mixture's count.
  std::int64_t count() const;
};

/// What every sample of a scenario shares: the physics and label settings,
/// the camera (intrinsics and pose in W) and its noise, and the segmentation.
struct SceneSettings {
  sim::SimOptions sim;
  sim::CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  sim::NoiseOptions noise;
  sim::SegmentationOptions segmentation;
};
/// Validated; throws std::invalid_argument naming the bad field.
SceneSettings SceneSettingsFor(const Scenario& scenario);

/// The error for a scenario or sweep that still sets labels.topple_tilt_deg.
inline constexpr const char* kRetiredToppleTilt =
    "labels: topple_tilt_deg was retired: topple now means the object rests on another face (tilted at least "
    "rest_face_tilt_deg at rest), so a curved object that rocks past 45 degrees and falls back is no topple; "
    "remove the key";

/// Loads and validates a scenario file; every object and pose must exist in
/// its catalogue. Throws std::runtime_error when the file cannot be read and
/// std::invalid_argument naming file, line and key for anything malformed.
Scenario LoadScenario(const std::string& path);

/// The same from text; `source` names it in errors and relative paths are
/// resolved against `base_dir`.
Scenario ParseScenario(const std::string& text, const std::string& source, const std::string& base_dir);

/// The scenario with every default filled in, as YAML (for dataset.yaml), and
/// a hash of that text identifying the dataset it generates.
std::string ResolvedScenarioYaml(const Scenario& scenario);
std::string ScenarioHash(const Scenario& scenario);

/// The `random` category's line, drawn per sample (sim::RandomPushLine):
/// lateral fraction uniform in [0, 1] across the object's width seen along
/// the push, height fraction uniform in this range, direction uniform within
/// ±kRandomDirectionDeg of +y. The scenario's direction, lateral and vertical
/// jitter do not apply to it.
inline constexpr Range kRandomHeightRange{0.1, 0.9};
inline constexpr double kRandomDirectionDeg = 45;

/// Everything sample `index` needs, drawn from the scenario with a generator
/// seeded by SampleSeed(scenario.seed, index) alone.
struct SampleSetup {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  std::string object, pose;
  sim::PushSetup push;
  double scale = 1, mass = 0, friction = 0;
  /// A procedural object's drawn dimensions (box x y z, or cylinder radius
  /// height NaN) [m], from its own stream (kProceduralStream); none otherwise.
  std::optional<Eigen::Vector3d> dims;
  std::uint64_t depth_noise_seed = 0;
  /// Drawn from their own stream (kDistractorStream), so that a scenario
  /// without them draws everything else as before.
  std::vector<sim::DistractorDraw> distractors;
};

/// Whether the scenario samples a procedural object (then samples.csv has
/// the dimension columns).
bool UsesProceduralObjects(const Scenario& scenario, const sim::Catalogue& catalogue);

/// Throws std::invalid_argument when index is outside [0, count()) for an
/// explicit arrangement (a mixture has no upper bound).
SampleSetup SampleSetupFor(const Scenario& scenario, const sim::Catalogue& catalogue, std::int64_t index);

}  // namespace agpush::pipeline
