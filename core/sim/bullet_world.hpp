#pragma once
// Internal to core/sim: the Bullet objects behind one SimState. Shapes and the collision
// configuration's memory pools live as long as the SimState; the world and everything in
// it are rebuilt by every build() (docs/simulation.md, "Determinism").

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/sim/canonical_order.hpp"
#include "core/sim/environment_state.hpp"
#include "core/sim/joint_limit.hpp"
#include "core/sim/joint_motor.hpp"
#include "core/sim/model.hpp"
#include "core/sim/response_solver.hpp"

namespace gac::sim {

inline btVector3 toBt(const Vec3& v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }
inline btQuaternion toBt(const Quat& q) {
  return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w));
}
inline Vec3 toVec3(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline Quat toQuat(const btQuaternion& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline std::array<double, 3> toArray(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

/// User index of the ground plane's collision object; bodies' colliders carry their index.
inline constexpr int kGroundIndex = -1;

/// Keeps pairs the model excludes (joined, or touching at the start) out of the broadphase.
class ExcludedPairFilter : public btOverlapFilterCallback {
 public:
  explicit ExcludedPairFilter(const Model& model) : model_(model) {}
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override;

 private:
  const Model& model_;
};

struct BulletWorld {
  explicit BulletWorld(const Model& model) : model(model), filter(model) { makeShapes(); }
  ~BulletWorld() { tearDown(); }
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  const Model& model;
  ExcludedPairFilter filter;
  btDefaultCollisionConfiguration configuration;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;      // per body: the body's own shape
  std::vector<std::unique_ptr<btCompoundShape>> com_shifted;  // per body: shape seen from the COM, if offset
  btStaticPlaneShape ground_shape{btVector3(0, 1, 0), 0};

  std::unique_ptr<CanonicalDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<ResponseSolver> solver;
  std::unique_ptr<CanonicalIslandWorld> dynamics;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;          // per group
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per body (null when static)
  std::vector<std::unique_ptr<btCollisionObject>> static_objects;   // ground and static bodies
  std::vector<std::unique_ptr<JointMotor>> motors;       // per hinge
  std::vector<std::unique_ptr<JointLimit>> limits;  // per hinge (null if unlimited)

  std::optional<EnvironmentState> start_state;
  std::vector<double> hold_angles;   // per hinge, radians: what a holding motor keeps
  std::int64_t steps = 0;
  double max_limit_violation = 0.0;  // radians
  bool ragdoll = false;
  int lost_contacts = 0;             // saved contacts the last build() found no manifold for

  // Scratch for frames, sized once per reset.
  mutable btAlignedObjectArray<btQuaternion> world_to_local;
  mutable btAlignedObjectArray<btVector3> local_origin;
  mutable btAlignedObjectArray<btVector3> local_omega;
  mutable btAlignedObjectArray<btVector3> local_velocity;

  /// The shape a body's collider uses (shifted to the centre of mass when it is offset).
  btCollisionShape* colliderShape(int body) const;

  /// The collision object of a body (static or not), or of the ground for kGroundIndex.
  btCollisionObject* collisionObjectOf(int body) const;

  /// The multibody a hinge belongs to.
  btMultiBody& groupOf(int hinge) const;

  /// One collision shape per body, made once.
  void makeShapes();

  /// The motor's impulse bound per physics step: Bullet wants impulses, so torque x step.
  btScalar motorImpulse(int hinge) const;

  /// Whether the hinge's motor holds its angle: uncontrolled, scene mode "hold", no ragdoll.
  bool holds(int hinge) const;

  /// Puts a motor in its evaluation mode: holding (position target hold_angles[hinge] with
  /// kHoldPositionGain, velocity 0) or a velocity motor at target 0; bound motorImpulse().
  void configureMotor(int hinge);

  /// Destroys the world and everything in it (not the shapes).
  void tearDown();

  /// A new world at the start state (the model's pose, or start_state with its contacts).
  void build();

  /// The ground plane and the static bodies.
  void addStaticObjects();

  /// One tree of bodies as a btMultiBody with a collider per body.
  void addGroup(const ModelGroup& group);

  /// Each hinge's limit goes in before its motor: in that order the solver keeps the limit
  /// hard even against a strong motor (the other order let a 5000 N m motor push 85 degrees
  /// past a limit; measured in docs/simulation.md).
  void addJointConstraints();

  /// Puts every root body and hinge where `state` says (it was checked against the model).
  void applyState(const EnvironmentState& state);

  /// Raises max_limit_violation to the current worst excursion past a limit.
  void updateLimitViolation();

  /// World pose and local velocities of every link of `multibody` into the scratch arrays.
  void computeLinkStates(const btMultiBody& multibody) const;
};

}  // namespace gac::sim
