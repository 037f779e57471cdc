#pragma once
// The UR controller's state sample (ur::UrState, RTDE) as the vendor-neutral
// ArmState of robot_bridge/motion: joints, speed scaling and program state as
// they are; the robot and safety modes by the Dashboard's names; the safety
// mode as ArmSafety: NORMAL, REDUCED and PROTECTIVE_STOP as themselves,
// SYSTEM_EMERGENCY_STOP and ROBOT_EMERGENCY_STOP as kEmergencyStop, every
// other mode (and any value the controller numbers beyond them) as kOther.

#include "robot_bridge/motion/arm_state.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

ArmSafety ArmSafetyOf(SafetyMode mode);
ArmState ToArmState(const UrState& state);

}  // namespace graspd::ur
