#include "agpush/features/push_action.h"

#include "agpush/base/numbers.h"

#include <Eigen/Eigenvalues>

#include <limits>
#include <stdexcept>

namespace agpush::features {
namespace {

std::string Vec(const Eigen::Vector3d& v) {
  return "(" + base::FormatG9(v.x()) + ", " + base::FormatG9(v.y()) + ", " + base::FormatG9(v.z()) + ")";
}

// Distance from q to the nearest cloud point, and that point's index.
std::pair<double, int> Nearest(const pcl::search::Search<pcl::PointXYZ>& tree, const Eigen::Vector3d& q) {
  pcl::PointXYZ p(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  if (tree.nearestKSearch(p, 1, idx, d2) != 1) throw std::invalid_argument("nearest-point search found no point");
  return {std::sqrt(static_cast<double>(d2[0])), idx[0]};
}

}  // namespace

void PushActionOptions::Validate() const {
  if (!(contact_distance > 0)) throw std::invalid_argument("push options: contact_distance must be > 0, got " + base::FormatG9(contact_distance));
  if (!(max_explicit_contact_offset > 0))
    throw std::invalid_argument("push options: max_explicit_contact_offset must be > 0, got " + base::FormatG9(max_explicit_contact_offset));
  if (!(min_motion_after_contact >= 0))
    throw std::invalid_argument("push options: min_motion_after_contact must be >= 0, got " + base::FormatG9(min_motion_after_contact));
  if (!(min_horizontal >= 0 && min_horizontal <= 1))
    throw std::invalid_argument("push options: min_horizontal must be in [0, 1], got " + base::FormatG9(min_horizontal));
}

Eigen::Isometry3d MakeActionFrame(const Eigen::Vector3d& p_Wc, const Eigen::Vector3d& n_W) {
  const Eigen::Vector3d horizontal(n_W.x(), n_W.y(), 0.0);
  if (horizontal.norm() < 1e-9) throw std::invalid_argument("action frame: the push vector " + Vec(n_W) + " is vertical");
  Eigen::Isometry3d X_WA = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d y = horizontal.normalized();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  X_WA.linear().col(0) = y.cross(z);
  X_WA.linear().col(1) = y;
  X_WA.linear().col(2) = z;
  X_WA.translation() = p_Wc;
  return X_WA;
}

PushAction PlannedPushAction(const ObjectCloud& cloud, const pcl::search::Search<pcl::PointXYZ>& tree,
                             const Eigen::Vector3d& contact_W, const Eigen::Vector2d& direction_xy,
                             const PushActionOptions& options) {
  options.Validate();
  if (!direction_xy.allFinite() || direction_xy.norm() < 1e-9) {
    throw std::invalid_argument("push: the planned direction (" + base::FormatG9(direction_xy.x()) + ", " +
                                base::FormatG9(direction_xy.y()) + ") is not a horizontal direction");
  }
  const auto [offset, index] = Nearest(tree, contact_W);
  if (offset > options.max_explicit_contact_offset) {
    throw std::invalid_argument("push: the planned contact " + Vec(contact_W) + " is " + base::FormatG9(offset) +
                                " m from the cloud, more than max_explicit_contact_offset = " +
                                base::FormatG9(options.max_explicit_contact_offset) + " m");
  }
  PushAction push;
  push.p_Wc = (*cloud.points)[static_cast<std::size_t>(index)].getVector3fMap().cast<double>();
  push.n_W = Eigen::Vector3d(direction_xy.x(), direction_xy.y(), 0).normalized();
  push.contact_sample = 0;
  push.X_WA = MakeActionFrame(push.p_Wc, push.n_W);
  return push;
}

namespace {

// An explicit contact must lie on the cloud, within max_explicit_contact_offset.
void CheckOnCloud(const pcl::search::Search<pcl::PointXYZ>& tree, const Eigen::Vector3d& contact_W,
                  const PushActionOptions& options) {
  const auto [offset, index] = Nearest(tree, contact_W);
  (void)index;
  if (offset > options.max_explicit_contact_offset) {
    throw std::invalid_argument("push: the given contact " + Vec(contact_W) + " is " + base::FormatG9(offset) +
                                " m from the cloud, more than max_explicit_contact_offset = " +
                                base::FormatG9(options.max_explicit_contact_offset) + " m");
  }
}

// The trajectory sample nearest to p_W (the first of equals).
std::size_t NearestSample(const Trajectory& trajectory, const Eigen::Vector3d& p_W) {
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double d = (trajectory[i].p_WF - p_W).norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  return nearest;
}

// No explicit contact: the first sample within contact_distance of the
// cloud, and the cloud point nearest to it (p_Wc and contact_sample only).
PushAction FirstContact(const ObjectCloud& cloud, const pcl::search::Search<pcl::PointXYZ>& tree,
                        const Trajectory& trajectory, const PushActionOptions& options) {
  PushAction push;
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const auto [d, index] = Nearest(tree, trajectory[i].p_WF);
    closest = std::min(closest, d);
    if (d < options.contact_distance) {
      push.contact_sample = i;
      push.p_Wc = (*cloud.points)[index].getVector3fMap().cast<double>();
      return push;
    }
  }
  throw std::invalid_argument("push: the trajectory never reaches the cloud (closest approach " + base::FormatG9(closest) +
                              " m, contact_distance " + base::FormatG9(options.contact_distance) + " m)");
}

// The principal direction of the samples from `first` on, signed along the
// net motion `net`.
Eigen::Vector3d PrincipalDirection(const Trajectory& trajectory, std::size_t first, const Eigen::Vector3d& net) {
  const std::size_t count = trajectory.size() - first;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < trajectory.size(); ++i) mean += trajectory[i].p_WF;
  mean /= static_cast<double>(count);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = first; i < trajectory.size(); ++i) {
    const Eigen::Vector3d d = trajectory[i].p_WF - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(2).normalized();  // largest eigenvalue last
  if (n.dot(net) < 0) n = -n;
  return n;
}

// The push vector from the contact sample on, after checking that enough
// motion follows the contact and that the push is horizontal enough.
Eigen::Vector3d PushVector(const Trajectory& trajectory, std::size_t first, const PushActionOptions& options) {
  const std::size_t count = trajectory.size() - first;
  if (count < 2) {
    throw std::invalid_argument("push: fewer than 2 trajectory samples from the contact on (sample " +
                                std::to_string(first) + " of " + std::to_string(trajectory.size()) + ")");
  }
  const Eigen::Vector3d net = trajectory.back().p_WF - trajectory[first].p_WF;
  if (net.norm() < options.min_motion_after_contact) {
    throw std::invalid_argument("push: the fingertip moves only " + base::FormatG9(net.norm()) +
                                " m after contact, less than min_motion_after_contact = " +
                                base::FormatG9(options.min_motion_after_contact) + " m (push too short)");
  }
  const Eigen::Vector3d n = PrincipalDirection(trajectory, first, net);
  const double horizontal = n.head<2>().norm();
  if (horizontal < options.min_horizontal) {
    throw std::invalid_argument("push: the push vector " + Vec(n) + " is too vertical: its horizontal part " +
                                base::FormatG9(horizontal) + " is below min_horizontal = " + base::FormatG9(options.min_horizontal));
  }
  return n;
}

}  // namespace

PushAction EstimatePushAction(const ObjectCloud& cloud, const pcl::search::Search<pcl::PointXYZ>& tree,
                              const Trajectory& trajectory, const std::optional<Eigen::Vector3d>& contact_W,
                              const PushActionOptions& options) {
  options.Validate();
  if (trajectory.empty()) throw std::invalid_argument("push: the trajectory is empty");
  PushAction push;
  if (contact_W) {
    CheckOnCloud(tree, *contact_W, options);
    push.p_Wc = *contact_W;
    push.contact_sample = NearestSample(trajectory, *contact_W);
  } else {
    push = FirstContact(cloud, tree, trajectory, options);
  }
  push.n_W = PushVector(trajectory, push.contact_sample, options);
  push.X_WA = MakeActionFrame(push.p_Wc, push.n_W);
  return push;
}

}  // namespace agpush::features
