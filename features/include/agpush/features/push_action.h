#pragma once
/// @file
/// The push action shared by every action-grounded descriptor: the contact
/// point p_c, the push vector n_c and the action frame A built from them.
///
/// Contact rule (identical for simulated and real data): without an explicit
/// contact, the contact sample is the first trajectory sample whose distance to
/// the cloud is below `contact_distance`, and p_c is the cloud point nearest to
/// it. With an explicit contact, p_c is that point (it must lie within
/// `max_explicit_contact_offset` of the cloud) and the contact sample is the
/// trajectory sample nearest to it.
///
/// Push vector n_c: the principal direction (least-squares line through the
/// samples) of the trajectory from the contact sample on, signed so that it
/// points along the net motion.
///
/// Action frame A: origin p_c; +y = n_c projected on the table, normalised;
/// +z = table up; +x = y × z (to the right of the object seen along the push).

#include "agpush/base/field_list.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"

#include <pcl/search/search.h>

#include <optional>

namespace agpush::features {

struct PushActionOptions {
  double contact_distance = 0.015;            ///< fingertip radius + margin [m], > 0
  double max_explicit_contact_offset = 0.02;  ///< an explicit contact farther from the cloud is an error [m]
  double min_motion_after_contact = 0.005;    ///< net fingertip motion after contact [m]
  double min_horizontal = 0.5;                ///< minimum ‖n_c,xy‖; 0.5 = at most 60° from horizontal
  /// The field list (base/field_list.h).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(contact_distance));
    a->Visit(AGPUSH_NVP(max_explicit_contact_offset));
    a->Visit(AGPUSH_NVP(min_motion_after_contact));
    a->Visit(AGPUSH_NVP(min_horizontal));
  }
  void Validate() const;                      ///< throws std::invalid_argument naming the field
};

struct PushAction {
  Eigen::Vector3d p_Wc = Eigen::Vector3d::Zero();  ///< contact point in W [m]
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitY();  ///< unit push vector in W
  std::size_t contact_sample = 0;                  ///< index into the trajectory
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();  ///< action frame in W
};

/// Estimates the push action. `tree` must index `cloud.points`. Throws
/// std::invalid_argument when the trajectory never comes within
/// contact_distance of the cloud, the explicit contact is too far from the
/// cloud, fewer than 2 samples or too little motion follow the contact, or the
/// push is too vertical.
PushAction EstimatePushAction(const ObjectCloud& cloud, const pcl::search::Search<pcl::PointXYZ>& tree,
                              const Trajectory& trajectory, const std::optional<Eigen::Vector3d>& contact_W,
                              const PushActionOptions& options);

/// A planned push, with no trajectory: the contact is `contact_W` snapped to
/// the nearest cloud point, the push vector the horizontal unit
/// (direction_xy, 0). Throws std::invalid_argument when the point is farther
/// than max_explicit_contact_offset from the cloud (naming the distance) or
/// the direction is zero or not finite. contact_sample is 0.
PushAction PlannedPushAction(const ObjectCloud& cloud, const pcl::search::Search<pcl::PointXYZ>& tree,
                             const Eigen::Vector3d& contact_W, const Eigen::Vector2d& direction_xy,
                             const PushActionOptions& options);

/// The action frame for a contact point and push vector (see the file comment).
/// Throws std::invalid_argument when n_W has no horizontal component.
Eigen::Isometry3d MakeActionFrame(const Eigen::Vector3d& p_Wc, const Eigen::Vector3d& n_W);

}  // namespace agpush::features
