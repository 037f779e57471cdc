#include "robot_bridge/ur/arm/ur_arm_state.h"

#include <gtest/gtest.h>

namespace graspd::ur {
namespace {

TEST(UrArmStateTest, EverySafetyModeMapsToItsArmSafety) {
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kNormal), ArmSafety::kNormal);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kReduced), ArmSafety::kReduced);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kProtectiveStop), ArmSafety::kProtectiveStop);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kRecovery), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kSafeguardStop), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kSystemEmergencyStop), ArmSafety::kEmergencyStop);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kRobotEmergencyStop), ArmSafety::kEmergencyStop);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kViolation), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kFault), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kValidateJointId), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kUndefinedSafetyMode), ArmSafety::kOther);
  EXPECT_EQ(ArmSafetyOf(SafetyMode::kAutomaticModeSafeguardStop), ArmSafety::kOther);
  // A value the controller might send beyond the known modes.
  EXPECT_EQ(ArmSafetyOf(static_cast<SafetyMode>(42)), ArmSafety::kOther);
}

TEST(UrArmStateTest, ToArmStateCopiesTheSampleAndNamesTheModes) {
  UrState ur;
  ur.timestamp_s = 12.5;
  ur.actual_q = {0.1, -1.5, 1.5, -1.6, -1.5, 0.2};
  ur.actual_qd = {0.01, 0, 0, 0, 0, -0.02};
  ur.target_q = {0.11, -1.5, 1.5, -1.6, -1.5, 0.2};
  ur.actual_TCP_pose = {0.4, 0.1, 0.3, 0, 3.14, 0};
  ur.robot_mode = RobotMode::kRunning;
  ur.safety_mode = SafetyMode::kProtectiveStop;
  ur.speed_scaling = 0.5;
  ur.program_running = true;

  const ArmState arm = ToArmState(ur);
  EXPECT_EQ(arm.timestamp_s, 12.5);
  EXPECT_EQ(arm.actual_q, ur.actual_q);
  EXPECT_EQ(arm.actual_qd, ur.actual_qd);
  EXPECT_EQ(arm.target_q, ur.target_q);
  EXPECT_EQ(arm.safety, ArmSafety::kProtectiveStop);
  EXPECT_EQ(arm.robot_mode, "RUNNING");
  EXPECT_EQ(arm.safety_mode, "PROTECTIVE_STOP");
  EXPECT_EQ(arm.speed_scaling, 0.5);
  EXPECT_TRUE(arm.program_running);
  EXPECT_TRUE(arm.enabled);
}

TEST(UrArmStateTest, OnlyARunningArmIsEnabled) {
  UrState ur;
  for (RobotMode mode :
       {RobotMode::kPowerOff, RobotMode::kIdle, RobotMode::kBooting, RobotMode::kBackdrive}) {
    ur.robot_mode = mode;
    EXPECT_FALSE(ToArmState(ur).enabled) << RobotModeName(mode);
  }
  ur.robot_mode = RobotMode::kRunning;
  EXPECT_TRUE(ToArmState(ur).enabled);
}

TEST(UrArmStateTest, EveryModeKeepsTheDashboardName) {
  for (int m = 1; m <= 12; ++m) {
    UrState ur;
    ur.safety_mode = static_cast<SafetyMode>(m);
    EXPECT_EQ(ToArmState(ur).safety_mode, SafetyModeName(ur.safety_mode)) << m;
  }
  for (int m = -1; m <= 8; ++m) {
    UrState ur;
    ur.robot_mode = static_cast<RobotMode>(m);
    EXPECT_EQ(ToArmState(ur).robot_mode, RobotModeName(ur.robot_mode)) << m;
  }
}

}  // namespace
}  // namespace graspd::ur
