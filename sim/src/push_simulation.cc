#include "agpush/sim/push_simulation.h"

#include "agpush/base/enum_names.h"
#include "agpush/base/numbers.h"
#include "agpush/base/random.h"
#include "checks.h"
#include "push_monitor.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>

namespace agpush::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

using detail::Require;

// Box–Muller over mt19937_64's raw output: unlike std::normal_distribution
// its values are the same with every standard library.
using Gaussian = base::BoxMullerNormal;

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-INFINITY);
};

Box WorldBox(const ObjectModel& model, const Eigen::Isometry3d& X_WO) {
  Box b;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      const Eigen::Vector3d p = X_WO * v;
      b.min = b.min.cwiseMin(p);
      b.max = b.max.cwiseMax(p);
    }
  }
  return b;
}

// The simulated categories, the paper's five first; kNone has no word in
// files (an empty field).
constexpr base::EnumTable<PushCategory, 6> kCategoryNames = {{{PushCategory::kTop, "top"},
                                                              {PushCategory::kBottom, "bottom"},
                                                              {PushCategory::kLeft, "left"},
                                                              {PushCategory::kRight, "right"},
                                                              {PushCategory::kCentre, "centre"},
                                                              {PushCategory::kRandom, "random"}}};

double TargetHeight(const PushTargets& t, PushCategory c) {
  switch (c) {
    case PushCategory::kTop: return t.top_height;
    case PushCategory::kBottom: return t.bottom_height;
    case PushCategory::kLeft:
    case PushCategory::kRight: return t.side_height;
    case PushCategory::kCentre:
    case PushCategory::kRandom:  // aimed by RandomPushLine instead
    case PushCategory::kNone: return t.centre_height;  // kNone aims along its line (Validate)
  }
  return t.centre_height;
}

PoseSample Sample(double t, const Eigen::Isometry3d& X_WO) {
  PoseSample s;
  s.t = t;
  s.p_WO = X_WO.translation();
  s.q_WO = Eigen::Quaterniond(X_WO.linear());
  return s;
}

// An object at its start pose (the pose's rotation, then the start yaw),
// resting on the table.
ObjectMaterial MaterialOf(const ObjectModel& model, std::optional<double> friction) {
  ObjectMaterial material;
  material.friction = friction.value_or(model.friction);
  material.restitution = model.restitution;
  material.rolling_friction = model.rolling_friction;
  material.spinning_friction = model.spinning_friction;
  return material;
}

// The pushed object and the distractors, each in its pose at its start,
// resting on the table.
void AddObjectAtStart(const ObjectModel& model, const PoseGeometry& pose, const PushSetup& setup,
                      const std::vector<Distractor>& distractors, PhysicsWorld* world) {
  world->AddObject(model, StartPoseOnTable(pose, setup.start_xy, setup.start_yaw_deg), MaterialOf(model, setup.friction));
  for (const Distractor& d : distractors) {
    world->AddDistractor(*d.model, StartPoseOnTable(d.model->FindPose(d.pose), d.start_xy, d.start_yaw_deg),
                         MaterialOf(*d.model, std::nullopt));
  }
}

// Phase 1: settles at the start pose; sets X_WO_settled.
InvalidReason SettleAtStart(const ObjectModel& model, const SimOptions& options, int distractor_count,
                            PhysicsWorld* world, PushOutcome* out) {
  detail::Monitor settle(options, world->ObjectPose());
  const long max_steps = std::lround(options.max_settle_time / options.world.time_step);
  bool settled = false;
  for (long k = 0; k < max_steps && !settled; ++k) {
    world->Step();
    ++out->steps;
    const InvalidReason bad = settle.Check(*world);
    if (bad != InvalidReason::kNone) return bad;
    settled = settle.Still(model, world->ObjectPose());
  }
  out->X_WO_settled = world->ObjectPose();
  out->distractors_settled.clear();
  for (int i = 0; i < distractor_count; ++i) out->distractors_settled.push_back(world->DistractorPose(i));
  return settled ? InvalidReason::kNone : InvalidReason::kNotSettled;
}

