// UrArmController against the whole simulated controller (UrControllerSim:
// RTDE, Dashboard, primary/secondary interface and the external-control
// program) over loopback, every port ephemeral.
#include "robot_bridge/ur/arm/ur_arm_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "robot_bridge/sim/controller/ur_controller_sim.h"

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kReady{5000};

struct Cell {
  std::unique_ptr<UrControllerSim> sim;
  std::unique_ptr<UrArmController> arm;

  Cell() {
    UrControllerSimConfig sim_config;
    sim_config.rtde_port = sim_config.primary_port = sim_config.secondary_port =
        sim_config.dashboard_port = 0;
    auto started = UrControllerSim::Start(sim_config);
    EXPECT_TRUE(started.ok()) << started.error().ToString();
    if (!started.ok()) return;
    sim = std::move(*started);
    UrArmControllerConfig config;
    config.name = "left";
    config.rtde_port = sim->rtde_port();
    config.dashboard_port = sim->dashboard_port();
    config.primary_port = sim->secondary_port();
    config.external_control.reverse_port = 0;
    config.external_control.trajectory_port = 0;
    config.external_control.script_command_port = 0;
    // The watchdog is not under test here: a generous one keeps a loaded test
    // host's scheduling stalls from ending the program mid-test.
    config.external_control.watchdog = milliseconds(1000);
    auto created = UrArmController::Create(config);
    EXPECT_TRUE(created.ok()) << created.error().ToString();
    if (created.ok()) arm = std::move(*created);
  }
  bool ok() const { return sim && arm; }
};

// From the current joints: joint 0 by `delta` rad over `seconds`.
JointTrajectory MoveJoint0(const UrState& from, double delta, double seconds) {
  JointTrajectoryPoint goal;
  goal.q = from.actual_q;
  goal.q[0] += delta;
  goal.time_from_start_s = seconds;
  return {goal};
}

TEST(UrArmControllerTest, EnsureReadyPowersOnReleasesBrakesAndConnectsTheProgram) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  EXPECT_EQ(cell.arm->name(), "left");
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  auto state = cell.arm->LatestUrState();
  ASSERT_TRUE(state.ok()) << state.error().ToString();
  EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
  EXPECT_TRUE(cell.sim->program_running());
  EXPECT_TRUE(cell.arm->external_control().robot_connected());
  EXPECT_EQ(cell.arm->controller_version(), "5.11.1.108318");
  const std::size_t scripts = cell.sim->scripts_received();
  EXPECT_FALSE(cell.arm->EnsureReady(kReady));  // already ready: nothing sent
  EXPECT_EQ(cell.sim->scripts_received(), scripts);
}

TEST(UrArmControllerTest, ExecuteFollowsAShortTrajectory) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  EXPECT_EQ(cell.arm->Execute(MoveJoint0({}, 0.1, 0.2), stop)->message,
            "robot program not connected");
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  const UrState before = cell.arm->LatestUrState().value();
  const JointTrajectory trajectory = MoveJoint0(before, 0.2, 0.3);
  MaybeError error = cell.arm->Execute(trajectory, stop);
  ASSERT_FALSE(error) << error->ToString();
  EXPECT_NEAR(cell.sim->arm().Snapshot().actual_q[0], trajectory.back().q[0], 1e-6);
  EXPECT_GE(cell.sim->motion_commands_received(), 1u);
}

TEST(UrArmControllerTest, ProtectiveStopFailsTheMotionAndBlocksEnsureReadyUntilUnlocked) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  std::thread fault([&] {
    std::this_thread::sleep_for(milliseconds(200));
    cell.sim->TriggerProtectiveStop();
  });
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 2.0), stop);
  fault.join();
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(error->message, "protective stop");
  EXPECT_FALSE(cell.sim->arm().Moving());
  MaybeError blocked = cell.arm->EnsureReady(kReady);
  ASSERT_TRUE(blocked);
  EXPECT_EQ(blocked->message, "protective stop");

  MaybeError unlocked = cell.arm->UnlockProtectiveStop(kReady);
  ASSERT_FALSE(unlocked) << unlocked->ToString();
  EXPECT_EQ(cell.sim->arm().Snapshot().safety_mode, SafetyMode::kNormal);
  MaybeError ready = cell.arm->EnsureReady(kReady);
  ASSERT_FALSE(ready) << ready->ToString();
  const UrState now = cell.arm->LatestUrState().value();
  MaybeError moved = cell.arm->Execute(MoveJoint0(now, -0.1, 0.2), stop);
  EXPECT_FALSE(moved) << moved->ToString();
}

TEST(UrArmControllerTest, StopFlagStopsTheArmAndCancels) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(200));
    stop.store(true);
  });
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 2.0), stop);
  stopper.join();
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kCancelled);
  EXPECT_FALSE(cell.sim->arm().Moving());
  const double reached = cell.sim->arm().Snapshot().actual_q[0];
  EXPECT_GT(reached, before.actual_q[0]);
  EXPECT_LT(reached, before.actual_q[0] + 0.9);
}

TEST(UrArmControllerTest, DroppedConnectionFailsThenEnsureReadyReconnects) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  std::thread drop([&] {
    std::this_thread::sleep_for(milliseconds(200));
    cell.sim->DropConnections();
  });
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 2.0), stop);
  drop.join();
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(error->message, "connection closed");

  MaybeError ready = cell.arm->EnsureReady(kReady);
  ASSERT_FALSE(ready) << ready->ToString();
  EXPECT_TRUE(cell.sim->program_running());
  const UrState now = cell.arm->LatestUrState().value();
  MaybeError again = cell.arm->Execute(MoveJoint0(now, 0.1, 0.2), stop);
  EXPECT_FALSE(again) << again->ToString();
}

TEST(UrArmControllerTest, StateGoesStaleWhenTheControllerDisappears) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.arm->EnsureReady(kReady));
  ASSERT_TRUE(cell.arm->State().ok());
  cell.sim.reset();
  std::this_thread::sleep_for(milliseconds(400));
  auto state = cell.arm->State();
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().code, ErrorCode::kFailedPrecondition);
}

}  // namespace
}  // namespace graspd::ur
