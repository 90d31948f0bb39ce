#pragma once
/// @file
/// The ways an object comes to rest on the table, found by physics: drop it
/// from uniformly random orientations, let it settle, and cluster where the
/// table normal ends up in the object's frame. Scans do not say which way is
/// up, and a hand-made pose list misses the ones a push produces.
///
/// Clustering is single-linkage within `cluster_deg`: a lying cylinder rests
/// at any roll about its axis, and its drops chain into one pose along that
/// circle, while two faces of a box (90° apart) or its opposite faces (180°)
/// stay separate. Each kept pose is placed directly on the table and must
/// stay put (tilt change under `stay_tilt_deg` over `stay_seconds`).
///
/// Canonical pose: the smallest rotation that turns the cluster's table
/// normal (its member closest to the mean) to +z, then a yaw that lays the
/// longer horizontal principal axis of the hull along x (between −90° and
/// 90°). Poses are named by frequency: rest1 the most frequent.

#include "agpush/sim/object_model.h"
#include "agpush/sim/physics_world.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::sim {

struct RestingPoseOptions {
  int drops = 200;              ///< random orientations, >= 1
  std::uint64_t seed = 1;       ///< drop k depends only on (seed, k)
  double drop_height = 0.03;    ///< lowest hull point above the table at release [m], >= 0
  double max_settle_time = 4;   ///< per drop; a drop not at rest by then is not counted [s]
  double cluster_deg = 5;       ///< single-linkage distance of table normals [deg], > 0
  double min_probability = 0.05;  ///< raw share of the drops a pose needs, in [0, 1]
  double stay_seconds = 1;      ///< placed directly, the pose must hold this long [s]
  double stay_tilt_deg = 2;     ///< and tilt less than this [deg]
  /// Rolling (and spinning) resistance during the drops, when the model's
  /// own is lower, so that a round object comes to rest [m] (Bullet's
  /// rolling friction). The placement check uses the model's own.
  double rolling_friction = 0.001;
  WorldSettings world;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

struct FoundPose {
  std::string name;                     ///< rest1, rest2, ... by frequency
  Eigen::Vector3d up_O = Eigen::Vector3d::UnitZ();  ///< the table normal in the object's frame
  Eigen::Quaterniond q_OP = Eigen::Quaterniond::Identity();  ///< catalogue frame into the pose (see the file comment)
  int drops = 0;                        ///< drops that settled in it
  double probability = 0;               ///< drops / options.drops, not renormalised
  double height = 0;                    ///< of the object standing in it [m]
};

struct RestingPoseSearch {
  std::vector<FoundPose> poses;  ///< kept, by frequency
  int settled = 0;               ///< drops that came to rest
  /// Clusters frequent enough that did not stay put when placed, and why.
  std::vector<std::string> dropped;
};

/// Drops `model` (any of its poses is ignored) and returns the poses found.
RestingPoseSearch FindRestingPoses(const ObjectModel& model, const RestingPoseOptions& options = {});

/// The largest tilt [deg] of the object's up direction over `seconds` when
/// set at rest straight onto the table in pose q_OP (the model's own rolling
/// friction): how far the pose rocks away.
double PlacedTiltDeg(const ObjectModel& model, const Eigen::Quaterniond& q_OP, double seconds,
                     const WorldSettings& world = {});

/// Roll, pitch, yaw [deg] of q (URDF's fixed axes, catalogue `rpy_deg`).
Eigen::Vector3d RpyDegFromQuaternion(const Eigen::Quaterniond& q);

}  // namespace agpush::sim
