// ExternalControl (the bridge side) against ExternalControlProgram (the
// simulated robot running our program) over real loopback sockets.
#include "robot_bridge/sim/controller/external_control_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "robot_bridge/ur/external_control/external_control.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class ExternalControlProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SimulatedUrArmConfig arm_config;
    arm_config.initial_mode = RobotMode::kRunning;
    arm_ = std::make_unique<SimulatedUrArm>(arm_config);
    ExternalControlConfig config;
    config.reverse_port = config.trajectory_port = config.script_command_port = 0;
    config.watchdog = Watchdog();
    auto control = ExternalControl::Listen(config);
    ASSERT_TRUE(control.ok()) << control.error().ToString();
    control_ = std::move(control).value();
    auto params = ParseControlScript(control_->ControlScript());
    ASSERT_TRUE(params.has_value() && params->ok());
    program_ = ExternalControlProgram::Start(*arm_, params->value());
    ASSERT_FALSE(control_->WaitForRobot(milliseconds(5000))) << program_->end_reason();
  }
  void TearDown() override {
    program_.reset();
    control_.reset();
  }
  // Only the watchdog test runs with the real 100 ms: elsewhere the watchdog is not under test, and
  // a loaded (or sanitized, several times slower) host's scheduling stall must not end the program.
  virtual milliseconds Watchdog() const { return milliseconds(1000); }

  // A move of joint 0 by `delta` rad through a midpoint, arriving at `duration_s`.
  JointTrajectory MoveJoint0(double delta, double duration_s) {
    const JointVector start = arm_->Snapshot().actual_q;
    JointTrajectory trajectory(2);
    trajectory[0].q = start;
    trajectory[0].q[0] += delta / 2;
    trajectory[0].time_from_start_s = duration_s / 2;
    trajectory[1].q = start;
    trajectory[1].q[0] += delta;
    trajectory[1].q[1] += delta / 4;
    trajectory[1].time_from_start_s = duration_s;
    return trajectory;
  }

  std::unique_ptr<SimulatedUrArm> arm_;
  std::unique_ptr<ExternalControl> control_;
  std::unique_ptr<ExternalControlProgram> program_;
};

TEST_F(ExternalControlProgramTest, ProgramRunsWhileConnected) {
  EXPECT_TRUE(control_->robot_connected());
  EXPECT_TRUE(program_->running());
  // Keepalives keep it alive well past the watchdog.
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_TRUE(program_->running());
  EXPECT_TRUE(arm_->Snapshot().program_running);
}

TEST_F(ExternalControlProgramTest, TrajectoryIsFollowedToTheFinalWaypoint) {
  const JointTrajectory trajectory = MoveJoint0(0.3, 0.2);
  std::atomic<bool> stop{false};
  auto result = control_->ExecuteTrajectory(trajectory, stop, milliseconds(5000));
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kSuccess);
  const UrState state = arm_->Snapshot();
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(state.actual_q[j], trajectory[1].q[j], 1e-6);
  // A second trajectory on the same connection works too.
  result = control_->ExecuteTrajectory(MoveJoint0(-0.3, 0.1), stop, milliseconds(5000));
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(*result, TrajectoryResult::kSuccess);
}

TEST_F(ExternalControlProgramTest, CancelMidwayStopsTheJoints) {
  const JointTrajectory trajectory = MoveJoint0(1.0, 3.0);
  std::atomic<bool> stop{false};
  std::thread canceller([&] {
    while (!arm_->Moving()) std::this_thread::sleep_for(milliseconds(1));
    std::this_thread::sleep_for(milliseconds(100));
    stop = true;
  });
  auto result = control_->ExecuteTrajectory(trajectory, stop, milliseconds(10000));
  canceller.join();
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kCanceled);
  EXPECT_FALSE(arm_->Moving());
  const double q0 = arm_->Snapshot().actual_q[0];
  EXPECT_LT(q0, trajectory[1].q[0] - 0.1);  // stopped short of the goal
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_EQ(arm_->Snapshot().actual_q[0], q0);  // and stays there
  EXPECT_TRUE(program_->running());             // cancel does not end the program
}

