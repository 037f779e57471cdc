#pragma once
// The whole motion of one pick attempt, planned and checked before anything
// moves (robot_bridge/motion/pick_sequence.h runs it): a joint move from the
// current joints to the pre-grasp, the straight approach, its reverse (the
// retreat after a miss), the straight lift, and with a place pose: a joint
// move above it, straight down and back up. Every segment has passed
// CheckTrajectory from the joints the previous one ends at (CheckPickPlan),
// with the gripper's parts and, while held, the object's box. Frames: cell W;
// the grasp pose X_WG is the tool target (tool axes as the grasp frame's).
// Pure, thread-safe.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/grasp/grasp.h"
#include "robot_bridge/grippers/gripper_driver.h"
#include "robot_bridge/motion/joint_trajectory.h"
#include "robot_bridge/motion/motion_limits.h"

namespace graspd {

struct PickJobSpec {
  std::vector<Grasp> grasps_W;  // cell frame (Grasp::X_FG read as X_WG), ranked best first
  std::optional<Pose> place_W;  // the tool pose X_WT at release
  // The object's box in the cell frame (X_FB read as X_WB), for the grasps of
  // object object_box_id: from the grasp on it moves with the tool and is
  // checked with it (lift, move to the place, down to the place).
  std::optional<OrientedBox> object_box_W;
  std::uint32_t object_box_id = 0;
  double lift_m = 0.10;      // [0, 1] m along +W z (against gravity), also above the place
  double pregrasp_m = 0.08;  // [0, 0.5] m along the grasp's -z (back from the approach)
  double speed_scale = 0.5;  // of the caps, (0, 1]
  double grip_force_n = 0;   // 0 = each grasp's force_n; clamped to the gripper range
};

struct PickPlan {
  double opening_m = 0;  // the grasp's opening clamped to the gripper (its max when unset)
  double force_n = 0;    // the grip force clamped to the gripper
  JointTrajectory to_pregrasp, approach, retreat, lift;
  bool place = false;
  JointTrajectory to_above_place, place_down, place_up;
};

// The whole plan in the order it runs: every segment passes CheckTrajectory
// (with `safety`, and while the object is held with `held` as one more tool
// part) from the joints the previous one ends at, the first from q_now
// (within kTrajectoryStartToleranceRad); the retreat and the lift both start
// where the approach ends. INVALID_ARGUMENT naming the segment's waypoint
// ("approach[0].q[2]": "starts 0.0100 rad away from the arm's current joints").
MaybeError CheckPickPlan(const PickPlan& plan, const JointVector& q_now,
                         const ArmSafetyConfig& safety, const std::optional<ToolPart>& held);

// The held object as a tool part: `box_W` seen from the tool at the grasp X_WG.
ToolPart HeldObjectPart(const OrientedBox& box_W, const Pose& X_WG);

// Tries the pre-grasp's IK solutions nearest q_now first, and the grasp turned
// by π about its approach (the same grasp for a parallel jaw), until every
// segment passes. INVALID_ARGUMENT naming the first failing segment of the
// nearest solution ("approach[31]": "tool centre ... below the table ...",
// "pregrasp": "no inverse kinematics solution within joint limits").
Result<PickPlan> PlanPick(const PickJobSpec& job, const Grasp& grasp, const JointVector& q_now,
                          const ArmSafetyConfig& safety, const GripperRange& gripper);

}  // namespace graspd
