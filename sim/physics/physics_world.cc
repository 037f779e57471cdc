#include "sim/physics/physics_world.h"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/physics/bullet_world.h"

namespace graspd::sim {
namespace {

// One friction value per contact: the smaller of the two bodies' values (PhysicsConfig's rule),
// instead of Bullet's product, which would make mu = 0.5 everywhere act as 0.25.
btScalar MinimumFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::min(a->getFriction(), b->getFriction());
}

bool Finite(double v) { return std::isfinite(v); }

// A static box (the table, a pile's wall). Its margin lies inside a btBoxShape, so the faces stay
// where the half extents put them (the table top at z = 0).
StaticBox MakeStaticBox(const PhysicsConfig& config, const Eigen::Vector3d& half_extents_m,
                        const Eigen::Isometry3d& X_WB, int user_index) {
  StaticBox box;
  box.shape = std::make_unique<btBoxShape>(ToBt(half_extents_m));
  box.shape->setMargin(config.collision_margin_m);
  box.shape->initializePolyhedralFeatures();
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, box.shape.get());
  info.m_startWorldTransform = ToBt(X_WB);
  info.m_friction = HandAndStaticFriction(config);
  box.body = std::make_unique<btRigidBody>(info);
  box.body->setUserIndex(user_index);
  return box;
}

}  // namespace

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     ToBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d FromBt(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = FromBt(X.getOrigin());
  return out;
}

MaybeError ValidatePhysicsConfig(const PhysicsConfig& c) {
  if (!Finite(c.friction) || c.friction < 0 || c.friction > 10) {
    return InvalidArgument("physics.friction", "must be in [0, 10]");
  }
  if (!Finite(c.gravity_mps2) || c.gravity_mps2 < 0) {
    return InvalidArgument("physics.gravity_mps2", "must be finite and >= 0");
  }
  if (!Finite(c.step_s) || c.step_s <= 0 || c.step_s > 0.02) {
    return InvalidArgument("physics.step_s", "must be in (0, 0.02] s");
  }
  if (c.solver_iterations < 1) return InvalidArgument("physics.solver_iterations", "must be >= 1");
  if (!Finite(c.table_half_extent_m) || c.table_half_extent_m <= 0) {
    return InvalidArgument("physics.table_half_extent_m", "must be > 0");
  }
  if (!Finite(c.collision_margin_m) || c.collision_margin_m < 0 || c.collision_margin_m > 0.01) {
    return InvalidArgument("physics.collision_margin_m", "must be in [0, 0.01] m");
  }
  return std::nullopt;
}

int PhysicsWorld::Impl::HandleOf(const btCollisionObject* body) const {
  const int h = body->getUserIndex();
  return objects.count(h) ? h : -1;
}

void PhysicsWorld::Impl::DetectCollisions() {
  world->updateAabbs();
  world->performDiscreteCollisionDetection();
}

PhysicsWorld::PhysicsWorld(PhysicsConfig config) : impl_(std::make_unique<Impl>()) {
  GRASPD_CHECK_MSG(!ValidatePhysicsConfig(config), "PhysicsConfig not validated");
  gCalculateCombinedFrictionCallback = &MinimumFriction;
  Impl& w = *impl_;
  w.config = config;
  w.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.collision_config.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w.world = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                      w.solver.get(), w.collision_config.get());
  w.world->setGravity(btVector3(0, 0, -config.gravity_mps2));
  w.world->getSolverInfo().m_numIterations = config.solver_iterations;
  // Randomized constraint order would tie results to Bullet's own global seed.
  w.world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  // Friction along two cached tangent directions per contact: without them a can held by its
  // fingertips above its equator crept down the hull's facets and slipped at any mu (even 1.0;
  // tests/sim/protocol/grasp_execution_test.cc, GraspExecutionYcbTest).
  w.world->getSolverInfo().m_solverMode |=
      SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;

  const double h = config.table_half_extent_m;
  w.table = MakeStaticBox(config, Eigen::Vector3d(h, h, 0.025),
                          Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.025)), -1);
  w.world->addRigidBody(w.table.body.get(), kGroupStatic, kGroupObject | kGroupHand);
}