class ExternalControlProgramWatchdogTest : public ExternalControlProgramTest {
 protected:
  milliseconds Watchdog() const override { return ExternalControlConfig{}.watchdog; }
};

TEST_F(ExternalControlProgramWatchdogTest, KeepaliveOffLapsesTheWatchdogAndStopsTheArm) {
  std::atomic<bool> stop{false};
  Result<TrajectoryResult> result = TrajectoryResult::kSuccess;
  std::thread executor([&] {
    result = control_->ExecuteTrajectory(MoveJoint0(1.0, 3.0), stop, milliseconds(10000));
  });
  while (!arm_->Moving()) std::this_thread::sleep_for(milliseconds(1));
  const auto held_at = Clock::now();
  control_->SetKeepalive(false);
  ASSERT_TRUE(program_->WaitUntilEnded(milliseconds(5000)));
  const auto lapse = Clock::now() - held_at;
  executor.join();
  EXPECT_NE(program_->end_reason().find("watchdog lapsed"), std::string::npos)
      << program_->end_reason();
  // Within the watchdog (100 ms) plus a generous scheduling slack.
  EXPECT_LT(lapse, Watchdog() + milliseconds(900));
  EXPECT_FALSE(arm_->Moving());
  EXPECT_FALSE(arm_->Snapshot().program_running);
  // The bridge side reports the closed connection.
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(result.error().message, "connection closed");
  const auto deadline = Clock::now() + milliseconds(2000);
  while (control_->robot_connected() && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_FALSE(control_->robot_connected());
}

TEST_F(ExternalControlProgramTest, StopMotionEndsTheProgram) {
  control_->StopMotion();
  ASSERT_TRUE(program_->WaitUntilEnded(milliseconds(5000)));
  EXPECT_EQ(program_->end_reason(), "MODE_STOPPED");
  EXPECT_FALSE(arm_->Snapshot().program_running);
}

TEST_F(ExternalControlProgramTest, ProtectiveStopReportsFailure) {
  std::atomic<bool> stop{false};
  std::thread injector([&] {
    while (!arm_->Moving()) std::this_thread::sleep_for(milliseconds(1));
    std::this_thread::sleep_for(milliseconds(50));
    arm_->TriggerProtectiveStop();
  });
  auto result = control_->ExecuteTrajectory(MoveJoint0(1.0, 3.0), stop, milliseconds(10000));
  injector.join();
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kFailure);
  EXPECT_EQ(arm_->Snapshot().safety_mode, SafetyMode::kProtectiveStop);
  // The arm refuses the next trajectory until the stop is unlocked: FAILURE again.
  result = control_->ExecuteTrajectory(MoveJoint0(0.1, 0.1), stop, milliseconds(5000));
  ASSERT_TRUE(result.ok());
  EXPECT_EQ(*result, TrajectoryResult::kFailure);
}

TEST_F(ExternalControlProgramTest, TimeoutCancelsAndReportsDeadline) {
  std::atomic<bool> stop{false};
  auto result = control_->ExecuteTrajectory(MoveJoint0(1.0, 3.0), stop, milliseconds(100));
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kDeadlineExceeded);
  EXPECT_FALSE(arm_->Moving());
}

TEST_F(ExternalControlProgramTest, RestartedProgramReconnects) {
  program_->Stop();
  const auto deadline = Clock::now() + milliseconds(2000);
  while (control_->robot_connected() && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  ASSERT_FALSE(control_->robot_connected());
  program_ =
      ExternalControlProgram::Start(*arm_, ParseControlScript(control_->ControlScript())->value());
  ASSERT_FALSE(control_->WaitForRobot(milliseconds(5000)));
  std::atomic<bool> stop{false};
  auto result = control_->ExecuteTrajectory(MoveJoint0(0.1, 0.1), stop, milliseconds(5000));
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kSuccess);
}

}  // namespace
}  // namespace graspd::ur
