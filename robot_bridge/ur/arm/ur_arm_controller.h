#pragma once
// ArmController for a Universal Robots arm, composed of the UR drivers:
//   RTDE (state)            a background thread keeps one RtdeClient connected
//                           (reconnecting after a drop) and holds the latest sample;
//   Dashboard (29999)       power on and brake release in EnsureReady;
//   primary / secondary     ExternalControl's control script is sent there;
//   external control        the program connects back; trajectories go over it.
// LatestUrState(): the latest RTDE sample; kFailedPrecondition when none
// arrived in the last state_max_age (RTDE disconnected or silent). State():
// the same sample as an ArmState (ToArmState, ur_arm_state.h). EnsureReady: fails with
// "protective stop" while the controller reports one (a person must inspect
// and unlock it) and "safety mode <MODE>" in any mode but NORMAL / REDUCED;
// an arm that is not RUNNING fails "not RUNNING (robot mode <MODE>) ..."
// unless options.power_on, which powers on and releases the brakes (the stop
// flag checked before each) and waits for RUNNING over RTDE; then (re)starts
// the program when it is not connected. Execute: reads the joints afresh and
// refuses (kInvalidArgument, nothing sent) a trajectory whose first waypoint
// is more than kTrajectoryStartToleranceRad from them or with a segment
// faster than config.caps; a first waypoint at t = 0 is the start itself and
// is not sent, so every point goes out with a duration. Then
// kFailedPrecondition "robot program not connected" before EnsureReady,
// "protective stop" / "safety mode <MODE>" when RTDE shows a mode other than
// NORMAL / REDUCED during the motion, "RTDE state stale ..." when no sample
// arrived for 3 RTDE periods, "connection closed" when a link drops (the next
// EnsureReady reconnects and restarts the program); in each case the motion
// is stopped. kCancelled when `stop` fires or Stop() is called (the arm is
// stopped); kDeadlineExceeded when the motion does not finish within its
// duration + execute_margin.
// Thread safety: State() and Stop() from any thread; EnsureReady and Execute
// from one job thread at a time. Ownership: owns its clients and threads; the
// destructor stops them.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "robot_bridge/motion/arm_controller.h"
#include "robot_bridge/motion/motion_limits.h"
#include "robot_bridge/ur/dashboard/dashboard_client.h"
#include "robot_bridge/ur/external_control/external_control.h"
#include "robot_bridge/ur/rtde/rtde_client.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

struct UrArmControllerConfig {
  std::string name = "ur";
  std::string host = "127.0.0.1";  // the controller
  std::uint16_t rtde_port = 30004;
  std::uint16_t dashboard_port = 29999;
  std::uint16_t primary_port = 30002;  // the secondary interface: scripts without taking over
  double rtde_frequency_hz = 125;
  ExternalControlConfig external_control;
  std::chrono::milliseconds connect_timeout{1000};  // each connect and Dashboard reply
  std::chrono::milliseconds state_max_age{200};
  std::chrono::milliseconds execute_margin{5000};  // beyond the trajectory's own duration
  // Execute refuses segments faster than these (the cell's caps when the
  // bridge builds the arm; the UR5's own limits by default).
  MotionCaps caps = kUrHardCaps;
};

class UrArmController : public graspd::ArmController {
 public:
  // Binds the external-control ports and starts the RTDE reader (which
  // connects in the background). kInternal when a port is taken,
  // kInvalidArgument for a bad frequency.
  static Result<std::unique_ptr<UrArmController>> Create(const UrArmControllerConfig& config);
  ~UrArmController() override;
  UrArmController(const UrArmController&) = delete;
  UrArmController& operator=(const UrArmController&) = delete;

  const std::string& name() const override { return config_.name; }
  Result<ArmState> State() override;
  Result<UrState> LatestUrState();
  using ArmController::EnsureReady;
  MaybeError EnsureReady(const ReadyOptions& options, const std::atomic<bool>& stop) override;
  MaybeError Execute(const JointTrajectory& trajectory, const std::atomic<bool>& stop) override;
  void Stop() override;

  // After a person has inspected the cause: Dashboard "close safety popup"
  // and "unlock protective stop", then waits for safety NORMAL over RTDE.
  // Not part of EnsureReady on purpose (the controller enforces the same).
  MaybeError UnlockProtectiveStop(std::chrono::milliseconds timeout);

  ExternalControl& external_control() { return *external_control_; }
  // Controller version from the last RTDE handshake ("" before the first).
  std::string controller_version();

 private:
  explicit UrArmController(const UrArmControllerConfig& config) : config_(config) {}
  void ReadStates();
  // The first sample received after `since` that satisfies `done`, before
  // the deadline (a sample from before `since` may predate a mode change).
  // `stop` set → kCancelled "stopped".
  Result<UrState> WaitForState(const std::function<bool(const UrState&)>& done,
                               std::chrono::steady_clock::time_point since,
                               std::chrono::steady_clock::time_point deadline,
                               const std::string& what,
                               const std::function<bool()>& stop = nullptr);
  // Execute's checks against joints read for the call; nullopt when it may go.
  MaybeError CheckStart(const JointTrajectory& trajectory);
  // Older than this (3 RTDE periods), the latest sample no longer shows the arm.
  std::chrono::steady_clock::duration StaleAfter() const;
  // Runs a Dashboard command, reconnecting once when the link was dropped.
  MaybeError Dashboard(const std::function<MaybeError(DashboardClient&)>& command);
  MaybeError StartProgram(std::chrono::steady_clock::time_point deadline);
  // After the robot ended a motion we did not cancel: "protective stop" when
  // the first RTDE sample after `since` shows one, "connection closed" when a
  // link goes down within a short grace; std::nullopt when neither.
  MaybeError ExplainRobotEnd(std::chrono::steady_clock::time_point since);

  const UrArmControllerConfig config_;
  std::unique_ptr<ExternalControl> external_control_;
  std::unique_ptr<DashboardClient> dashboard_;  // job thread only

  std::mutex mu_;  // guards the fields below
  std::condition_variable sample_arrived_;
  std::optional<UrState> latest_;
  std::chrono::steady_clock::time_point latest_at_;
  bool rtde_connected_ = false;
  std::string controller_version_;
  std::shared_ptr<RtdeClient> rtde_;  // the reader's current client, for Shutdown
  bool stopping_ = false;

  std::atomic<bool> stop_requested_{false};
  std::thread reader_;
};

}  // namespace graspd::ur
