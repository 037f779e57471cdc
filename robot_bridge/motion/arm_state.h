#pragma once
// One state sample of an arm as the pick sequence and the bridge see it,
// independent of the controller's protocol (robot_bridge/ur converts the UR
// controller's RTDE sample, ur::UrState, to it). Joint space, radians.

#include <string>

#include "robot_bridge/motion/joint_trajectory.h"

namespace graspd {

// The controller's safety state, vendor-neutral. kOther: any state in which
// the arm must not move that is none of the above (recovery, safeguard stop,
// violation, fault, ...).
enum class ArmSafety {
  kNormal,
  kReduced,  // moving with reduced limits, still able to move
  kProtectiveStop,
  kEmergencyStop,
  kOther,
};

struct ArmState {
  double timestamp_s = 0;   // controller time since boot
  JointVector actual_q{};   // rad
  JointVector actual_qd{};  // rad/s
  JointVector target_q{};   // rad
  ArmSafety safety = ArmSafety::kNormal;
  // The controller's own names of its robot and safety modes, for display
  // ("RUNNING", "PROTECTIVE_STOP" on a UR controller).
  std::string robot_mode;
  std::string safety_mode;
  double speed_scaling = 1.0;    // 0..1
  bool program_running = false;  // the controller runs the program that executes our motions
  // Powered with the brakes released (UR: robot mode RUNNING). An arm that is not
  // cannot move until it is enabled: by the cell's auto_enable, or by a person.
  bool enabled = true;
};

}  // namespace graspd
