#include "agpush/sim/resting_poses.h"

#include "agpush/base/random.h"
#include "agpush/base/numbers.h"
#include "push_monitor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

namespace agpush::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

double Unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Shoemake's uniform random rotation from three uniform numbers.
Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  const double u1 = Unit(rng), u2 = Unit(rng), u3 = Unit(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                            b * std::sin(2 * kPi * u3));
}

double LowestZ(const ObjectModel& model, const Eigen::Matrix3d& R) {
  double lo = INFINITY;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) lo = std::min(lo, (R * v).z());
  }
  return lo;
}

double HighestZ(const ObjectModel& model, const Eigen::Matrix3d& R) {
  double hi = -INFINITY;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) hi = std::max(hi, (R * v).z());
  }
  return hi;
}

ObjectMaterial DropMaterial(const ObjectModel& model, const RestingPoseOptions& o) {
  ObjectMaterial m;
  m.friction = model.friction;
  m.restitution = model.restitution;
  m.rolling_friction = std::max(model.rolling_friction, o.rolling_friction);
  m.spinning_friction = std::max(model.spinning_friction, o.rolling_friction);
  return m;
}

SimOptions SettleOptions(const RestingPoseOptions& o) {
  SimOptions s;
  s.world = o.world;
  return s;
}

// Where the table normal ends up in O after drop k, or nothing when the
// drop did not come to rest (or blew up) in time.
std::optional<Eigen::Vector3d> Drop(const ObjectModel& model, const RestingPoseOptions& o, int k) {
  std::mt19937_64 rng(base::CombineSeed(o.seed, static_cast<std::uint64_t>(k)));
  const Eigen::Matrix3d R = RandomRotation(rng).normalized().toRotationMatrix();
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = R;
  X_WO.translation() = Eigen::Vector3d(0, 0, o.drop_height - LowestZ(model, R));
  PhysicsWorld world(o.world);
  world.AddObject(model, X_WO, DropMaterial(model, o));
  const SimOptions settle = SettleOptions(o);
  detail::Monitor monitor(settle, X_WO);
  const long steps = std::lround(o.max_settle_time / o.world.time_step);
  for (long s = 0; s < steps; ++s) {
    world.Step();
    const Eigen::Vector3d v = world.ObjectLinearVelocity(), w = world.ObjectAngularVelocity();
    if (!v.allFinite() || !w.allFinite() || v.norm() > settle.blow_up_speed) return std::nullopt;
    if (monitor.Still(model, world.ObjectPose())) return world.ObjectPose().linear().transpose() * Eigen::Vector3d::UnitZ();
  }
  return std::nullopt;
}

// Single-linkage clusters of unit vectors: a union-find over the pairs
// closer than `max_angle`.
std::vector<std::vector<std::size_t>> Cluster(const std::vector<Eigen::Vector3d>& ups, double max_angle) {
  std::vector<std::size_t> parent(ups.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double min_cos = std::cos(max_angle);
  for (std::size_t i = 0; i < ups.size(); ++i) {
    for (std::size_t j = i + 1; j < ups.size(); ++j) {
      if (ups[i].dot(ups[j]) >= min_cos) parent[std::max(root(i), root(j))] = std::min(root(i), root(j));
    }
  }
  std::vector<std::vector<std::size_t>> clusters;
  std::vector<long> index_of(ups.size(), -1);
  for (std::size_t i = 0; i < ups.size(); ++i) {
    const std::size_t r = root(i);
    if (index_of[r] < 0) {
      index_of[r] = static_cast<long>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(index_of[r])].push_back(i);
  }
  return clusters;
}

// The member nearest the cluster's mean direction: for a ring of rolls the
// mean itself lies off the ring, a member never does.
Eigen::Vector3d Representative(const std::vector<Eigen::Vector3d>& ups, const std::vector<std::size_t>& members) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : members) mean += ups[i];
  std::size_t best = members.front();
  for (std::size_t i : members) {
    if (ups[i].dot(mean) > ups[best].dot(mean)) best = i;
  }
  return ups[best];
}

Eigen::Quaterniond CanonicalRotation(const ObjectModel& model, const Eigen::Vector3d& up_O) {
  const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(up_O, Eigen::Vector3d::UnitZ());
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      mean += (tilt * v).head<2>();
      ++n;
    }
  }
  mean /= static_cast<double>(n);
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      const Eigen::Vector2d d = (tilt * v).head<2>() - mean;
      spread += d * d.transpose();
    }
  }
  double yaw = -0.5 * std::atan2(2 * spread(0, 1), spread(0, 0) - spread(1, 1));
  if (yaw <= -kPi / 2) yaw += kPi;
  if (yaw > kPi / 2) yaw -= kPi;
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tilt).normalized();
}

}  // namespace

