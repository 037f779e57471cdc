#pragma once
// One arm as the pick sequence sees it, independent of the controller's
// protocol (robot_bridge/ur implements it for Universal Robots over RTDE,
// Dashboard and external control). Joint space, radians; poses in the arm's
// base frame B, metres. Errors are typed: kFailedPrecondition with the reason
// ("protective stop", "connection closed", "not powered") when the arm cannot
// move, kCancelled when `stop` fired (the arm was stopped), kDeadlineExceeded
// when the motion did not finish in time. Thread safety: State() and Stop()
// may be called from any thread while Execute runs on the job thread.

#include <atomic>
#include <chrono>
#include <string>

#include "core/common/result.h"
#include "robot_bridge/motion/arm_state.h"
#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd {

// What EnsureReady may do to get the arm ready.
struct ReadyOptions {
  std::chrono::milliseconds timeout{15'000};
  // Power on and release the brakes of an arm that is not running (the cell's
  // arms[].auto_enable). false: such an arm is kFailedPrecondition
  // "not RUNNING (robot mode POWER_OFF) ..." and nothing is sent to it.
  bool power_on = false;
};

class ArmController {
 public:
  virtual ~ArmController() = default;
  virtual const std::string& name() const = 0;
  // The latest state sample; kFailedPrecondition when none arrived recently.
  virtual Result<ArmState> State() = 0;
  // Gets the arm ready to execute: (when options.power_on) power on and brake
  // release, then the control program started and connected; a no-op when
  // already ready. `stop` (and Stop()) are checked between the steps: set →
  // kCancelled "stopped" and no further step (a stop after power on leaves the
  // brakes applied).
  virtual MaybeError EnsureReady(const ReadyOptions& options, const std::atomic<bool>& stop) = 0;
  // The same without powering on and with nothing to stop it.
  MaybeError EnsureReady(std::chrono::milliseconds timeout) {
    const std::atomic<bool> never{false};
    return EnsureReady(ReadyOptions{timeout, false}, never);
  }
  // Sends the trajectory (already checked by CheckTrajectory) and blocks until
  // the controller reports it finished; `stop` set → the arm stops,
  // kCancelled. kInvalidArgument, with nothing sent, when its first waypoint
  // is more than kTrajectoryStartToleranceRad from the arm's joints as read
  // for this call, or a segment is faster than the controller's caps.
  virtual MaybeError Execute(const JointTrajectory& trajectory, const std::atomic<bool>& stop) = 0;
  // Stops any motion now (used by emergency stop and by the watchdogs).
  virtual void Stop() = 0;
};

}  // namespace graspd
