#include "sim/physics/parallel_jaw_hand.h"

#include <algorithm>
#include <cmath>

#include "sim/physics/bullet_world.h"

namespace graspd::sim {
namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

MaybeError ValidateHandConfig(const HandConfig& c) {
  if (auto e = ValidateGripper(c.gripper, "gripper")) return e;
  if (!std::isfinite(c.palm_depth_m) || c.palm_depth_m < 0) {
    return InvalidArgument("hand.palm_depth_m", "must be finite and >= 0");
  }
  if (!Positive(c.finger_mass_kg)) return InvalidArgument("hand.finger_mass_kg", "must be > 0");
  if (!Positive(c.closing_speed_mps))
    return InvalidArgument("hand.closing_speed_mps", "must be > 0");
  return std::nullopt;
}

struct ParallelJawHand::Impl {
  PhysicsWorld::Impl* world = nullptr;
  HandConfig config;
  Eigen::Isometry3d X_GP = Eigen::Isometry3d::Identity();  // palm box centre in G
  std::unique_ptr<btBoxShape> palm_shape, finger_shape;
  std::unique_ptr<btDefaultMotionState> palm_motion;
  std::unique_ptr<btRigidBody> palm;
  std::unique_ptr<btRigidBody> fingers[2];  // [0] on -x, [1] on +x
  std::unique_ptr<btSliderConstraint> joints[2];
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();