// The fingertip centre's straight line: p_start + s n for s in [0, s_max].
struct FingertipPath {
  Eigen::Vector3d p_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::UnitY();
  double s_max = 0;
};

// Aims the category's target on the settled object's camera-facing side;
// sets push_direction_W and target_W.
FingertipPath AimPush(const ObjectModel& model, const PushSetup& setup, const SimOptions& options, PushOutcome* out) {
  const double r = options.fingertip_radius;
  const double jitter = setup.direction_jitter_deg * kDegToRad;
  const Eigen::Vector3d n(-std::sin(jitter), std::cos(jitter), 0.0);
  const Box box = WorldBox(model, out->X_WO_settled);
  const double half_width = 0.5 * (box.max.x() - box.min.x());
  double x = 0.5 * (box.min.x() + box.max.x()) + setup.lateral_offset;
  if (setup.category == PushCategory::kLeft) x -= options.targets.side_offset * half_width;
  if (setup.category == PushCategory::kRight) x += options.targets.side_offset * half_width;
  const double z = std::max(TargetHeight(options.targets, setup.category) * box.max.z() + setup.vertical_offset,
                            r + options.targets.min_clearance);
  out->push_direction_W = n;
  out->target_W = Eigen::Vector3d(x, box.min.y(), z);
  // Arc length s along n: the sphere's front is approach_distance before the
  // face plane y = y0 at s = 0, and past the box's far side at s_max.
  FingertipPath path;
  path.n = n;
  path.p_start = out->target_W - (r + setup.approach_distance) / n.y() * n;
  path.s_max = (r + setup.approach_distance + (box.max.y() - box.min.y()) + r) / n.y();
  return path;
}

// Aims along an explicit line (the file comment); sets push_direction_W and
// target_W. The hull's extent along n bounds where contact can happen, so
// the start is clear of the object whatever the line's lateral offset.
FingertipPath AimLine(const ObjectModel& model, const ExplicitLine& line, const PushSetup& setup,
                      const SimOptions& options, PushOutcome* out) {
  const double r = options.fingertip_radius;
  const Eigen::Vector3d& n = line.direction_W;
  Eigen::Vector3d p = line.point_W;
  p.z() = std::max(p.z(), r + options.targets.min_clearance);
  double s0 = INFINITY, s1 = -INFINITY;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      const double s = (out->X_WO_settled * v - p).dot(n);
      s0 = std::min(s0, s);
      s1 = std::max(s1, s);
    }
  }
  out->push_direction_W = n;
  out->target_W = p;
  FingertipPath path;
  path.n = n;
  const double s_start = s0 - r - setup.approach_distance;
  path.p_start = p + s_start * n;
  path.s_max = s1 + r - s_start;
  return path;
}

// What the push and the settling after it share: the world, the running
// motion measures, the outcome and the step count since the push began.
struct Stepper {
  PhysicsWorld* world;
  detail::Monitor* motion;
  PushOutcome* out;
  long record_every;  ///< steps per recorded sample
  double dt;          ///< [s]
  long k = 0;

  // One step; kNone while all is well. Returns the object's pose in *X_WO.
  InvalidReason Step(Eigen::Isometry3d* X_WO) {
    world->Step();
    ++k;
    ++out->steps;
    const InvalidReason bad = motion->Check(*world);
    if (bad != InvalidReason::kNone) return bad;
    *X_WO = world->ObjectPose();
    motion->Track(*X_WO);
    return InvalidReason::kNone;
  }
  double t() const { return dt * static_cast<double>(k); }
};

