#pragma once
// A free-floating parallel-jaw hand in a PhysicsWorld, built from the gripper description graspd
// plans with (core/grasp/gripper.h; default an OnRobot RG2). Geometry in the grasp frame G of
// core/grasp/grasp.h (+z approach, +x closing, origin midway between the fingertips), as the
// planners model it (core/antipodal/hand_evaluator.h): fingers z in [-finger_depth, 0],
// |y| <= finger_width / 2, inner faces at x = -/+ opening / 2, finger_thickness outward; a palm
// behind them, z in [-finger_depth - palm_depth, -finger_depth), spanning the widest stroke.
// The palm is a kinematic body (the arm: it moves where it is told); each finger is a dynamic body
// on a prismatic joint (btSliderConstraint) to the palm whose motor pushes with at most the rated
// force, so fingers stop on contact instead of passing through. Not thread-safe; the world must
// outlive the hand.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "core/grasp/gripper.h"
#include "sim/physics/physics_world.h"

namespace graspd::sim {

struct HandConfig {
  Gripper gripper;             // stroke, finger size, rated force
  double palm_depth_m = 0.02;  // as the antipodal sampler's default palm
  double finger_mass_kg = 0.05;
  double closing_speed_mps = 0.05;  // per finger; an RG2 closes its 110 mm in about 1 s
};

MaybeError ValidateHandConfig(const HandConfig& config);

// Bodies the hand touches, from one collision pass.
struct HandContacts {
  std::vector<int> objects;  // object handles, sorted, unique
  bool table_or_static = false;
  bool any() const { return table_or_static || !objects.empty(); }
};

class ParallelJawHand {
 public:
  ParallelJawHand(PhysicsWorld& world, HandConfig config);  // precondition: config validated
  ~ParallelJawHand();
  ParallelJawHand(const ParallelJawHand&) = delete;
  ParallelJawHand& operator=(const ParallelJawHand&) = delete;

  // Puts the hand at X_WG with its fingers `opening_m` apart (clamped to the stroke), at rest.
  // Used only where the protocol checks for contact before moving on, never into contact.
  void Place(const Eigen::Isometry3d& X_WG, double opening_m);
  // What the hand's bodies overlap now (distance below zero).
  HandContacts Contacts();
  // Closes with the rated force until the fingers stop or reach the narrowest stroke; simulates
  // the world meanwhile (at most max_s). Returns the opening reached, metres.
  double Close(double max_s = 2.0);
  // Moves the palm by `delta_W` at `speed_mps` (kinematic), simulating the world each step; the
  // fingers keep squeezing with the rated force.
  void MoveBy(const Eigen::Vector3d& delta_W, double speed_mps);
  // The opening between the fingers' inner faces, metres.
  double OpeningM() const;
  // Objects in contact with both fingers.
  std::vector<int> ObjectsBetweenFingers();
  Eigen::Isometry3d pose() const;  // X_WG of the palm's grasp frame

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspd::sim
