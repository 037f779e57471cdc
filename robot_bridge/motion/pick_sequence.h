#pragma once
// One pick on one arm (docs/architecture.md, robot_bridge/): for each grasp in rank order, plan the
// whole motion from the arm's current joints and check every segment
// (PlanPick, robot_bridge/motion/pick_plan.h) BEFORE anything moves; an
// unsafe or unreachable grasp is skipped without sending anything. The first
// grasp whose plan passes is reported kAccepted (once per Run). Then: open to
// the grasp's opening, move to the pre-grasp (kMoving), approach, close at the
// grip force (kGrasped when the gripper reports an object, else kMissed: open,
// retreat along the approach, next grasp), lift (kLifted), place and open
// (kPlaced). Frames and offsets: see PickJobSpec.
// Errors (returned, and reported as kFailed with the same message): an arm or
// gripper error as it came (no retry), kCancelled "stopped" when `stop` fires
// (Stop() is called on the arm), INVALID_ARGUMENT for a bad job or no safe
// grasp (each grasp's reason), kFailedPrecondition "no grasp held" when every
// attempt missed. Blocking; one Run at a time per instance; the arm and
// gripper must outlive it. Never calls EnsureReady.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/grasp/grasp.h"
#include "robot_bridge/grippers/gripper_driver.h"
#include "robot_bridge/motion/arm_controller.h"
#include "robot_bridge/motion/motion_limits.h"
#include "robot_bridge/motion/pick_plan.h"

namespace graspd {

enum class PickStage { kAccepted, kMoving, kGrasped, kMissed, kLifted, kPlaced, kFailed };
const char* PickStageName(PickStage stage);

struct PickProgressEvent {
  PickStage stage = PickStage::kAccepted;
  std::size_t grasp_index = 0;
  GripperStatus gripper;
  std::string message;
};

// Gripper calls wait at most this long.
inline constexpr std::chrono::milliseconds kGripperTimeout{5000};

class PickSequence {
 public:
  PickSequence(ArmController& arm, GripperDriver& gripper, const ArmSafetyConfig& safety);

  MaybeError Run(const PickJobSpec& job,
                 const std::function<void(const PickProgressEvent&)>& progress,
                 const std::atomic<bool>& stop);
  // Whether the last Run sent any trajectory to the arm (false: the arm did
  // not move, so another arm may try the same job, docs/architecture.md, Pipeline B).
  bool motion_sent() const { return motion_sent_; }

 private:
  // One grasp attempt; true when the object is held after the lift (and placed).
  Result<bool> Execute(std::size_t index, const PickPlan& plan,
                       const std::function<void(const PickProgressEvent&)>& progress,
                       const std::atomic<bool>& stop);
  MaybeError Move(const JointTrajectory& trajectory, const std::atomic<bool>& stop);

  ArmController& arm_;
  GripperDriver& gripper_;
  ArmSafetyConfig safety_;
  bool motion_sent_ = false;
};

}  // namespace graspd