// Phase 2: moves the fingertip along the path until distance_past_contact
// past first contact (or s_max without one), recording it as tracked.
InvalidReason RunFingertip(const FingertipPath& path, const PushSetup& setup, const SimOptions& options,
                           Stepper* st) {
  PushOutcome& out = *st->out;
  const double dt = st->dt;
  Gaussian noise(setup.noise_seed);
  auto record_fingertip = [&](double t, const Eigen::Vector3d& p_WF) {
    out.fingertip_true.push_back(features::TrajectorySample{t, p_WF});
    Eigen::Vector3d tracked = p_WF + setup.tracker.sensor_offset_W;
    if (setup.tracker.position_stddev > 0) {
      for (int i = 0; i < 3; ++i) tracked[i] += setup.tracker.position_stddev * noise.Next();
    }
    out.fingertip.push_back({t, tracked});
  };
  st->world->AddFingertip(options.fingertip_radius, options.fingertip_friction, path.p_start);
  record_fingertip(0.0, path.p_start);
  out.object_poses.push_back(Sample(0.0, out.X_WO_settled));
  double s_contact = 0;
  for (;;) {
    const double s_next = setup.speed * dt * static_cast<double>(st->k + 1);
    if (out.has_contact ? s_next > s_contact + setup.distance_past_contact : s_next > path.s_max) break;
    const Eigen::Vector3d p_WF = path.p_start + s_next * path.n;
    st->world->MoveFingertip(p_WF);
    Eigen::Isometry3d X_WO;
    if (const InvalidReason bad = st->Step(&X_WO); bad != InvalidReason::kNone) return bad;
    if (!out.has_contact) {
      if (const auto contact = st->world->FingertipContact()) {
        out.has_contact = true;
        out.contact_true_W = *contact;
        out.contact_time = st->t();
        s_contact = s_next;
      }
    }
    if (st->k % st->record_every == 0) {
      record_fingertip(st->t(), p_WF);
      out.object_poses.push_back(Sample(st->t(), X_WO));
    }
  }
  st->world->RemoveFingertip();
  return out.has_contact ? InvalidReason::kNone : InvalidReason::kNoContact;
}

// Phase 3: settles again without the fingertip; fills the motion fields
// (they are kept even when the object never settles).
InvalidReason SettleAfterPush(const ObjectModel& model, const SimOptions& options, Stepper* st) {
  PushOutcome& out = *st->out;
  const long max_steps = std::lround(options.max_post_push_time / options.world.time_step);
  bool settled = false;
  for (long j = 0; j < max_steps && !settled; ++j) {
    Eigen::Isometry3d X_WO;
    if (const InvalidReason bad = st->Step(&X_WO); bad != InvalidReason::kNone) return bad;
    if (st->k % st->record_every == 0) out.object_poses.push_back(Sample(st->t(), X_WO));
    settled = st->motion->Still(model, X_WO);
  }
  out.X_WO_final = st->world->ObjectPose();
  for (std::size_t i = 0; i < out.distractors_settled.size(); ++i)
    out.distractors_final.push_back(st->world->DistractorPose(static_cast<int>(i)));
  Motion m = MeasureMotion(out.X_WO_settled, out.X_WO_final, out.push_direction_W);
  m.yaw_change_deg = st->motion->yaw_deg();
  m.max_tilt_deg = std::max(st->motion->max_tilt_deg(), m.tilt_deg);
  m.roll_deg = st->motion->roll_deg();
  m.max_height_change_m = std::max(st->motion->max_height_change_m(), m.max_height_change_m);
  m.travel_m = st->motion->travel_m();
  out.displacement_W = m.displacement_W;
  out.forward_m = m.forward_m;
  out.yaw_change_deg = m.yaw_change_deg;
  out.tilt_deg = m.tilt_deg;
  out.max_tilt_deg = m.max_tilt_deg;
  out.roll_deg = m.roll_deg;
  out.max_height_change_m = m.max_height_change_m;
  out.travel_m = m.travel_m;
  return settled ? InvalidReason::kNone : InvalidReason::kNotSettled;
}

// The motion the labels read, as SettleAfterPush stored it.
Motion MeasuredMotion(const PushOutcome& out) {
  Motion m;
  m.displacement_W = out.displacement_W;
  m.forward_m = out.forward_m;
  m.yaw_change_deg = out.yaw_change_deg;
  m.tilt_deg = out.tilt_deg;
  m.max_tilt_deg = out.max_tilt_deg;
  m.roll_deg = out.roll_deg;
  m.max_height_change_m = out.max_height_change_m;
  m.travel_m = out.travel_m;
  return m;
}

}  // namespace

