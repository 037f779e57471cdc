#include "robot_bridge/bridge/bridge_arm.h"

#include "robot_bridge/grippers/gripper_factory.h"
#include "robot_bridge/grippers/gripper_models.h"
#include "robot_bridge/ur/arm/ur_arm_controller.h"

namespace graspd::bridge {

Pose BridgeArm::X_GF() const { return safety.X_FT.inverse(); }

ArmDescription BridgeArm::Describe() {
  UrJointVector q = config.home_q;
  if (Result<ArmState> state = arm->State(); state.ok()) q = state->actual_q;
  ArmDescription d;
  d.name = config.name;
  d.X_WBase = config.X_WBase;
  d.X_WHand = ToolPoseInWorld(safety, q);
  d.reachable = UrReachability(config.X_WBase, X_GF(), safety.joint_limits, safety.dh);
  return d;
}

ArmSafetyConfig MakeArmSafetyConfig(const ArmCellConfig& arm, const CellConfig& cell) {
  ArmSafetyConfig s;
  s.X_WBase = arm.X_WBase;
  s.workspace_W = arm.workspace_W;
  s.table_height_W_m = cell.table_height_m;
  s.table_clearance_m = cell.table_clearance_m;
  s.X_FT = Pose::Identity();
  s.X_FT.translation() = Eigen::Vector3d(0.0, 0.0, arm.tcp_offset_m);
  s.joint_limits.min_q = arm.min_q_rad;
  s.joint_limits.max_q = arm.max_q_rad;
  s.cell_caps = {arm.max_joint_speed_rad_s, arm.max_joint_accel_rad_s2, arm.max_tool_speed_m_s};
  s.dh = arm.model == "ur5e" ? UrDhParameters::Ur5e() : UrDhParameters::Ur5();
  // The gripper's envelope in the tool frame T (z along the approach, the
  // flange at z = -tcp_offset_m): the body from the flange to the finger
  // roots, the fingers at the widest opening with their tips at the tool centre.
  const double finger_length = arm.finger_size_m.z();
  const double body_length = arm.tcp_offset_m - finger_length;
  if (body_length > 0) {
    ToolPart& body = s.tool_parts.emplace_back();
    body.name = "gripper body";
    body.X_TP.translation() = Eigen::Vector3d(0, 0, -arm.tcp_offset_m + body_length / 2);
    body.size_m = Eigen::Vector3d(arm.body_size_m.x(), arm.body_size_m.y(), body_length);
  }
  const Result<GripperRange> range = GripperRangeOf(arm.gripper_type);
  const double half_open = range.ok() ? range->max_width_m / 2 : 0.0;
  for (const double side : {-1.0, 1.0}) {
    ToolPart& finger = s.tool_parts.emplace_back();
    finger.name = "finger";
    finger.X_TP.translation() =
        Eigen::Vector3d(side * (half_open + arm.finger_size_m.x() / 2), 0, -finger_length / 2);
    finger.size_m = arm.finger_size_m;
  }
  return s;
}

Result<std::unique_ptr<BridgeArm>> MakeUrBridgeArm(const ArmCellConfig& arm,
                                                   const CellConfig& cell) {
  // As ValidateCellConfig: a cell built in code must not reach ExternalControl's CHECK.
  if (arm.watchdog_ms <= kKeepalivePeriodMs) {
    return InvalidArgument("external_control.watchdog_ms", "must be above the bridge's " +
                                                               std::to_string(kKeepalivePeriodMs) +
                                                               " ms keepalive period");
  }
  auto bridge_arm = std::make_unique<BridgeArm>();
  bridge_arm->config = arm;
  bridge_arm->safety = MakeArmSafetyConfig(arm, cell);
  if (MaybeError e = CheckArmSafetyConfig(bridge_arm->safety)) return *e;

  GripperDriverConfig gripper;
  gripper.type = arm.gripper_type;
  gripper.host = arm.gripper_host;
  gripper.port = arm.gripper_port;
  Result<std::unique_ptr<GripperDriver>> driver = MakeGripperDriver(gripper);
  if (!driver.ok()) return driver.error();
  bridge_arm->gripper = std::move(driver).value();

  ur::UrArmControllerConfig controller;
  controller.name = arm.name;
  controller.host = arm.controller_host;
  controller.rtde_port = arm.rtde_port;
  controller.dashboard_port = arm.dashboard_port;
  controller.primary_port = arm.script_port;
  controller.external_control.listen_host = arm.listen_host;
  controller.external_control.robot_reachable_host = arm.robot_reachable_host;
  controller.external_control.reverse_port = arm.reverse_port;
  controller.external_control.trajectory_port = arm.trajectory_port;
  controller.external_control.script_command_port = arm.script_command_port;
  controller.external_control.robot_host = arm.controller_host;
  controller.external_control.watchdog = std::chrono::milliseconds(arm.watchdog_ms);
  controller.external_control.keepalive_period = std::chrono::milliseconds(kKeepalivePeriodMs);
  controller.caps = EffectiveCaps(bridge_arm->safety);
  Result<std::unique_ptr<ur::UrArmController>> ur_arm = ur::UrArmController::Create(controller);
  if (!ur_arm.ok()) return ur_arm.error();
  bridge_arm->arm = std::move(ur_arm).value();
  return bridge_arm;
}

}  // namespace graspd::bridge