  double finger_z() const { return -config.gripper.finger_depth_m / 2; }
  double side(int k) const { return k == 0 ? -1.0 : 1.0; }
  // Finger centre offset along x for an opening between the inner faces.
  double finger_x(int k, double opening_m) const {
    return side(k) * (opening_m / 2 + config.gripper.finger_thickness_m / 2);
  }
  bool IsHand(const btCollisionObject* b) const {
    return b == palm.get() || b == fingers[0].get() || b == fingers[1].get();
  }
  // A teleport: Bullet derives a kinematic body's velocity from its previous (interpolation)
  // transform, so that is reset too, or the next step would fling the palm across the jump.
  void TeleportPalm(const Eigen::Isometry3d& X_WG_new) {
    X_WG = X_WG_new;
    const btTransform X_WP = ToBt(X_WG * X_GP);
    palm_motion->setWorldTransform(X_WP);
    palm->setWorldTransform(X_WP);
    palm->setInterpolationWorldTransform(X_WP);
    palm->setLinearVelocity(btVector3(0, 0, 0));
    palm->setAngularVelocity(btVector3(0, 0, 0));
  }
};

ParallelJawHand::ParallelJawHand(PhysicsWorld& world, HandConfig config)
    : impl_(std::make_unique<Impl>()) {
  GRASPD_CHECK_MSG(!ValidateHandConfig(config), "HandConfig not validated");
  Impl& h = *impl_;
  h.world = &world.impl();
  h.config = config;
  const Gripper& g = config.gripper;
  const double margin = h.world->config.collision_margin_m;
  const double friction = HandAndStaticFriction(h.world->config);
  const double palm_depth = std::max(config.palm_depth_m, 0.002);
  h.X_GP.translation() = Eigen::Vector3d(0, 0, -g.finger_depth_m - palm_depth / 2);
  h.palm_shape = std::make_unique<btBoxShape>(
      btVector3(g.max_opening_m / 2 + g.finger_thickness_m, g.finger_width_m / 2, palm_depth / 2));
  h.palm_shape->setMargin(margin);
  // Face contacts by polyhedral clipping (both shapes polyhedral) instead of GJK's single point
  // per step, which let the squeezed object chatter between the fingers and slip.
  h.palm_shape->initializePolyhedralFeatures();
  h.palm_motion = std::make_unique<btDefaultMotionState>(ToBt(h.X_GP));
  btRigidBody::btRigidBodyConstructionInfo palm_info(0.0, h.palm_motion.get(), h.palm_shape.get());
  palm_info.m_friction = friction;
  h.palm = std::make_unique<btRigidBody>(palm_info);
  h.palm->setCollisionFlags(h.palm->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  h.palm->setActivationState(DISABLE_DEACTIVATION);
  h.palm->setUserIndex(-3);
  h.world->world->addRigidBody(h.palm.get(), kGroupHand, kGroupStatic | kGroupObject);

  h.finger_shape = std::make_unique<btBoxShape>(
      btVector3(g.finger_thickness_m / 2, g.finger_width_m / 2, g.finger_depth_m / 2));
  h.finger_shape->setMargin(margin);
  h.finger_shape->initializePolyhedralFeatures();
  btVector3 inertia;
  h.finger_shape->calculateLocalInertia(config.finger_mass_kg, inertia);
  // A real finger is guided by the gripper's rigid linkage. An iterative solver holds a light
  // finger's orientation only loosely (a 50 g finger tilted 2 degrees under the 40 N squeeze and
  // let a held box slip), so the finger turns like the hand it is built into: 1000x the inertia.
  inertia *= 1000.0;
  for (int k = 0; k < 2; ++k) {
    btRigidBody::btRigidBodyConstructionInfo info(config.finger_mass_kg, nullptr,
                                                  h.finger_shape.get(), inertia);
    info.m_friction = friction;
    info.m_startWorldTransform.setOrigin(
        btVector3(h.finger_x(k, g.max_opening_m), 0, h.finger_z()));
    h.fingers[k] = std::make_unique<btRigidBody>(info);
    h.fingers[k]->setFlags(h.fingers[k]->getFlags() |
                           BT_DISABLE_WORLD_GRAVITY);  // the arm holds it
    h.fingers[k]->setActivationState(DISABLE_DEACTIVATION);
    h.fingers[k]->setUserIndex(-3);
    h.world->world->addRigidBody(h.fingers[k].get(), kGroupHand, kGroupStatic | kGroupObject);
    h.fingers[k]->setGravity(btVector3(0, 0, 0));
    // Slider axis = the joint frame's x = G's closing axis; frame A at the finger's height.
    btTransform frame_in_palm = btTransform::getIdentity();
    frame_in_palm.setOrigin(btVector3(0, 0, h.finger_z() - h.X_GP.translation().z()));
    h.joints[k] = std::make_unique<btSliderConstraint>(*h.palm, *h.fingers[k], frame_in_palm,
                                                       btTransform::getIdentity(), true);
    const double narrow = h.finger_x(k, g.min_opening_m), wide = h.finger_x(k, g.max_opening_m);
    h.joints[k]->setLowerLinLimit(std::min(narrow, wide));
    h.joints[k]->setUpperLinLimit(std::max(narrow, wide));
    h.joints[k]->setLowerAngLimit(0);
    h.joints[k]->setUpperAngLimit(0);
    h.joints[k]->setPoweredLinMotor(false);
    h.world->world->addConstraint(h.joints[k].get(), true);
  }
  Place(Eigen::Isometry3d::Identity(), g.max_opening_m);
}

ParallelJawHand::~ParallelJawHand() {
  Impl& h = *impl_;
  for (int k = 0; k < 2; ++k) {
    h.world->world->removeConstraint(h.joints[k].get());
    h.world->world->removeRigidBody(h.fingers[k].get());
  }
  h.world->world->removeRigidBody(h.palm.get());
}

void ParallelJawHand::Place(const Eigen::Isometry3d& X_WG, double opening_m) {
  Impl& h = *impl_;
  const Gripper& g = h.config.gripper;
  const double opening = std::clamp(opening_m, g.min_opening_m, g.max_opening_m);
  h.TeleportPalm(X_WG);
  for (int k = 0; k < 2; ++k) {
    Eigen::Isometry3d X_GF = Eigen::Isometry3d::Identity();
    X_GF.translation() = Eigen::Vector3d(h.finger_x(k, opening), 0, h.finger_z());
    const btTransform X_WF = ToBt(X_WG * X_GF);
    h.fingers[k]->setWorldTransform(X_WF);
    h.fingers[k]->setInterpolationWorldTransform(X_WF);
    h.fingers[k]->setLinearVelocity(btVector3(0, 0, 0));
    h.fingers[k]->setAngularVelocity(btVector3(0, 0, 0));
    h.fingers[k]->clearForces();
    h.joints[k]->setPoweredLinMotor(false);
  }
}

HandContacts ParallelJawHand::Contacts() {
  Impl& h = *impl_;
  h.world->DetectCollisions();
  HandContacts out;
  btDispatcher* dispatcher = h.world->dispatcher.get();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    if (!h.IsHand(a)) std::swap(a, b);
    if (!h.IsHand(a) || h.IsHand(b)) continue;
    bool touching = false;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      touching = touching || manifold->getContactPoint(p).getDistance() < 0;
    }
    if (!touching) continue;
    const int handle = h.world->HandleOf(b);
    if (handle >= 0) {
      out.objects.push_back(handle);
    } else {
      out.table_or_static = true;
    }
  }
  std::sort(out.objects.begin(), out.objects.end());
  out.objects.erase(std::unique(out.objects.begin(), out.objects.end()), out.objects.end());
  return out;
}