std::string ToString(PushCategory category) {
  return category == PushCategory::kNone ? "none" : base::EnumToString(kCategoryNames, category);
}

const std::array<PushCategory, 5>& AllPushCategories() {
  static const std::array<PushCategory, 5> kAll = [] {
    std::array<PushCategory, 5> all{};
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = kCategoryNames[i].first;  // the table starts with them
    return all;
  }();
  return kAll;
}

PushCategory PushCategoryFromString(const std::string& name) {
  return base::EnumFromString(kCategoryNames, name, "push category");
}

std::vector<std::string> PushCategoryNames() {
  std::vector<std::string> names;
  for (PushCategory c : AllPushCategories()) names.push_back(ToString(c));
  return names;
}

void ExplicitLine::Validate() const {
  const std::string w = "push line";
  if (!point_W.allFinite()) throw std::invalid_argument(w + ": point_W must be finite");
  if (!direction_W.allFinite()) throw std::invalid_argument(w + ": direction_W must be finite");
  Require(direction_W.z() == 0, w, "direction_W must be horizontal (z == 0)", direction_W.z());
  Require(std::abs(direction_W.norm() - 1) <= 1e-6, w, "direction_W must have length 1",
          direction_W.norm());
}

ExplicitLine RandomPushLine(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const PushSetup& setup) {
  const double angle = setup.direction_jitter_deg * kDegToRad;
  const Eigen::Vector3d n(-std::sin(angle), std::cos(angle), 0.0);
  const Eigen::Vector3d right(n.y(), -n.x(), 0.0);  // n × z: the pusher's right
  double a0 = INFINITY, a1 = -INFINITY, s0 = INFINITY, top = -INFINITY;
  for (const auto& piece : model.pieces) {
    for (const auto& v : piece.hull_O) {
      const Eigen::Vector3d p = X_WO * v;
      a0 = std::min(a0, p.dot(right));
      a1 = std::max(a1, p.dot(right));
      s0 = std::min(s0, p.dot(n));
      top = std::max(top, p.z());
    }
  }
  ExplicitLine line;
  line.direction_W = n;
  const double a = a0 + setup.random_lateral_fraction * (a1 - a0);
  line.point_W = a * right + s0 * n;
  line.point_W.z() = setup.random_height_fraction * top;
  return line;
}

void TrackerNoise::Validate() const {
  Require(position_stddev >= 0 && std::isfinite(position_stddev), "tracker noise", "position_stddev must be >= 0",
          position_stddev);
  if (!sensor_offset_W.allFinite()) throw std::invalid_argument("tracker noise: sensor_offset_W must be finite");
}

