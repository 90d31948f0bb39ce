#pragma once
// Private to agpush::sim: what SimulatePush checks at every step (blow-up,
// leaving the table), accumulates for the labels (yaw, tilt, travel) and
// decides about rest.

#include "agpush/sim/labels.h"
#include "agpush/sim/object_model.h"
#include "agpush/sim/physics_world.h"
#include "agpush/sim/push_simulation.h"

#include <Eigen/Geometry>

#include <cmath>
#include <deque>

namespace agpush::sim::detail {

/// Static equilibrium on the table: the centre of mass lies over the support
/// polygon (the hull vertices within support_tolerance of the lowest one) by
/// at least support_margin.
bool RestsStably(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const SimOptions& options);

// Tracks what every step must check and what the labels need.
class Monitor {
 public:
  Monitor(const SimOptions& options, const Eigen::Isometry3d& X_WO_reference)
      : options_(options), q_reference_(X_WO_reference.linear()), q_last_(q_reference_),
        p_reference_(X_WO_reference.translation()), p_last_(p_reference_) {}

  // kNone while all is well, else the invalid reason.
  InvalidReason Check(const PhysicsWorld& world) const {
    const Eigen::Vector3d v = world.ObjectLinearVelocity(), w = world.ObjectAngularVelocity();
    const Eigen::Vector3d p = world.ObjectPose().translation();
    if (!v.allFinite() || !w.allFinite() || !p.allFinite() || v.norm() > options_.blow_up_speed ||
        w.norm() > options_.blow_up_angular_speed)
      return InvalidReason::kBlowUp;
    if (p.x() < options_.table_min_xy.x() || p.x() > options_.table_max_xy.x() || p.y() < options_.table_min_xy.y() ||
        p.y() > options_.table_max_xy.y() || p.z() < -options_.fall_through_depth)
      return InvalidReason::kLeftTable;
    return InvalidReason::kNone;
  }

  // Accumulates yaw, tilt, roll, height change and travel relative to the
  // reference pose.
  void Track(const Eigen::Isometry3d& X_WO) {
    const Eigen::Quaterniond q(X_WO.linear());
    yaw_deg_ += YawChangeDeg(q_last_, q);
    roll_deg_W_ += HorizontalTurnDeg(q_last_, q);
    max_tilt_deg_ = std::max(max_tilt_deg_, TiltDeg(q_reference_, q));
    max_height_change_m_ = std::max(max_height_change_m_, std::abs(X_WO.translation().z() - p_reference_.z()));
    travel_m_ += (X_WO.translation() - p_last_).head<2>().norm();
    q_last_ = q;
    p_last_ = X_WO.translation();
  }

  // True once the object is still: every pose of the last settle_steps steps
  // lies within (speed threshold × settle_steps × time_step) of the current
  // one and it rests stably, or, when it does not rest on a support polygon
  // around its centre of mass (Bullet's rolling friction can hold a round
  // hull on an edge), every pose of the last unsupported_settle_steps does.
  // The largest deviation rather than instantaneous speed: Bullet's contacts
  // make a resting compound jitter in single steps, while a rocking object
  // slows to zero speed at each turning point and one nearly balanced on an
  // edge creeps for a while.
  bool Still(const ObjectModel& model, const Eigen::Isometry3d& X_WO) {
    const std::size_t n = static_cast<std::size_t>(options_.settle_steps);
    const std::size_t n_long = std::max(n, static_cast<std::size_t>(options_.unsupported_settle_steps));
    window_.push_back(X_WO);
    if (window_.size() > n_long + 1) window_.pop_front();
    if (window_.size() < n + 1) return false;
    const double duration = static_cast<double>(n) * options_.world.time_step;
    const double max_move = options_.settle_linear_speed * duration;
    const double max_turn = options_.settle_angular_speed * duration;
    auto near = [&](const Eigen::Isometry3d& X) {
      return (X_WO.translation() - X.translation()).norm() < max_move &&
             Eigen::AngleAxisd(X_WO.linear() * X.linear().transpose()).angle() < max_turn;
    };
    // The latest poses first; the long window only when the short one is not enough.
    auto it = window_.rbegin();
    for (std::size_t i = 0; i <= n; ++i, ++it)
      if (!near(*it)) return false;
    if (RestsStably(model, X_WO, options_)) return true;
    if (window_.size() < n_long + 1) return false;
    for (; it != window_.rend(); ++it)
      if (!near(*it)) return false;
    return true;
  }

  double yaw_deg() const { return yaw_deg_; }
  double max_tilt_deg() const { return max_tilt_deg_; }
  double roll_deg() const { return roll_deg_W_.norm(); }
  double max_height_change_m() const { return max_height_change_m_; }
  double travel_m() const { return travel_m_; }

 private:
  const SimOptions& options_;
  Eigen::Quaterniond q_reference_, q_last_;
  Eigen::Vector3d p_reference_, p_last_;
  double yaw_deg_ = 0, max_tilt_deg_ = 0, max_height_change_m_ = 0, travel_m_ = 0;
  Eigen::Vector2d roll_deg_W_ = Eigen::Vector2d::Zero();  // summed horizontal turn vectors
  std::deque<Eigen::Isometry3d> window_;
};

}  // namespace agpush::sim::detail