double ParallelJawHand::OpeningM() const {
  const Impl& h = *impl_;
  const Eigen::Vector3d x_W = h.X_WG.linear().col(0);
  const double gap_between_centres = x_W.dot(FromBt(h.fingers[1]->getWorldTransform().getOrigin()) -
                                             FromBt(h.fingers[0]->getWorldTransform().getOrigin()));
  return gap_between_centres - h.config.gripper.finger_thickness_m;
}

double ParallelJawHand::Close(double max_s) {
  Impl& h = *impl_;
  const Gripper& g = h.config.gripper;
  for (int k = 0; k < 2; ++k) {
    h.joints[k]->setPoweredLinMotor(true);
    h.joints[k]->setTargetLinMotorVelocity(-h.side(k) * h.config.closing_speed_mps);
    h.joints[k]->setMaxLinMotorForce(g.max_force_n);
  }
  const double dt = h.world->config.step_s;
  const int still_needed = std::max(1, static_cast<int>(std::lround(0.05 / dt)));
  int still = 0;
  double previous = OpeningM();
  for (double t = 0; t < max_s && still < still_needed; t += dt) {
    h.palm_motion->setWorldTransform(ToBt(h.X_WG * h.X_GP));
    h.world->world->stepSimulation(dt, 0, dt);
    h.world->time_s += dt;
    const double now = OpeningM();
    still = std::abs(now - previous) < 1e-3 * dt * 10 ? still + 1 : 0;  // < 1 cm/s
    previous = now;
    if (now <= g.min_opening_m + 5e-4) break;
  }
  return OpeningM();
}

void ParallelJawHand::MoveBy(const Eigen::Vector3d& delta_W, double speed_mps) {
  Impl& h = *impl_;
  GRASPD_CHECK(speed_mps > 0);
  const double dt = h.world->config.step_s;
  const int steps = std::max(1, static_cast<int>(std::ceil(delta_W.norm() / (speed_mps * dt))));
  const Eigen::Isometry3d start = h.X_WG;
  for (int i = 1; i <= steps; ++i) {
    Eigen::Isometry3d X = start;
    X.translation() += delta_W * (static_cast<double>(i) / steps);
    h.X_WG = X;
    h.palm_motion->setWorldTransform(ToBt(X * h.X_GP));  // Bullet reads kinematic poses from here
    h.world->world->stepSimulation(dt, 0, dt);
    h.world->time_s += dt;
  }
}

std::vector<int> ParallelJawHand::ObjectsBetweenFingers() {
  Impl& h = *impl_;
  h.world->DetectCollisions();
  std::vector<int> touching[2];
  btDispatcher* dispatcher = h.world->dispatcher.get();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int k = 0; k < 2; ++k) {
      const btCollisionObject* other = nullptr;
      if (manifold->getBody0() == h.fingers[k].get()) other = manifold->getBody1();
      if (manifold->getBody1() == h.fingers[k].get()) other = manifold->getBody0();
      if (other == nullptr) continue;
      const int handle = h.world->HandleOf(other);
      if (handle < 0) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        if (manifold->getContactPoint(p).getDistance() < 0.002) {
          touching[k].push_back(handle);
          break;
        }
      }
    }
  }
  std::vector<int> both;
  for (int handle : touching[0]) {
    if (std::find(touching[1].begin(), touching[1].end(), handle) != touching[1].end())
      both.push_back(handle);
  }
  std::sort(both.begin(), both.end());
  both.erase(std::unique(both.begin(), both.end()), both.end());
  return both;
}

Eigen::Isometry3d ParallelJawHand::pose() const { return impl_->X_WG; }

}  // namespace graspd::sim