void RestingPoseOptions::Validate() const {
  world.Validate();
  const auto fail = [](const std::string& m) { throw std::invalid_argument("resting pose options: " + m); };
  if (drops < 1 || drops > 1000000) fail("drops must be in [1, 1000000], got " + std::to_string(drops));
  if (!(drop_height >= 0 && drop_height < 1)) fail("drop_height must be in [0, 1) m, got " + base::FormatG9(drop_height));
  if (!(max_settle_time > 0)) fail("max_settle_time must be > 0, got " + base::FormatG9(max_settle_time));
  if (!(cluster_deg > 0 && cluster_deg < 90)) fail("cluster_deg must be in (0, 90), got " + base::FormatG9(cluster_deg));
  if (!(min_probability >= 0 && min_probability <= 1)) {
    fail("min_probability must be in [0, 1], got " + base::FormatG9(min_probability));
  }
  if (!(stay_seconds >= 0)) fail("stay_seconds must be >= 0, got " + base::FormatG9(stay_seconds));
  if (!(stay_tilt_deg > 0)) fail("stay_tilt_deg must be > 0, got " + base::FormatG9(stay_tilt_deg));
  if (!(rolling_friction >= 0)) fail("rolling_friction must be >= 0, got " + base::FormatG9(rolling_friction));
}

RestingPoseSearch FindRestingPoses(const ObjectModel& model, const RestingPoseOptions& options) {
  options.Validate();
  std::vector<Eigen::Vector3d> ups;
  for (int k = 0; k < options.drops; ++k) {
    if (const auto up = Drop(model, options, k)) ups.push_back(up->normalized());
  }
  RestingPoseSearch out;
  out.settled = static_cast<int>(ups.size());
  std::vector<std::vector<std::size_t>> clusters = Cluster(ups, options.cluster_deg * kDegToRad);
  // By frequency; equal counts by first member (drop order): deterministic.
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  for (const auto& members : clusters) {
    const double p = static_cast<double>(members.size()) / options.drops;
    if (p < options.min_probability) continue;
    FoundPose pose;
    pose.up_O = Representative(ups, members);
    pose.q_OP = CanonicalRotation(model, pose.up_O);
    pose.drops = static_cast<int>(members.size());
    pose.probability = p;
    const Eigen::Matrix3d R = pose.q_OP.toRotationMatrix();
    pose.height = HighestZ(model, R) - LowestZ(model, R);
    const double tilt = PlacedTiltDeg(model, pose.q_OP, options.stay_seconds, options.world);
    if (!(tilt < options.stay_tilt_deg)) {
      out.dropped.push_back("a pose of " + std::to_string(pose.drops) + " drops tilts " + base::FormatG9(tilt) +
                            " deg within " + base::FormatG9(options.stay_seconds) + " s when placed");
      continue;
    }
    pose.name = "rest" + std::to_string(out.poses.size() + 1);
    out.poses.push_back(pose);
  }
  return out;
}

double PlacedTiltDeg(const ObjectModel& model, const Eigen::Quaterniond& q_OP, double seconds,
                     const WorldSettings& settings) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = q_OP.toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(0, 0, -LowestZ(model, X_WO.linear()));
  PhysicsWorld world(settings);
  ObjectMaterial material;
  material.friction = model.friction;
  material.restitution = model.restitution;
  material.rolling_friction = model.rolling_friction;
  material.spinning_friction = model.spinning_friction;
  world.AddObject(model, X_WO, material);
  // The object-frame direction that points up in the pose, and how far it
  // turns from up while the pose is held.
  const Eigen::Vector3d up_O = q_OP.conjugate() * Eigen::Vector3d::UnitZ();
  const long steps = std::lround(seconds / settings.time_step);
  double worst = 0;
  for (long s = 0; s < steps; ++s) {
    world.Step();
    const Eigen::Vector3d up_W = world.ObjectPose().linear() * up_O;
    if (!up_W.allFinite()) return INFINITY;
    worst = std::max(worst, std::acos(std::clamp(up_W.z(), -1.0, 1.0)) / kDegToRad);
  }
  return worst;
}

Eigen::Vector3d RpyDegFromQuaternion(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  double roll, pitch, yaw;
  if (std::abs(R(2, 0)) < 1 - 1e-12) {
    pitch = std::asin(-R(2, 0));
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // pitch ±90°: only roll − yaw (or + yaw) is defined; take roll 0
    pitch = R(2, 0) < 0 ? kPi / 2 : -kPi / 2;
    roll = 0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) / kDegToRad;
}

}  // namespace agpush::sim
