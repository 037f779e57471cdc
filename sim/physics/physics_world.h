#pragma once
// The benchmark's physics world on Bullet 3 (double precision): a static table whose top is the
// plane z_W = 0 (world frame W: +z up, table centre at the origin), rigid objects built from an
// object set's convex pieces, optional static boxes (the pile's walls), gravity, a fixed step.
// Deterministic: the same calls in the same order give the same trajectories (one solver thread,
// no wall-clock input). Contacts use one friction coefficient everywhere (PhysicsConfig), combined
// as the minimum of the two bodies' values so that a single value means exactly that value.
// Bullet stays inside sim/physics/*.cc (sim/physics/bullet_world.h is internal).
// Not thread-safe: one thread owns a world. Bullet's friction combiner is process-wide; every
// world installs the same one.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/result.h"
#include "sim/objects/object_set.h"

namespace graspd::sim {

struct PhysicsConfig {
  double friction = 0.5;           // mu of every contact (the default)
  bool use_urdf_friction = false;  // objects take their URDF value; table and fingers then
                                   // take the object's (the minimum rule)
  double gravity_mps2 = 9.81;
  double step_s = 1.0 / 240.0;  // fixed step, 240 Hz
  int solver_iterations = 50;
  double table_half_extent_m = 0.5;   // the table is 1 m x 1 m
  double collision_margin_m = 0.001;  // Bullet's default 4 cm would inflate a 2 cm strawberry
  double rest_linear_mps = 0.005;     // "at rest" below these speeds
  double rest_angular_radps = 0.05;
  double fell_below_z_m = -0.05;  // an object whose centre falls below this left the table
};

MaybeError ValidatePhysicsConfig(const PhysicsConfig& config);

class PhysicsWorld {
 public:
  explicit PhysicsWorld(PhysicsConfig config);  // precondition: ValidatePhysicsConfig passed
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Adds a dynamic object with its file frame O at X_WO. Returns its handle (never reused).
  // `model` must outlive the world.
  int AddObject(const ObjectModel& model, const Eigen::Isometry3d& X_WO);
  void RemoveObject(int handle);
  std::vector<int> ObjectHandles() const;  // in insertion order
  const ObjectModel& Model(int handle) const;
  Eigen::Isometry3d ObjectPose(int handle) const;  // X_WO
  // Sets the linear velocity of the object's centre of mass (W, m/s) and wakes it.
  void SetObjectVelocity(int handle, const Eigen::Vector3d& v_W_mps);
  // World-frame axis-aligned bounds of the object's collision pieces (tight: from their vertices).
  void ObjectBounds(int handle, Eigen::Vector3d* min_W, Eigen::Vector3d* max_W) const;

  // A static box (half extents, pose of its centre); returns a handle for RemoveStaticBox.
  int AddStaticBox(const Eigen::Vector3d& half_extents_m, const Eigen::Isometry3d& X_WB);
  void RemoveStaticBox(int handle);

  void Step(int steps = 1);
  double time_s() const;
  bool AtRest() const;
  // Steps until every object is at rest or `max_s` of simulated time passed; removes objects
  // that fell off the table. Returns the simulated seconds it took.
  double Settle(double max_s);
  // Removes the objects whose centre is below fell_below_z_m; returns their handles.
  std::vector<int> RemoveFallenObjects();

  // Deepest interpenetration between two objects after a collision pass, metres (>= 0). The
  // collision hulls are the meshes' pieces shrunk by Bullet's margin, so margin-rounded shapes
  // and meshes coincide and Bullet's distances are the meshes' distances.
  double MaxObjectPenetrationM();
  // True when any part of the object overlaps another object, the table or a static box.
  bool ObjectTouchesAnything(int handle);

  const PhysicsConfig& config() const;

  struct Impl;
  Impl& impl() { return *impl_; }  // for sim/physics internals (the hand)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspd::sim
