#pragma once
/// @file
/// The Bullet objects of one push scene: a static table at z = 0, the pushed
/// object, any distractors (other objects standing near it, which it may hit)
/// and a kinematic fingertip sphere. One PhysicsWorld per sample, never
/// reused, so that no cached pair, warm-start impulse or pool state carries
/// from one sample to the next (bullet3 issue #2394, PR #3099): the same
/// calls give bit-identical results in any order and on any thread.
///
/// Bullet's types stay out of this header; agpush::sim links Bullet PRIVATE
/// (double precision, pkg-config `bullet-float64`).

#include "agpush/sim/object_model.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

class btCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btConstraintSolver;
class btDiscreteDynamicsWorld;
class btCollisionShape;
class btRigidBody;

namespace agpush::sim {

struct WorldSettings {
  double time_step = 1.0 / 240.0;  ///< fixed step [s], in (0, 0.1]
  Eigen::Vector3d gravity_W{0, 0, -9.81};  ///< [m/s²]
  /// Bullet multiplies the coefficients of the two bodies in contact; the
  /// table's 1 makes an object's `friction` its object–table coefficient.
  double table_friction = 1.0;
  double table_restitution = 1.0;  ///< likewise: the object's restitution is the pair's
  int solver_iterations = 10;      ///< sequential-impulse iterations per step, >= 1
  void Validate() const;           ///< throws std::invalid_argument naming the field
};

/// Material of the object for one sample (friction may be overridden).
struct ObjectMaterial {
  double friction = 0.5;
  double restitution = 0;
  double rolling_friction = 0;
  double spinning_friction = 0;
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const WorldSettings& settings);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Adds the object (once) with its frame O at X_WO, at rest. The model is
  /// not referenced afterwards: its geometry is copied into Bullet's shapes.
  void AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const ObjectMaterial& material);
  /// Adds a distractor: another dynamic object, with its frame at X_WO. The
  /// fingertip never touches it; the pushed object and other distractors do.
  /// Returns its index for DistractorPose.
  int AddDistractor(const ObjectModel& model, const Eigen::Isometry3d& X_WO, const ObjectMaterial& material);
  /// Adds the kinematic fingertip sphere (once) centred at p_WF. It collides
  /// with the pushed object only, never with the table or a distractor.
  void AddFingertip(double radius, double friction, const Eigen::Vector3d& p_WF);
  /// Where the fingertip is at the end of the next Step(); Bullet gives it the
  /// velocity of that motion, so the object feels a moving finger.
  void MoveFingertip(const Eigen::Vector3d& p_WF);
  /// Takes the fingertip out of the scene (the hand withdraws).
  void RemoveFingertip();

  /// Advances one fixed time step.
  void Step();

  Eigen::Isometry3d ObjectPose() const;  ///< X_WO
  Eigen::Isometry3d DistractorPose(int index) const;  ///< its X_WO
  Eigen::Vector3d ObjectLinearVelocity() const;   ///< of the centre of mass, in W [m/s]
  Eigen::Vector3d ObjectAngularVelocity() const;  ///< in W [rad/s]
  /// The fingertip–object contact of the last Step's manifolds that carried
  /// the largest impulse (or touched: distance <= 0), as the point on the
  /// object's surface in W; none while the fingertip acts on nothing.
  std::optional<Eigen::Vector3d> FingertipContact() const;

 private:
  WorldSettings settings_;
  // Creation order; destroyed in reverse (the destructor first takes the
  // bodies out of the world, which Bullet's world destructor would touch).
  std::unique_ptr<btCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btCollisionShape> table_shape_;
  std::unique_ptr<btRigidBody> table_;
  struct Body;  ///< one object's shapes and rigid body
  static std::unique_ptr<Body> MakeBody(const ObjectModel& model, const Eigen::Isometry3d& X_WO,
                                        const ObjectMaterial& material);
  std::unique_ptr<Body> object_;
  std::vector<std::unique_ptr<Body>> distractors_;
  std::unique_ptr<btCollisionShape> fingertip_shape_;
  std::unique_ptr<btRigidBody> fingertip_;
};

}  // namespace agpush::sim