PhysicsWorld::~PhysicsWorld() {
  Impl& w = *impl_;
  for (auto& [handle, object] : w.objects) w.world->removeRigidBody(object.body.get());
  for (auto& [handle, box] : w.boxes) w.world->removeRigidBody(box.body.get());
  w.world->removeRigidBody(w.table.body.get());
}

const PhysicsConfig& PhysicsWorld::config() const { return impl_->config; }

int PhysicsWorld::AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO) {
  Impl& w = *impl_;
  SimObject object;
  object.model = &model;
  object.shape = std::make_unique<btCompoundShape>();
  const Eigen::Isometry3d X_BO = model.X_OB.inverse();
  for (const TriangleMesh& part : model.collision_parts) {
    // Bullet puts a hull's margin outside its points: shrink the hull by the margin first, so the
    // rounded shape Bullet collides coincides with the mesh's surface.
    std::vector<double> coords;
    for (const auto& v : part.vertices) {
      const Eigen::Vector3d p_B = X_BO * v.cast<double>();
      coords.insert(coords.end(), {p_B.x(), p_B.y(), p_B.z()});
    }
    btConvexHullComputer shrunk;
    shrunk.compute(coords.data(), 3 * sizeof(double), static_cast<int>(part.vertices.size()),
                   w.config.collision_margin_m, 0.25);  // at most a quarter of the inner radius
    auto hull = std::make_unique<btConvexHullShape>();
    if (shrunk.vertices.size() >= 4) {
      for (int i = 0; i < shrunk.vertices.size(); ++i) hull->addPoint(shrunk.vertices[i], false);
    } else {  // a piece too thin to shrink keeps its points (and its margin)
      for (std::size_t i = 0; i < coords.size(); i += 3)
        hull->addPoint(btVector3(coords[i], coords[i + 1], coords[i + 2]), false);
    }
    hull->recalcLocalAabb();
    hull->setMargin(w.config.collision_margin_m);
    hull->initializePolyhedralFeatures();  // face-based contact clipping: stable resting contact
    object.shape->addChildShape(btTransform::getIdentity(), hull.get());
    object.parts.push_back(std::move(hull));
  }
  const btTransform X_WB = ToBt(X_WO * model.X_OB);
  object.motion = std::make_unique<btDefaultMotionState>(X_WB);
  btRigidBody::btRigidBodyConstructionInfo info(
      model.mass_kg, object.motion.get(), object.shape.get(), ToBt(model.principal_inertia_kgm2));
  info.m_friction = w.config.use_urdf_friction ? model.urdf_friction.value_or(w.config.friction)
                                               : w.config.friction;
  object.body = std::make_unique<btRigidBody>(info);
  const int handle = w.next_handle++;
  object.body->setUserIndex(handle);
  w.world->addRigidBody(object.body.get(), kGroupObject, kGroupStatic | kGroupObject | kGroupHand);
  w.objects.emplace(handle, std::move(object));
  return handle;
}

void PhysicsWorld::RemoveObject(int handle) {
  Impl& w = *impl_;
  auto it = w.objects.find(handle);
  GRASPD_CHECK_MSG(it != w.objects.end(), "unknown object handle");
  w.world->removeRigidBody(it->second.body.get());
  w.objects.erase(it);
}

std::vector<int> PhysicsWorld::ObjectHandles() const {
  std::vector<int> out;
  for (const auto& [handle, object] : impl_->objects) out.push_back(handle);
  return out;
}

const ObjectModel& PhysicsWorld::Model(int handle) const {
  auto it = impl_->objects.find(handle);
  GRASPD_CHECK_MSG(it != impl_->objects.end(), "unknown object handle");
  return *it->second.model;
}

Eigen::Isometry3d PhysicsWorld::ObjectPose(int handle) const {
  auto it = impl_->objects.find(handle);
  GRASPD_CHECK_MSG(it != impl_->objects.end(), "unknown object handle");
  return FromBt(it->second.body->getWorldTransform()) * it->second.model->X_OB.inverse();
}

void PhysicsWorld::SetObjectVelocity(int handle, const Eigen::Vector3d& v_W_mps) {
  auto it = impl_->objects.find(handle);
  GRASPD_CHECK_MSG(it != impl_->objects.end(), "unknown object handle");
  it->second.body->activate(true);
  it->second.body->setLinearVelocity(ToBt(v_W_mps));
}