void PushSetup::Validate() const {
  const std::string w = "push setup";
  if (pose.empty()) throw std::invalid_argument(w + ": pose must not be empty");
  if (line) {
    if (category != PushCategory::kNone)
      throw std::invalid_argument(w + ": category must be none with an explicit line, got '" + ToString(category) + "'");
    line->Validate();
    Require(lateral_offset == 0, w, "lateral_offset must be 0 with an explicit line", lateral_offset);
    Require(vertical_offset == 0, w, "vertical_offset must be 0 with an explicit line", vertical_offset);
    Require(direction_jitter_deg == 0, w, "direction_jitter_deg must be 0 with an explicit line", direction_jitter_deg);
  } else if (category == PushCategory::kNone) {
    throw std::invalid_argument(w + ": category must be one of top, bottom, left, right, centre, random (or set line)");
  }
  if (category == PushCategory::kRandom) {
    Require(random_lateral_fraction >= 0 && random_lateral_fraction <= 1, w, "random_lateral_fraction must be in [0, 1]",
            random_lateral_fraction);
    Require(random_height_fraction >= 0 && random_height_fraction <= 1, w, "random_height_fraction must be in [0, 1]",
            random_height_fraction);
  }
  if (!start_xy.allFinite()) throw std::invalid_argument(w + ": start_xy must be finite");
  Require(std::isfinite(start_yaw_deg), w, "start_yaw_deg must be finite", start_yaw_deg);
  Require(std::isfinite(lateral_offset), w, "lateral_offset must be finite", lateral_offset);
  Require(std::isfinite(vertical_offset), w, "vertical_offset must be finite", vertical_offset);
  Require(std::abs(direction_jitter_deg) <= 45, w, "direction_jitter_deg must be in [-45, 45]", direction_jitter_deg);
  Require(speed > 0 && speed <= 2, w, "speed must be in (0, 2] m/s", speed);
  Require(distance_past_contact > 0 && distance_past_contact <= 1, w, "distance_past_contact must be in (0, 1] m",
          distance_past_contact);
  Require(approach_distance >= 0 && approach_distance <= 1, w, "approach_distance must be in [0, 1] m",
          approach_distance);
  if (friction) Require(*friction >= 0 && std::isfinite(*friction), w, "friction must be >= 0", *friction);
  tracker.Validate();
}

void PushTargets::Validate() const {
  const std::string w = "push targets";
  for (auto [name, v] : {std::pair<const char*, double>{"top_height", top_height}, {"bottom_height", bottom_height},
                         {"centre_height", centre_height}, {"side_height", side_height}}) {
    Require(v >= 0 && v <= 1, w, std::string(name) + " must be in [0, 1]", v);
  }
  Require(side_offset > 0 && side_offset < 1, w, "side_offset must be in (0, 1)", side_offset);
  Require(min_clearance >= 0 && min_clearance < 0.1, w, "min_clearance must be in [0, 0.1) m", min_clearance);
}

void SimOptions::Validate() const {
  const std::string w = "sim options";
  world.Validate();
  Require(record_rate_hz > 0, w, "record_rate_hz must be > 0", record_rate_hz);
  const double steps = 1.0 / (record_rate_hz * world.time_step);
  Require(steps >= 1 - 1e-9 && std::abs(steps - std::round(steps)) < 1e-6, w,
          "record_rate_hz must divide the step rate 1/time_step", record_rate_hz);
  Require(fingertip_radius > 0 && fingertip_radius < 0.1, w, "fingertip_radius must be in (0, 0.1) m",
          fingertip_radius);
  Require(fingertip_friction >= 0, w, "fingertip_friction must be >= 0", fingertip_friction);
  targets.Validate();
  Require(settle_linear_speed > 0, w, "settle_linear_speed must be > 0", settle_linear_speed);
  Require(settle_angular_speed > 0, w, "settle_angular_speed must be > 0", settle_angular_speed);
  Require(settle_steps >= 1, w, "settle_steps must be >= 1", settle_steps);
  Require(unsupported_settle_steps >= settle_steps, w, "unsupported_settle_steps must be >= settle_steps",
          unsupported_settle_steps);
  Require(max_settle_time > 0, w, "max_settle_time must be > 0", max_settle_time);
  Require(max_post_push_time > 0, w, "max_post_push_time must be > 0", max_post_push_time);
  Require(blow_up_speed > settle_linear_speed, w, "blow_up_speed must be > settle_linear_speed", blow_up_speed);
  Require(blow_up_angular_speed > settle_angular_speed, w, "blow_up_angular_speed must be > settle_angular_speed",
          blow_up_angular_speed);
  if (!(table_min_xy.allFinite() && table_max_xy.allFinite() && (table_min_xy.array() < table_max_xy.array()).all()))
    throw std::invalid_argument(w + ": table_min_xy must be below table_max_xy in x and y");
  Require(fall_through_depth > 0, w, "fall_through_depth must be > 0", fall_through_depth);
  Require(support_tolerance > 0 && support_tolerance < 0.01, w, "support_tolerance must be in (0, 0.01) m",
          support_tolerance);
  Require(support_margin >= 0 && support_margin < 0.05, w, "support_margin must be in [0, 0.05) m", support_margin);
  labels.Validate();
}

