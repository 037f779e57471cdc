#pragma once
// The simulated UR5 behind every simulator port (RTDE, primary, Dashboard, the
// external-control program): joints that follow a commanded trajectory at
// finite speed, the controller's robot and safety modes, and fault injection.
// All simulator servers share one instance. Thread-safe: every method locks.
//
// Mode machine (as on a real controller): POWER_OFF --power on--> IDLE
// --brake release--> RUNNING; a protective stop (injected, or a joint limit
// violated) sets safety PROTECTIVE_STOP and halts motion until "unlock
// protective stop"; power off from any mode stops motion.

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>

#include "core/arms/ur5_kinematics.h"
#include "robot_bridge/motion/joint_trajectory.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

struct SimulatedUrArmConfig {
  JointVector initial_q{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};  // rad
  double max_joint_speed_rad_s = 3.14;  // the simulated drives' limit
  RobotMode initial_mode = RobotMode::kPowerOff;
  // Leaving these (the UR5's ranges) while moving triggers a protective stop.
  JointVector min_q{-6.2832, -6.2832, -3.1416, -6.2832, -6.2832, -6.2832};
  JointVector max_q{6.2832, 6.2832, 3.1416, 6.2832, 6.2832, 6.2832};
  // actual_TCP_pose is the flange (tool0, no TCP offset) by forward kinematics.
  UrDhParameters dh = UrDhParameters::Ur5();
};

class SimulatedUrArm {
 public:
  explicit SimulatedUrArm(SimulatedUrArmConfig config = {});

  // Advances the simulation to steady_clock::now(): joints move along the
  // active trajectory (linear interpolation between waypoints, each joint
  // clamped to max_joint_speed), or stay put when there is none.
  void Step();
  UrState Snapshot();  // Steps first; fills actual_TCP_pose

  // Dashboard actions; false with `why` when the mode does not allow it.
  bool PowerOn(std::string* why);
  bool PowerOff();
  bool BrakeRelease(std::string* why);
  bool UnlockProtectiveStop(std::string* why);
  void SetProgramRunning(bool running);
  // The pendant's / Dashboard's "stop": stops motion and asks the running
  // program to end (the external-control program polls program_stops()).
  void StopProgram();
  std::uint64_t program_stops();

  // External-control program: follow `trajectory` from the current joints
  // (replaces any active one); Stop (stopj) brings the joints to rest now.
  // Rejected (false) unless RUNNING with safety NORMAL.
  bool FollowTrajectory(const JointTrajectory& trajectory, std::string* why);
  void StopMotion();
  // True while a trajectory is still being followed.
  bool Moving();
  // The last trajectory finished at its final waypoint (not stopped).
  bool LastTrajectorySucceeded();

  // Fault injection for tests.
  void TriggerProtectiveStop();
  // Only the safety mode RTDE reports changes (motion goes on): a controller
  // whose own stop the bridge must not rely on.
  void ReportSafetyMode(SafetyMode mode);
  // Called (outside the lock, on the Dashboard's thread) after power on /
  // brake release changed the robot mode; tests use it to act between steps.
  void SetModeChangeHook(std::function<void(RobotMode)> hook);

 private:
  void StepLocked(std::chrono::steady_clock::time_point now);

  std::mutex mu_;
  SimulatedUrArmConfig config_;
  UrState state_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_step_;
  JointTrajectory trajectory_;
  JointVector trajectory_origin_{};  // the joints when the trajectory started
  std::chrono::steady_clock::time_point trajectory_start_;
  bool moving_ = false;
  bool last_succeeded_ = false;
  std::uint64_t program_stops_ = 0;
  std::function<void(RobotMode)> mode_hook_;
};

}  // namespace graspd::ur
