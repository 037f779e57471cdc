#include "robot_bridge/motion/pick_sequence.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace graspd {

namespace {

using ProgressFn = std::function<void(const PickProgressEvent&)>;

// Closed to within this of the gripper's minimum width means the fingers met
// nothing, whatever the grip flag says.
constexpr double kEmptyWidthMarginM = 0.001;

Error Stopped() { return Error{ErrorCode::kCancelled, "", "stopped"}; }

void Report(const ProgressFn& progress, PickStage stage, std::size_t index,
            const GripperStatus& gripper, std::string message) {
  if (progress) progress(PickProgressEvent{stage, index, gripper, std::move(message)});
}

MaybeError CheckJob(const PickJobSpec& job) {
  if (job.grasps_W.empty()) return InvalidArgument("grasps_W", "no grasps");
  if (!std::isfinite(job.lift_m) || job.lift_m < 0 || job.lift_m > 1.0) {
    return InvalidArgument("lift_m", "must be within [0, 1] m");
  }
  if (!std::isfinite(job.pregrasp_m) || job.pregrasp_m < 0 || job.pregrasp_m > 0.5) {
    return InvalidArgument("pregrasp_m", "must be within [0, 0.5] m");
  }
  if (!std::isfinite(job.grip_force_n) || job.grip_force_n < 0) {
    return InvalidArgument("grip_force_n", "must be >= 0 (0 = each grasp's force)");
  }
  if (job.place_W) {
    if (MaybeError e = CheckPose(*job.place_W, "place_W")) return e;
  }
  return CheckSpeedRequest(job.speed_scale);
}

}  // namespace

const char* PickStageName(PickStage stage) {
  switch (stage) {
    case PickStage::kAccepted:
      return "ACCEPTED";
    case PickStage::kMoving:
      return "MOVING";
    case PickStage::kGrasped:
      return "GRASPED";
    case PickStage::kMissed:
      return "MISSED";
    case PickStage::kLifted:
      return "LIFTED";
    case PickStage::kPlaced:
      return "PLACED";
    case PickStage::kFailed:
      return "FAILED";
  }
  return "UNKNOWN";
}

PickSequence::PickSequence(ArmController& arm, GripperDriver& gripper,
                           const ArmSafetyConfig& safety)
    : arm_(arm), gripper_(gripper), safety_(safety) {}

MaybeError PickSequence::Move(const JointTrajectory& trajectory, const std::atomic<bool>& stop) {
  if (stop.load()) return Stopped();
  motion_sent_ = true;
  MaybeError e = arm_.Execute(trajectory, stop);
  if (!e && stop.load()) return Stopped();
  return e;
}

Result<bool> PickSequence::Execute(std::size_t index, const PickPlan& plan,
                                   const ProgressFn& progress, const std::atomic<bool>& stop) {
  const GripperRange& range = gripper_.range();
  if (stop.load()) return Stopped();
  Result<GripperStatus> opened = gripper_.MoveTo(plan.opening_m, plan.force_n, kGripperTimeout);
  if (!opened.ok()) return opened.error();
  Report(progress, PickStage::kMoving, index, *opened, "to the pre-grasp");
  if (MaybeError e = Move(plan.to_pregrasp, stop)) return *e;
  if (MaybeError e = Move(plan.approach, stop)) return *e;
  if (stop.load()) return Stopped();

  Result<GripperStatus> closed = gripper_.MoveTo(range.min_width_m, plan.force_n, kGripperTimeout);
  if (!closed.ok()) return closed.error();
  const bool held =
      closed->grip_detected && closed->width_m > range.min_width_m + kEmptyWidthMarginM;
  if (!held) {
    Report(progress, PickStage::kMissed, index, *closed,
           closed->grip_detected ? "closed to the minimum width" : "no grip detected");
    if (stop.load()) return Stopped();
    Result<GripperStatus> reopened = gripper_.MoveTo(plan.opening_m, plan.force_n, kGripperTimeout);
    if (!reopened.ok()) return reopened.error();
    if (MaybeError e = Move(plan.retreat, stop)) return *e;
    return false;
  }
  Report(progress, PickStage::kGrasped, index, *closed, "grip detected");

  if (MaybeError e = Move(plan.lift, stop)) return *e;
  Result<GripperStatus> lifted = gripper_.ReadStatus();
  if (!lifted.ok()) return lifted.error();
  if (!lifted->grip_detected) {
    return Error{ErrorCode::kFailedPrecondition, "", "object lost during the lift"};
  }
  Report(progress, PickStage::kLifted, index, *lifted, "lifted");
  if (!plan.place) return true;

  if (MaybeError e = Move(plan.to_above_place, stop)) return *e;
  if (MaybeError e = Move(plan.place_down, stop)) return *e;
  if (stop.load()) return Stopped();
  Result<GripperStatus> released = gripper_.MoveTo(plan.opening_m, plan.force_n, kGripperTimeout);
  if (!released.ok()) return released.error();
  if (MaybeError e = Move(plan.place_up, stop)) return *e;
  Report(progress, PickStage::kPlaced, index, *released, "placed");
  return true;
}

MaybeError PickSequence::Run(const PickJobSpec& job, const ProgressFn& progress,
                             const std::atomic<bool>& stop) {
  std::size_t index = 0;
  motion_sent_ = false;
  auto fail = [&](Error error) -> MaybeError {
    if (error.code == ErrorCode::kCancelled) arm_.Stop();
    Report(progress, PickStage::kFailed, index, GripperStatus{}, error.ToString());
    return error;
  };
  if (MaybeError e = CheckArmSafetyConfig(safety_)) {
    e->field = "safety." + e->field;
    return fail(*e);
  }
  if (MaybeError e = CheckJob(job)) return fail(*e);

  std::string reasons;
  bool any_attempted = false;
  for (index = 0; index < job.grasps_W.size(); ++index) {
    if (stop.load()) return fail(Stopped());
    Result<ArmState> state = arm_.State();
    if (!state.ok()) return fail(state.error());
    const std::string field = "grasps_W[" + std::to_string(index) + "]";
    Result<PickPlan> plan =
        PlanPick(job, job.grasps_W[index], state->actual_q, safety_, gripper_.range());
    if (!plan.ok()) {
      reasons += (reasons.empty() ? "" : "; ") + field + ": " + plan.error().ToString();
      continue;
    }
    if (!any_attempted) {
      Report(progress, PickStage::kAccepted, index, GripperStatus{},
             "every segment passed the safety checks");
    }
    any_attempted = true;
    Result<bool> done = Execute(index, *plan, progress, stop);
    if (!done.ok()) return fail(done.error());
    if (*done) return std::nullopt;
    reasons += (reasons.empty() ? "" : "; ") + field + ": missed";
  }
  index = job.grasps_W.size() - 1;
  if (!any_attempted) return fail(InvalidArgument("grasps_W", "no safe grasp: " + reasons));
  return fail(Error{ErrorCode::kFailedPrecondition, "grasps_W", "no grasp held: " + reasons});
}

}  // namespace graspd
