#pragma once
// Values of the Universal Robots controller shared by the bridge's clients and
// the simulator: robot and safety modes as the controller numbers them (RTDE
// robot_mode / safety_mode and the Dashboard's words), and one state sample.

#include <cstdint>
#include <string>

#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd::ur {

// RTDE robot_mode (INT32), Dashboard "Robotmode: <NAME>".
enum class RobotMode : std::int32_t {
  kNoController = -1,
  kDisconnected = 0,
  kConfirmSafety = 1,
  kBooting = 2,
  kPowerOff = 3,
  kPowerOn = 4,
  kIdle = 5,
  kBackdrive = 6,
  kRunning = 7,
  kUpdatingFirmware = 8,
};

// RTDE safety_mode / safety_status (INT32), Dashboard "Safetystatus: <NAME>".
enum class SafetyMode : std::int32_t {
  kNormal = 1,
  kReduced = 2,
  kProtectiveStop = 3,
  kRecovery = 4,
  kSafeguardStop = 5,
  kSystemEmergencyStop = 6,
  kRobotEmergencyStop = 7,
  kViolation = 8,
  kFault = 9,
  kValidateJointId = 10,
  kUndefinedSafetyMode = 11,
  kAutomaticModeSafeguardStop = 12,
};

// The Dashboard's upper-case names ("RUNNING", "PROTECTIVE_STOP", ...).
const char* RobotModeName(RobotMode mode);
const char* SafetyModeName(SafetyMode mode);

// One controller state sample (what the RTDE output recipe carries).
struct UrState {
  double timestamp_s = 0;                   // controller time since boot
  JointVector actual_q{};                   // rad
  JointVector actual_qd{};                  // rad/s
  JointVector target_q{};                   // rad
  std::array<double, 6> actual_TCP_pose{};  // x, y, z (m), rx, ry, rz (axis-angle, rad), base frame
  RobotMode robot_mode = RobotMode::kPowerOff;
  SafetyMode safety_mode = SafetyMode::kNormal;
  double speed_scaling = 1.0;    // 0..1
  bool program_running = false;  // the external-control program is connected and running
};

}  // namespace graspd::ur
