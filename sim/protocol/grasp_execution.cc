#include "sim/protocol/grasp_execution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspd::sim {
namespace {

// The object nearest the grasp centre p_W: per convex piece, the largest signed distance to its
// face planes (0 inside; outside, a lower bound of the true distance, which is enough to tell
// which object the fingers were aimed at); -1 when none is within `reach_m`.
int NearestObject(PhysicsWorld& world, const Eigen::Vector3d& p_W, double reach_m) {
  int best = -1;
  double best_distance = reach_m;
  for (int handle : world.ObjectHandles()) {
    const Eigen::Isometry3d X_WO = world.ObjectPose(handle);
    const Eigen::Vector3d p_O = X_WO.inverse() * p_W;
    const ObjectModel& model = world.Model(handle);
    double distance = std::numeric_limits<double>::infinity();
    for (const TriangleMesh& part : model.collision_parts) {
      // Faces of a V-HACD piece are not reliably wound: each is oriented away from the mean.
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& v : part.vertices) mean += v.cast<double>();
      mean /= static_cast<double>(part.vertices.size());
      double outside = -std::numeric_limits<double>::infinity();
      for (const auto& t : part.triangles) {
        const Eigen::Vector3d a = part.vertices[t[0]].cast<double>();
        const Eigen::Vector3d n =
            (part.vertices[t[1]].cast<double>() - a).cross(part.vertices[t[2]].cast<double>() - a);
        if (n.norm() < 1e-12) continue;
        Eigen::Vector3d unit = n.normalized();
        if (unit.dot(a - mean) < 0) unit = -unit;
        outside = std::max(outside, unit.dot(p_O - a));
      }
      distance = std::min(distance, std::max(outside, 0.0));
    }
    if (distance < best_distance) {
      best_distance = distance;
      best = handle;
    }
  }
  return best;
}

std::vector<double> Heights(PhysicsWorld& world) {
  std::vector<double> z;
  for (int handle : world.ObjectHandles()) z.push_back(world.ObjectPose(handle).translation().z());
  return z;
}

}  // namespace

const char* GraspOutcomeName(GraspOutcome outcome) {
  switch (outcome) {
    case GraspOutcome::kSuccess:
      return "success";
    case GraspOutcome::kCollisionAtPreGrasp:
      return "collision at pre-grasp";
    case GraspOutcome::kCollisionOnApproach:
      return "collision on approach";
    case GraspOutcome::kNothingBetweenFingers:
      return "nothing between the fingers";
    case GraspOutcome::kSlippedDuringLift:
      return "slipped during lift";
    case GraspOutcome::kDroppedDuringHold:
      return "dropped during hold";
    case GraspOutcome::kAnotherObjectLifted:
      return "another object lifted";
  }
  return "unknown";
}

GraspExecution ExecuteGrasp(PhysicsWorld& world, const HandConfig& hand_config,
                            const Eigen::Isometry3d& X_WG, double opening_m, ApproachKind approach,
                            const ExecutionProtocol& protocol) {
  GraspExecution result;
  const double start_s = world.time_s();
  ParallelJawHand hand(world, hand_config);
  const Eigen::Vector3d z_W = X_WG.linear().col(2);
  result.top_grasp = approach == ApproachKind::kTop;
  result.intended_object = NearestObject(world, X_WG.translation(), opening_m / 2 + 0.03);

  Eigen::Isometry3d X_WPre = X_WG;
  X_WPre.translation() -= protocol.pregrasp_distance_m * z_W;
  hand.Place(X_WPre, opening_m);
  if (hand.Contacts().any()) {
    result.outcome = GraspOutcome::kCollisionAtPreGrasp;
    return result;
  }
  const int steps =
      static_cast<int>(std::ceil(protocol.pregrasp_distance_m / protocol.approach_step_m));
  for (int i = 1; i <= steps; ++i) {
    Eigen::Isometry3d X = X_WPre;
    X.translation() += z_W * (protocol.pregrasp_distance_m * i / steps);
    hand.Place(X, opening_m);
    if (hand.Contacts().any()) {
      result.outcome = GraspOutcome::kCollisionOnApproach;
      return result;
    }
  }

  const Gripper& gripper = hand_config.gripper;
  result.closed_opening_m = hand.Close(protocol.max_close_s);
  const auto fully_closed = [&] {
    return hand.OpeningM() <= gripper.min_opening_m + protocol.fully_closed_tolerance_m;
  };
  if (fully_closed() || hand.ObjectsBetweenFingers().empty()) {
    result.outcome = GraspOutcome::kNothingBetweenFingers;
    result.simulated_s = world.time_s() - start_s;
    return result;
  }

  const std::vector<int> handles = world.ObjectHandles();
  const std::vector<double> z_before = Heights(world);
  const Eigen::Vector3d lift_W = result.top_grasp ? Eigen::Vector3d(-protocol.lift_distance_m * z_W)
                                                  : Eigen::Vector3d(0, 0, protocol.lift_distance_m);
  hand.MoveBy(lift_W, protocol.lift_speed_mps);
  if (fully_closed() || hand.ObjectsBetweenFingers().empty()) {
    result.outcome = GraspOutcome::kSlippedDuringLift;
    result.simulated_s = world.time_s() - start_s;
    return result;
  }
  world.Step(static_cast<int>(std::lround(protocol.hold_s / world.config().step_s)));
  const std::vector<int> held = hand.ObjectsBetweenFingers();
  result.simulated_s = world.time_s() - start_s;
  if (fully_closed() || held.empty()) {
    result.outcome = GraspOutcome::kDroppedDuringHold;
    return result;
  }
  // Objects that came up with the hand: risen by at least half the lift.
  const std::vector<double> z_after = Heights(world);
  int lifted = 0;
  for (std::size_t i = 0; i < handles.size(); ++i) {
    if (z_after[i] - z_before[i] > std::max(0.0, lift_W.z()) / 2) ++lifted;
  }
  result.held_object = held.front();
  const bool intended_held = held.size() == 1 && held.front() == result.intended_object;
  result.outcome =
      intended_held && lifted <= 1 ? GraspOutcome::kSuccess : GraspOutcome::kAnotherObjectLifted;
  return result;
}

}  // namespace graspd::sim
