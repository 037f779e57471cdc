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

class ArmController {
 public:
  virtual ~ArmController() = default;
  virtual const std::string& name() const = 0;
  // The latest state sample; kFailedPrecondition when none arrived recently.
  virtual Result<ArmState> State() = 0;
  // Power on, release brakes, start the control program and wait until it is
  // connected; a no-op when already ready.
  virtual MaybeError EnsureReady(std::chrono::milliseconds timeout) = 0;
  // Sends the trajectory (already checked by MotionSafety) and blocks until the
  // controller reports it finished; `stop` set → the arm stops, kCancelled.
  virtual MaybeError Execute(const JointTrajectory& trajectory, const std::atomic<bool>& stop) = 0;
  // Stops any motion now (used by emergency stop and by the watchdogs).
  virtual void Stop() = 0;
};

}  // namespace graspd
