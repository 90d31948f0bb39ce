#include "agpush/sim/physics_world.h"
#include "agpush/base/check.h"

#include "agpush/base/numbers.h"

#include <btBulletDynamicsCommon.h>

#include <stdexcept>

namespace agpush::sim {
namespace {

using base::FormatG9;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                     ToBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d FromBt(const btTransform& T) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btMatrix3x3& B = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = B[r][c];
  X.translation() = FromBt(T.getOrigin());
  return X;
}

std::unique_ptr<btConvexHullShape> HullShape(const std::vector<Eigen::Vector3d>& core_O, const Eigen::Matrix3d& R_BO,
                                             double margin) {
  std::vector<double> coords;
  coords.reserve(3 * core_O.size());
  for (const auto& v : core_O) {
    const Eigen::Vector3d p = R_BO * v;
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  }
  auto shape = std::make_unique<btConvexHullShape>(coords.data(), static_cast<int>(core_O.size()),
                                                   static_cast<int>(3 * sizeof(double)));
  shape->setMargin(margin);
  shape->recalcLocalAabb();
  return shape;
}

}  // namespace

void WorldSettings::Validate() const {
  if (!(time_step > 0 && time_step <= 0.1))
    throw std::invalid_argument("world settings: time_step must be in (0, 0.1] s, got " + base::FormatG9(time_step));
  if (!gravity_W.allFinite()) throw std::invalid_argument("world settings: gravity_W must be finite");
  if (!(table_friction >= 0)) throw std::invalid_argument("world settings: table_friction must be >= 0, got " + base::FormatG9(table_friction));
  if (!(table_restitution >= 0 && table_restitution <= 1))
    throw std::invalid_argument("world settings: table_restitution must be in [0, 1], got " + base::FormatG9(table_restitution));
  if (solver_iterations < 1)
    throw std::invalid_argument("world settings: solver_iterations must be >= 1, got " + std::to_string(solver_iterations));
}

PhysicsWorld::PhysicsWorld(const WorldSettings& settings) : settings_(settings) {
  settings_.Validate();
  // Bullet's default pools preallocate (and touch) 4096 manifolds and
  // algorithms, megabytes per world; a three-body scene needs a handful, and
  // the pools fall back to the heap if they ever run out.
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 32;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 32;
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>(info);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                     configuration_.get());
  world_->setGravity(ToBt(settings_.gravity_W));
  world_->getSolverInfo().m_numIterations = settings_.solver_iterations;

  table_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btRigidBody::btRigidBodyConstructionInfo table_info(0, nullptr, table_shape_.get());
  table_info.m_friction = settings_.table_friction;
  table_info.m_restitution = settings_.table_restitution;
  table_ = std::make_unique<btRigidBody>(table_info);
  world_->addRigidBody(table_.get(), btBroadphaseProxy::StaticFilter,
                       btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter ^ btBroadphaseProxy::KinematicFilter);
}

struct PhysicsWorld::Body {
  Eigen::Matrix3d R_OB = Eigen::Matrix3d::Identity();  ///< object frame to Bullet's principal body frame
  std::vector<std::unique_ptr<btCollisionShape>> pieces;
  std::unique_ptr<btCollisionShape> compound;  ///< set when the object has several pieces
  std::unique_ptr<btRigidBody> body;

  Eigen::Isometry3d Pose() const {
    Eigen::Isometry3d X_BO = Eigen::Isometry3d::Identity();
    X_BO.linear() = R_OB.transpose();
    return FromBt(body->getWorldTransform()) * X_BO;
  }
};

PhysicsWorld::~PhysicsWorld() {
  for (btRigidBody* body : {fingertip_.get(), object_ ? object_->body.get() : nullptr, table_.get()})
    if (body && body->isInWorld()) world_->removeRigidBody(body);
  for (const auto& d : distractors_)
    if (d->body->isInWorld()) world_->removeRigidBody(d->body.get());
}

// The model's convex pieces (their compound for several) as one rigid body at
// X_WO, never deactivated: settling is decided by our own speed thresholds,
// and Bullet's sleeping would also keep a kinematic finger from waking it.
std::unique_ptr<PhysicsWorld::Body> PhysicsWorld::MakeBody(const ObjectModel& model, const Eigen::Isometry3d& X_WO,
                                                           const ObjectMaterial& material) {
  if (model.pieces.empty()) throw std::invalid_argument("object '" + model.name + "': the model has no collision piece");
  auto b = std::make_unique<Body>();
  b->R_OB = model.R_OB;
  const Eigen::Matrix3d R_BO = b->R_OB.transpose();
  btCollisionShape* shape = nullptr;
  for (const auto& piece : model.pieces) b->pieces.push_back(HullShape(piece.core_O, R_BO, piece.margin));
  if (b->pieces.size() == 1) {
    shape = b->pieces.front().get();
  } else {
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(b->pieces.size()));
    btTransform identity;
    identity.setIdentity();
    for (auto& child : b->pieces) compound->addChildShape(identity, child.get());
    shape = compound.get();
    b->compound = std::move(compound);
  }
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  X_OB.linear() = b->R_OB;
  btRigidBody::btRigidBodyConstructionInfo info(model.mass, nullptr, shape, ToBt(model.principal_inertia));
  info.m_startWorldTransform = ToBt(X_WO * X_OB);
  info.m_friction = material.friction;
  info.m_restitution = material.restitution;
  info.m_rollingFriction = material.rolling_friction;
  info.m_spinningFriction = material.spinning_friction;
  b->body = std::make_unique<btRigidBody>(info);
  b->body->setActivationState(DISABLE_DEACTIVATION);
  return b;
}

