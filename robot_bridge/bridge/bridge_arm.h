#pragma once
// One arm of the cell as the bridge drives it: its controller (ArmController),
// its gripper (GripperDriver), and the safety envelope its motions are checked
// against. Owns both drivers. Not thread-safe beyond what ArmController allows
// (State and Stop from any thread; motion from the job thread only).

#include <memory>
#include <string>

#include "core/arms/arm_selector.h"
#include "core/arms/ur5_kinematics.h"
#include "robot_bridge/bridge/cell/cell_config.h"
#include "robot_bridge/grippers/gripper_driver.h"
#include "robot_bridge/motion/arm_controller.h"
#include "robot_bridge/motion/motion_limits.h"

namespace graspd::bridge {

struct BridgeArm {
  ArmCellConfig config;
  std::unique_ptr<ArmController> arm;
  std::unique_ptr<GripperDriver> gripper;
  ArmSafetyConfig safety;  // also holds the arm's kinematics (safety.dh)

  // The flange in the grasp frame: the fingertip centre is tcp_offset_m ahead
  // of the flange along the approach (+z of both).
  Pose X_GF() const;
  // For ChooseArm: base, current hand pose (from the latest joints) and the IK test.
  ArmDescription Describe();
};

// The safety envelope of one arm from the cell file.
ArmSafetyConfig MakeArmSafetyConfig(const ArmCellConfig& arm, const CellConfig& cell);

// A UR arm with its gripper as the cell file describes it (drivers connect lazily).
Result<std::unique_ptr<BridgeArm>> MakeUrBridgeArm(const ArmCellConfig& arm,
                                                   const CellConfig& cell);

}  // namespace graspd::bridge
