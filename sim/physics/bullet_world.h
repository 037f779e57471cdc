#pragma once
// Internal to sim/physics: the Bullet objects behind PhysicsWorld, shared with the hand.

#include <map>
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "sim/physics/physics_world.h"

namespace graspd::sim {

// Collision groups: the hand never collides with itself.
enum CollisionGroup : int {
  kGroupStatic = 1 << 0,
  kGroupObject = 1 << 1,
  kGroupHand = 1 << 2,
};

// Friction of the table, walls and fingers: the benchmark's mu, or with per-object URDF values a
// value above any of them, so the minimum rule gives each contact its object's value.
inline double HandAndStaticFriction(const PhysicsConfig& c) {
  return c.use_urdf_friction ? 10.0 : c.friction;
}

inline btVector3 ToBt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Isometry3d FromBt(const btTransform& X);

struct SimObject {
  const ObjectModel* model = nullptr;
  std::unique_ptr<btCompoundShape> shape;
  std::vector<std::unique_ptr<btConvexHullShape>> parts;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
};

struct StaticBox {
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btRigidBody> body;
};

struct PhysicsWorld::Impl {
  PhysicsConfig config;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  StaticBox table;
  std::map<int, SimObject> objects;
  std::map<int, StaticBox> boxes;
  int next_handle = 0;
  double time_s = 0.0;

  // The object handle of a body, or -1 for the table, static boxes and the hand.
  int HandleOf(const btCollisionObject* body) const;
  // Runs Bullet's collision pass on the current poses (no integration).
  void DetectCollisions();
};

// Deepest penetration (>= 0, margins taken off) of the contact points between `a` and any body
// accepted by `other`, after DetectCollisions. `other` gets the other body.
template <typename Accept>
double PenetrationWith(const btCollisionObject* a, btDispatcher* dispatcher, double margins_m,
                       Accept other) {
  double deepest = 0.0;
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* b = nullptr;
    if (manifold->getBody0() == a) b = manifold->getBody1();
    if (manifold->getBody1() == a) b = manifold->getBody0();
    if (b == nullptr || !other(b)) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const double depth = -manifold->getContactPoint(p).getDistance() - margins_m;
      if (depth > deepest) deepest = depth;
    }
  }
  return deepest;
}

}  // namespace graspd::sim