namespace {
// Collision groups: the fingertip (KinematicFilter) meets only the pushed
// object (DefaultFilter); distractors are a group of their own.
constexpr int kDistractorFilter = btBroadphaseProxy::CharacterFilter;
}  // namespace

void PhysicsWorld::AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const ObjectMaterial& material) {
  if (object_) throw std::logic_error("PhysicsWorld: the object was already added");
  object_ = MakeBody(model, X_WO, material);
  world_->addRigidBody(object_->body.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
}

int PhysicsWorld::AddDistractor(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const ObjectMaterial& material) {
  distractors_.push_back(MakeBody(model, X_WO, material));
  world_->addRigidBody(distractors_.back()->body.get(), kDistractorFilter,
                       btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::KinematicFilter);
  return static_cast<int>(distractors_.size()) - 1;
}

void PhysicsWorld::AddFingertip(double radius, double friction, const Eigen::Vector3d& p_WF) {
  if (fingertip_) throw std::logic_error("PhysicsWorld: the fingertip was already added");
  if (!(radius > 0)) throw std::invalid_argument("fingertip radius must be > 0, got " + base::FormatG9(radius));
  fingertip_shape_ = std::make_unique<btSphereShape>(radius);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, fingertip_shape_.get());
  btTransform T;
  T.setIdentity();
  T.setOrigin(ToBt(p_WF));
  info.m_startWorldTransform = T;
  info.m_friction = friction;
  info.m_restitution = 0;
  fingertip_ = std::make_unique<btRigidBody>(info);
  fingertip_->setCollisionFlags(fingertip_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  fingertip_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(fingertip_.get(), btBroadphaseProxy::KinematicFilter, btBroadphaseProxy::DefaultFilter);
}

void PhysicsWorld::MoveFingertip(const Eigen::Vector3d& p_WF) {
  AGPUSH_DEMAND(fingertip_ && fingertip_->isInWorld());
  btTransform T;
  T.setIdentity();
  T.setOrigin(ToBt(p_WF));
  // Without a motion state Bullet takes a kinematic body's next pose from its
  // world transform and derives its velocity from the previous one.
  fingertip_->setWorldTransform(T);
}

void PhysicsWorld::RemoveFingertip() {
  if (fingertip_ && fingertip_->isInWorld()) world_->removeRigidBody(fingertip_.get());
}

void PhysicsWorld::Step() {
  // maxSubSteps = 0: exactly one step of time_step, no interpolation.
  world_->stepSimulation(settings_.time_step, 0, settings_.time_step);
}

Eigen::Isometry3d PhysicsWorld::ObjectPose() const {
  AGPUSH_DEMAND(object_);
  return object_->Pose();
}

Eigen::Isometry3d PhysicsWorld::DistractorPose(int index) const {
  return distractors_.at(static_cast<std::size_t>(index))->Pose();
}

Eigen::Vector3d PhysicsWorld::ObjectLinearVelocity() const { return FromBt(object_->body->getLinearVelocity()); }
Eigen::Vector3d PhysicsWorld::ObjectAngularVelocity() const { return FromBt(object_->body->getAngularVelocity()); }

std::optional<Eigen::Vector3d> PhysicsWorld::FingertipContact() const {
  if (!fingertip_ || !fingertip_->isInWorld() || !object_) return std::nullopt;
  // Bullet's solver also acts on speculative points a little apart (it lets
  // the gap close, no more), so a push can move the object while every
  // distance stays positive: a point counts once it carried an impulse.
  std::optional<Eigen::Vector3d> best;
  double strongest = -1;
  for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
    const bool object_is_a = manifold->getBody0() == object_->body.get();
    const bool pair = (object_is_a && manifold->getBody1() == fingertip_.get()) ||
                      (manifold->getBody0() == fingertip_.get() && manifold->getBody1() == object_->body.get());
    if (!pair) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& point = manifold->getContactPoint(c);
      if (!(point.getAppliedImpulse() > 0 || point.getDistance() <= 0)) continue;
      if (point.getAppliedImpulse() > strongest) {
        strongest = point.getAppliedImpulse();
        best = FromBt(object_is_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
      }
    }
  }
  return best;
}

}  // namespace agpush::sim
