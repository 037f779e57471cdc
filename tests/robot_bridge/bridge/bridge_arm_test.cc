// MakeUrBridgeArm: the safety envelope and controller settings a cell entry
// turns into (no controller needed: the drivers connect lazily).
#include "robot_bridge/bridge/bridge_arm.h"

#include <gtest/gtest.h>

#include <string>

namespace graspd::bridge {
namespace {

ArmCellConfig EphemeralArm() {
  ArmCellConfig arm;
  arm.name = std::string("a");
  arm.reverse_port = arm.trajectory_port = arm.script_command_port = 0;
  return arm;
}

// Finding 10: a watchdog not above the 20 ms keepalive was a CHECK abort in
// ExternalControl::Listen; a cell built in code gets the config error too.
TEST(MakeUrBridgeArmTest, AWatchdogNotAboveTheKeepaliveIsAnErrorNotAnAbort) {
  ArmCellConfig arm = EphemeralArm();
  arm.watchdog_ms = 20;
  auto made = MakeUrBridgeArm(arm, CellConfig{});
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(made.error().field, "external_control.watchdog_ms");
}

// Finding 12: the envelope holds the gripper body and both fingers at the
// widest opening, and the cell's joint limits.
TEST(MakeArmSafetyConfigTest, TheGripperEnvelopeAndTheCellsJointLimitsAreChecked) {
  ArmCellConfig arm = EphemeralArm();
  arm.max_q_rad[1] = 0.5;
  const ArmSafetyConfig safety = MakeArmSafetyConfig(arm, CellConfig{});
  EXPECT_DOUBLE_EQ(safety.joint_limits.max_q[1], 0.5);
  ASSERT_EQ(safety.tool_parts.size(), 3u);
  EXPECT_EQ(safety.tool_parts[0].name, "gripper body");
  EXPECT_NEAR(safety.tool_parts[0].size_m.z(), arm.tcp_offset_m - arm.finger_size_m.z(), 1e-12);
  // RG6: 160 mm at the widest; the fingers' inner faces there.
  EXPECT_NEAR(safety.tool_parts[1].X_TP.translation().x(), -(0.08 + 0.01), 1e-12);
  EXPECT_NEAR(safety.tool_parts[2].X_TP.translation().x(), 0.08 + 0.01, 1e-12);
  EXPECT_EQ(CheckArmSafetyConfig(safety), std::nullopt);
}

}  // namespace
}  // namespace graspd::bridge
