#include "robot_bridge/ur/arm/ur_arm_state.h"

namespace graspd::ur {

ArmSafety ArmSafetyOf(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::kNormal:
      return ArmSafety::kNormal;
    case SafetyMode::kReduced:
      return ArmSafety::kReduced;
    case SafetyMode::kProtectiveStop:
      return ArmSafety::kProtectiveStop;
    case SafetyMode::kSystemEmergencyStop:
    case SafetyMode::kRobotEmergencyStop:
      return ArmSafety::kEmergencyStop;
    default:
      return ArmSafety::kOther;
  }
}

ArmState ToArmState(const UrState& state) {
  ArmState arm;
  arm.timestamp_s = state.timestamp_s;
  arm.actual_q = state.actual_q;
  arm.actual_qd = state.actual_qd;
  arm.target_q = state.target_q;
  arm.safety = ArmSafetyOf(state.safety_mode);
  arm.robot_mode = RobotModeName(state.robot_mode);
  arm.safety_mode = SafetyModeName(state.safety_mode);
  arm.speed_scaling = state.speed_scaling;
  arm.program_running = state.program_running;
  arm.enabled = state.robot_mode == RobotMode::kRunning;
  return arm;
}

}  // namespace graspd::ur