namespace {

// Validates what both entry points take; the resting pose to start from.
const PoseGeometry& CheckedStartPose(const ObjectModel& model, const PushSetup& setup, const SimOptions& options) {
  options.Validate();
  setup.Validate();
  const PoseGeometry& pose = model.FindPose(setup.pose);
  if ((setup.start_xy.array() < options.table_min_xy.array()).any() ||
      (setup.start_xy.array() > options.table_max_xy.array()).any()) {
    throw std::invalid_argument("push setup: start_xy (" + base::FormatG9(setup.start_xy.x()) + ", " +
                                base::FormatG9(setup.start_xy.y()) + ") is off the table");
  }
  return pose;
}

}  // namespace

Eigen::Isometry3d StartPoseOnTable(const PoseGeometry& pose, const Eigen::Vector2d& xy, double yaw_deg) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = (Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()) * pose.pose.q_OP).toRotationMatrix();
  X_WO.translation() = Eigen::Vector3d(xy.x(), xy.y(), -pose.box_min.z());
  return X_WO;
}

PushSetup WithExplicitLine(const PushSetup& setup, const ExplicitLine& line) {
  PushSetup out = setup;
  out.category = PushCategory::kNone;
  out.lateral_offset = out.vertical_offset = out.direction_jitter_deg = 0;
  out.line = line;
  return out;
}

SettledObject SettleObject(const ObjectModel& model, const PushSetup& setup, const SimOptions& options,
                           const std::vector<Distractor>& distractors) {
  const PoseGeometry& pose = CheckedStartPose(model, setup, options);
  PhysicsWorld world(options.world);
  AddObjectAtStart(model, pose, setup, distractors, &world);
  PushOutcome out;
  SettledObject settled;
  settled.reason = SettleAtStart(model, options, static_cast<int>(distractors.size()), &world, &out);
  settled.X_WO_settled = out.X_WO_settled;
  settled.distractors_settled = out.distractors_settled;
  return settled;
}

PushOutcome SimulatePush(const ObjectModel& model, const PushSetup& setup, const SimOptions& options,
                         const std::vector<Distractor>& distractors) {
  const PoseGeometry& pose = CheckedStartPose(model, setup, options);
  PushOutcome out;
  PhysicsWorld world(options.world);
  AddObjectAtStart(model, pose, setup, distractors, &world);
  auto finish_invalid = [&](InvalidReason reason) {
    out.status = SampleStatus::kInvalid;
    out.reason = reason;
    out.label = Label::kUnknown;
    out.X_WO_final = world.ObjectPose();
    return out;
  };
  if (const InvalidReason bad = SettleAtStart(model, options, static_cast<int>(distractors.size()), &world, &out);
      bad != InvalidReason::kNone) {
    return finish_invalid(bad);
  }
  const FingertipPath path =
      setup.line ? AimLine(model, *setup.line, setup, options, &out)
      : setup.category == PushCategory::kRandom
          ? AimLine(model, RandomPushLine(model, out.X_WO_settled, setup), setup, options, &out)
          : AimPush(model, setup, options, &out);
  detail::Monitor motion(options, out.X_WO_settled);
  const double dt = options.world.time_step;
  Stepper stepper{&world, &motion, &out, std::lround(1.0 / (options.record_rate_hz * dt)), dt};
  if (const InvalidReason bad = RunFingertip(path, setup, options, &stepper); bad != InvalidReason::kNone) {
    return finish_invalid(bad);
  }
  if (const InvalidReason bad = SettleAfterPush(model, options, &stepper); bad != InvalidReason::kNone) {
    return finish_invalid(bad);
  }
  const LabelResult label = LabelMotion(MeasuredMotion(out), options.labels);
  out.status = label.status;
  out.reason = label.reason;
  out.label = label.label;
  return out;
}

}  // namespace agpush::sim
