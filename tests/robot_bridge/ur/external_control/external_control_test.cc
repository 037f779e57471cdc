#include "robot_bridge/ur/external_control/external_control.h"

#include <gtest/gtest.h>

#include "robot_bridge/ur/external_control/control_script.h"

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

ExternalControlConfig EphemeralConfig() {
  ExternalControlConfig config;
  config.reverse_port = config.trajectory_port = config.script_command_port = 0;
  return config;
}

TEST(ExternalControlDeathTest, ZeroWatchdogIsABug) {
  ExternalControlConfig config = EphemeralConfig();
  config.watchdog = milliseconds(0);
  EXPECT_DEATH((void)ExternalControl::Listen(config), "watchdog must be > 0");
}

TEST(ExternalControlDeathTest, KeepaliveMustBeShorterThanTheWatchdog) {
  ExternalControlConfig config = EphemeralConfig();
  config.keepalive_period = config.watchdog;
  EXPECT_DEATH((void)ExternalControl::Listen(config), "keepalive period");
}

TEST(ExternalControl, ScriptNamesTheBoundPortsAndWatchdog) {
  auto control = ExternalControl::Listen(EphemeralConfig());
  ASSERT_TRUE(control.ok()) << control.error().ToString();
  auto params = ParseControlScript((*control)->ControlScript());
  ASSERT_TRUE(params.has_value() && params->ok());
  EXPECT_EQ((*params)->reverse_port, (*control)->reverse_port());
  EXPECT_EQ((*params)->trajectory_port, (*control)->trajectory_port());
  EXPECT_EQ((*params)->script_command_port, (*control)->script_command_port());
  EXPECT_NE((*control)->reverse_port(), 0);
  EXPECT_EQ((*params)->read_timeout_ms, 100);
}

TEST(ExternalControl, WithoutTheRobotProgramNothingIsSent) {
  auto control = ExternalControl::Listen(EphemeralConfig());
  ASSERT_TRUE(control.ok());
  EXPECT_FALSE((*control)->robot_connected());
  EXPECT_EQ((*control)->WaitForRobot(milliseconds(20))->code, ErrorCode::kDeadlineExceeded);
  JointTrajectory trajectory(1);
  trajectory[0].time_from_start_s = 1;
  std::atomic<bool> stop{false};
  auto result = (*control)->ExecuteTrajectory(trajectory, stop, milliseconds(100));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(result.error().message, "robot program not connected");
  EXPECT_EQ((*control)->SetPayload(1.0, {0, 0, 0.05})->code, ErrorCode::kFailedPrecondition);
}

TEST(ExternalControl, BadTrajectoryIsRefusedBeforeAnythingIsSent) {
  auto control = ExternalControl::Listen(EphemeralConfig());
  ASSERT_TRUE(control.ok());
  std::atomic<bool> stop{false};
  auto result = (*control)->ExecuteTrajectory({}, stop, milliseconds(100));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kInvalidArgument);
}

TEST(ExternalControl, UnsafeReachableHostIsRefused) {
  ExternalControlConfig config = EphemeralConfig();
  config.robot_reachable_host = "1.2.3.4\"\nhalt";
  auto control = ExternalControl::Listen(config);
  ASSERT_FALSE(control.ok());
  EXPECT_EQ(control.error().field, "robot_reachable_host");
}

}  // namespace
}  // namespace graspd::ur
