#pragma once
// Executes one parallel-jaw grasp in a PhysicsWorld, by the protocol of VGN (Breyer et al., CoRL
// 2020) and GIGA (Jiang et al., RSS 2021), as issue 17 fixes it:
//   1. the hand, open to the grasp's opening, at the pre-grasp pose 5 cm back along the grasp's -z;
//      any contact there fails kCollisionAtPreGrasp;
//   2. approach along +z in steps of at most 2 mm, checking contact after each; a contact before
//      the grasp pose fails kCollisionOnApproach;
//   3. close with the rated force; no object against both fingers, or fingers fully closed, fails
//      kNothingBetweenFingers;
//   4. lift 10 cm at 0.1 m/s (straight up for side grasps, back along -z for top grasps); the
//      object no longer between the fingers fails kSlippedDuringLift;
//   5. hold 1 s; the object gone fails kDroppedDuringHold;
//   6. success when exactly the intended object (the one nearest the grasp centre at the grasp
//      pose) is between the fingers and the fingers are not fully closed; any other object held
//      or lifted fails kAnotherObjectLifted.
// The hand is removed afterwards; a lifted object stays where it is (the caller removes it).
// Frames: X_WG in the world frame W of PhysicsWorld. Not thread-safe.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "core/grasp/grasp.h"
#include "sim/physics/parallel_jaw_hand.h"
#include "sim/physics/physics_world.h"

namespace graspd::sim {

enum class GraspOutcome {
  kSuccess,
  kCollisionAtPreGrasp,
  kCollisionOnApproach,
  kNothingBetweenFingers,
  kSlippedDuringLift,
  kDroppedDuringHold,
  kAnotherObjectLifted,
};

// "success", "collision at pre-grasp", "collision on approach", "nothing between the fingers",
// "slipped during lift", "dropped during hold", "another object lifted".
const char* GraspOutcomeName(GraspOutcome outcome);

struct ExecutionProtocol {
  double pregrasp_distance_m = 0.05;
  double approach_step_m = 0.002;
  double lift_distance_m = 0.10;
  double lift_speed_mps = 0.10;
  double hold_s = 1.0;
  double max_close_s = 2.0;
  // Fully closed: within this of the narrowest stroke.
  double fully_closed_tolerance_m = 0.001;
};

struct GraspExecution {
  GraspOutcome outcome = GraspOutcome::kSuccess;
  int held_object = -1;      // the handle between the fingers at the end (success: the lifted one)
  int intended_object = -1;  // nearest to the grasp centre at the grasp pose; -1 = none near
  double closed_opening_m = 0.0;
  double simulated_s = 0.0;
  bool top_grasp = true;  // which lift direction was used
};

// `approach` decides the lift direction (kTop: back along -z; kSide: straight up).
GraspExecution ExecuteGrasp(PhysicsWorld& world, const HandConfig& hand,
                            const Eigen::Isometry3d& X_WG, double opening_m, ApproachKind approach,
                            const ExecutionProtocol& protocol = {});

}  // namespace graspd::sim
