#include "robot_bridge/bridge/pick_job_runner.h"

#include <chrono>
#include <optional>

#include "core/arms/arm_selector.h"
#include "robot_bridge/bridge/pick_job_spec.h"
#include "robot_bridge/motion/motion_limits.h"
#include "robot_bridge/motion/pick_sequence.h"

namespace graspd::bridge {
namespace {

constexpr std::chrono::milliseconds kReadyTimeout{15'000};

v1::PickStage ToProtoStage(PickStage stage) {
  switch (stage) {
    case PickStage::kAccepted:
      return v1::PICK_STAGE_ACCEPTED;
    case PickStage::kMoving:
      return v1::PICK_STAGE_MOVING;
    case PickStage::kGrasped:
      return v1::PICK_STAGE_GRASPED;
    case PickStage::kMissed:
      return v1::PICK_STAGE_MISSED;
    case PickStage::kLifted:
      return v1::PICK_STAGE_LIFTED;
    case PickStage::kPlaced:
      return v1::PICK_STAGE_PLACED;
    case PickStage::kFailed:
      return v1::PICK_STAGE_FAILED;
  }
  return v1::PICK_STAGE_FAILED;
}

}  // namespace

void RunPickJob(const v1::PickJob& job, const std::vector<BridgeArm*>& arms, const CellConfig& cell,
                const ProgressSink& report, const std::atomic<bool>& stop) {
  auto send = [&](v1::PickStage stage, const std::string& arm, std::size_t grasp_index,
                  const GripperStatus* gripper, const std::string& message) {
    v1::JobProgress p;
    p.set_job_id(job.job_id());
    p.set_stage(stage);
    p.set_arm(arm);
    p.set_grasp_index(static_cast<std::uint32_t>(grasp_index));
    if (gripper != nullptr) {
      p.set_gripper_width_m(gripper->width_m);
      p.set_grip_detected(gripper->grip_detected);
    }
    p.set_message(message);
    report(p);
  };
  auto fail = [&](const std::string& arm, const std::string& message) {
    send(v1::PICK_STAGE_FAILED, arm, 0, nullptr, message);
  };

  Result<PickJobSpec> spec = ToPickJobSpec(job, cell);
  if (!spec.ok()) return fail("", "refused: " + spec.error().ToString());

  // Pipeline B's choice on every arm as it is now; only the arm about to
  // run the job is readied (and only that one may be powered on, when its
  // cell entry allows it).
  std::vector<ArmDescription> descriptions;
  for (BridgeArm* arm : arms) descriptions.push_back(arm->Describe());
  const ArmChoice choice = ChooseArm(descriptions, spec->grasps_W);
  std::string reasons;
  for (const ArmAttempt& attempt : choice.attempts) {
    if (stop.load()) return fail("", "stopped");
    if (!attempt.reachable) {
      reasons += attempt.arm + ": " + attempt.reason + "; ";
      continue;
    }
    BridgeArm* arm = nullptr;
    for (BridgeArm* candidate : arms) {
      if (candidate->config.name == attempt.arm) arm = candidate;
    }
    if (arm == nullptr) continue;
    const ReadyOptions ready{kReadyTimeout, arm->config.auto_enable};
    if (MaybeError e = arm->arm->EnsureReady(ready, stop)) {
      if (e->code == ErrorCode::kCancelled || stop.load()) return fail(arm->config.name, "stopped");
      // Not ready: nothing moved, so the next arm may still do it.
      reasons += arm->config.name + ": " + e->ToString() + "; ";
      continue;
    }
    if (stop.load()) return fail(arm->config.name, "stopped");
    bool moved = false;
    std::optional<PickProgressEvent> failure;
    PickSequence sequence(*arm->arm, *arm->gripper, arm->safety);
    MaybeError error = sequence.Run(
        *spec,
        [&](const PickProgressEvent& event) {
          if (event.stage == PickStage::kFailed) {
            failure = event;  // reported below, after deciding on a fallback
            return;
          }
          if (event.stage == PickStage::kMoving) moved = true;
          send(ToProtoStage(event.stage), arm->config.name, event.grasp_index, &event.gripper,
               event.message);
        },
        stop);
    if (!error && !failure) return;  // the sequence reported its last stage
    const std::string why =
        error ? error->ToString() : (failure ? failure->message : std::string("failed"));
    if (moved || stop.load()) return fail(arm->config.name, why);
    // Nothing moved: the next arm may still do it (pipeline B's fallback).
    reasons += arm->config.name + ": " + why + "; ";
  }
  fail("", "no arm can pick: " + reasons);
}

}  // namespace graspd::bridge