void PhysicsWorld::ObjectBounds(int handle, Eigen::Vector3d* min_W, Eigen::Vector3d* max_W) const {
  // From the mesh vertices: Bullet's own box of a rotated compound is the box of a rotated box.
  const Eigen::Isometry3d X_WO = ObjectPose(handle);
  *min_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  *max_W = -*min_W;
  for (const TriangleMesh& part : Model(handle).collision_parts) {
    for (const auto& v : part.vertices) {
      const Eigen::Vector3d p_W = X_WO * v.cast<double>();
      *min_W = min_W->cwiseMin(p_W);
      *max_W = max_W->cwiseMax(p_W);
    }
  }
}

int PhysicsWorld::AddStaticBox(const Eigen::Vector3d& half_extents_m,
                               const Eigen::Isometry3d& X_WB) {
  Impl& w = *impl_;
  StaticBox box = MakeStaticBox(w.config, half_extents_m, X_WB, -2);
  w.world->addRigidBody(box.body.get(), kGroupStatic, kGroupObject | kGroupHand);
  const int handle = w.next_handle++;
  w.boxes.emplace(handle, std::move(box));
  return handle;
}

void PhysicsWorld::RemoveStaticBox(int handle) {
  Impl& w = *impl_;
  auto it = w.boxes.find(handle);
  GRASPD_CHECK_MSG(it != w.boxes.end(), "unknown static box handle");
  w.world->removeRigidBody(it->second.body.get());
  w.boxes.erase(it);
  // Bodies resting on a removed wall must wake up and fall.
  for (auto& [h, object] : w.objects) object.body->activate(true);
}

void PhysicsWorld::Step(int steps) {
  Impl& w = *impl_;
  for (int i = 0; i < steps; ++i) {
    w.world->stepSimulation(w.config.step_s, 0, w.config.step_s);
    w.time_s += w.config.step_s;
  }
}

double PhysicsWorld::time_s() const { return impl_->time_s; }

bool PhysicsWorld::AtRest() const {
  const Impl& w = *impl_;
  for (const auto& [handle, object] : w.objects) {
    const btRigidBody& b = *object.body;
    if (!b.isActive()) continue;
    if (b.getLinearVelocity().length() > w.config.rest_linear_mps ||
        b.getAngularVelocity().length() > w.config.rest_angular_radps) {
      return false;
    }
  }
  return true;
}

std::vector<int> PhysicsWorld::RemoveFallenObjects() {
  std::vector<int> fallen;
  for (int handle : ObjectHandles()) {
    if (impl_->objects.at(handle).body->getWorldTransform().getOrigin().z() <
        impl_->config.fell_below_z_m) {
      fallen.push_back(handle);
    }
  }
  for (int handle : fallen) RemoveObject(handle);
  return fallen;
}

double PhysicsWorld::Settle(double max_s) {
  const double start = time_s();
  // At rest for 0.1 s in a row, so a body at the top of a bounce is not taken for resting.
  const int needed = std::max(1, static_cast<int>(std::lround(0.1 / impl_->config.step_s)));
  int quiet = 0;
  while (time_s() - start < max_s && quiet < needed) {
    Step();
    quiet = AtRest() ? quiet + 1 : 0;
    RemoveFallenObjects();
  }
  return time_s() - start;
}

double PhysicsWorld::MaxObjectPenetrationM() {
  Impl& w = *impl_;
  w.DetectCollisions();
  double deepest = 0.0;
  for (const auto& [handle, object] : w.objects) {
    deepest = std::max(
        deepest, PenetrationWith(object.body.get(), w.dispatcher.get(),
                                 0.0,  // hulls are shrunk by their margin
                                 [&](const btCollisionObject* b) { return w.HandleOf(b) >= 0; }));
  }
  return deepest;
}

bool PhysicsWorld::ObjectTouchesAnything(int handle) {
  Impl& w = *impl_;
  auto it = w.objects.find(handle);
  GRASPD_CHECK_MSG(it != w.objects.end(), "unknown object handle");
  w.DetectCollisions();
  const btCollisionObject* a = it->second.body.get();
  for (int m = 0; m < w.dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = w.dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getBody0() != a && manifold->getBody1() != a) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      if (manifold->getContactPoint(p).getDistance() < 0) return true;
    }
  }
  return false;
}

}  // namespace graspd::sim
