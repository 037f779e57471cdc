// The whole simulated controller, driven the way the bridge drives a UR: the
// control script over the secondary port, motion over external control.
#include "robot_bridge/sim/controller/ur_controller_sim.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "robot_bridge/ur/external_control/external_control.h"
#include "robot_bridge/ur/primary/primary_client.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class UrControllerSimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    UrControllerSimConfig config;
    config.rtde_port = config.primary_port = config.secondary_port = config.dashboard_port = 0;
    config.arm.initial_mode = RobotMode::kRunning;
    auto sim = UrControllerSim::Start(config);
    ASSERT_TRUE(sim.ok()) << sim.error().ToString();
    sim_ = std::move(sim).value();
    ExternalControlConfig control_config;
    control_config.reverse_port = control_config.trajectory_port =
        control_config.script_command_port = 0;
    // The watchdog is not under test here (external_control_program_test has that): a generous
    // one keeps a loaded or sanitized host's scheduling stalls from ending the program mid-test.
    control_config.watchdog = milliseconds(1000);
    auto control = ExternalControl::Listen(control_config);
    ASSERT_TRUE(control.ok());
    control_ = std::move(control).value();
  }

  std::unique_ptr<PrimaryClient> StartProgram() {
    auto client = PrimaryClient::Connect("127.0.0.1", sim_->secondary_port(), milliseconds(2000));
    EXPECT_TRUE(client.ok()) << client.error().ToString();
    if (!client.ok()) return nullptr;
    EXPECT_FALSE((*client)->SendScript(control_->ControlScript()));
    EXPECT_FALSE(control_->WaitForRobot(milliseconds(5000)));
    return std::move(client).value();
  }

  JointTrajectory Move(double delta, double duration_s) {
    JointTrajectory trajectory(1);
    trajectory[0].q = sim_->arm().Snapshot().actual_q;
    trajectory[0].q[0] += delta;
    trajectory[0].time_from_start_s = duration_s;
    return trajectory;
  }

  std::unique_ptr<UrControllerSim> sim_;
  std::unique_ptr<ExternalControl> control_;
};

TEST_F(UrControllerSimTest, ScriptOverSecondaryStartsTheProgramAndTheArmFollows) {
  EXPECT_FALSE(sim_->first_motion_command_time().has_value());
  auto client = StartProgram();
  ASSERT_TRUE(client);
  EXPECT_EQ(client->controller_version(), kSimulatedControllerVersion.ToString());
  EXPECT_TRUE(sim_->program_running());
  const JointTrajectory trajectory = Move(0.2, 0.2);
  std::atomic<bool> stop{false};
  auto result = control_->ExecuteTrajectory(trajectory, stop, milliseconds(5000));
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kSuccess);
  EXPECT_NEAR(sim_->arm().Snapshot().actual_q[0], trajectory[0].q[0], 1e-6);
  EXPECT_EQ(sim_->motion_commands_received(), 1u);
  EXPECT_TRUE(sim_->first_motion_command_time().has_value());
  // The primary state stream shows the program and the new joints (after the
  // packages already buffered from before the move).
  bool seen = false;
  for (int i = 0; i < 20 && !seen; ++i) {
    auto state = client->ReadState(milliseconds(2000));
    ASSERT_TRUE(state.ok());
    seen = state->program_running && std::abs(state->q_actual[0] - trajectory[0].q[0]) < 1e-6;
  }
  EXPECT_TRUE(seen);
}

TEST_F(UrControllerSimTest, ProtectiveStopFailsTheTrajectoryAndShowsInSafetyMode) {
  auto client = StartProgram();
  ASSERT_TRUE(client);
  std::atomic<bool> stop{false};
  std::thread injector([&] {
    while (!sim_->arm().Moving()) std::this_thread::sleep_for(milliseconds(1));
    std::this_thread::sleep_for(milliseconds(50));
    sim_->TriggerProtectiveStop();
  });
  auto result = control_->ExecuteTrajectory(Move(1.0, 3.0), stop, milliseconds(10000));
  injector.join();
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kFailure);
  EXPECT_EQ(sim_->arm().Snapshot().safety_mode, SafetyMode::kProtectiveStop);
  bool seen = false;
  for (int i = 0; i < 5 && !seen; ++i) {
    auto state = client->ReadState(milliseconds(2000));
    ASSERT_TRUE(state.ok());
    seen = state->protective_stopped;
  }
  EXPECT_TRUE(seen);
}

TEST_F(UrControllerSimTest, DropConnectionsClosesClientsWhoCanReconnect) {
  auto client = StartProgram();
  ASSERT_TRUE(client);
  sim_->DropConnections();
  Result<PrimaryRobotState> state = PrimaryRobotState{};
  for (int i = 0; i < 10 && state.ok(); ++i) state = client->ReadState(milliseconds(2000));
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().message, "connection closed");
  // The program's links to the bridge closed too.
  std::atomic<bool> stop{false};
  const auto deadline = Clock::now() + milliseconds(2000);
  while (control_->robot_connected() && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_FALSE(control_->robot_connected());
  auto failed = control_->ExecuteTrajectory(Move(0.1, 0.1), stop, milliseconds(1000));
  ASSERT_FALSE(failed.ok());
  EXPECT_EQ(failed.error().code, ErrorCode::kFailedPrecondition);
  // Reconnect: a new client, the script again, motion again.
  auto again = StartProgram();
  ASSERT_TRUE(again);
  auto result = control_->ExecuteTrajectory(Move(0.1, 0.1), stop, milliseconds(5000));
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_EQ(*result, TrajectoryResult::kSuccess);
}

TEST_F(UrControllerSimTest, ProgramIsRefusedUnlessTheArmIsRunning) {
  sim_->arm().PowerOff();
  auto client = PrimaryClient::Connect("127.0.0.1", sim_->primary_port(), milliseconds(2000));
  ASSERT_TRUE(client.ok());
  ASSERT_FALSE((*client)->SendScript(control_->ControlScript()));
  EXPECT_TRUE(control_->WaitForRobot(milliseconds(300)).has_value());
  const auto deadline = Clock::now() + milliseconds(2000);
  while (sim_->scripts_received() == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_EQ(sim_->scripts_received(), 1u);
  EXPECT_FALSE(sim_->program_running());
  EXPECT_NE(sim_->last_program_end_reason().find("not running"), std::string::npos);
}

// The executable: "ready" with the ports, then a clean exit on SIGTERM.
TEST(UrSimBinary, PrintsReadyAndExitsOnSigterm) {
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    execl(GRASPD_UR_SIM_BINARY, "graspd-ur-sim", "--rtde-port", "0", "--primary-port", "0",
          "--secondary-port", "0", "--dashboard-port", "0", "--running", nullptr);
    _exit(127);
  }
  close(out[1]);
  FILE* stream = fdopen(out[0], "r");
  char line[256] = {};
  ASSERT_NE(fgets(line, sizeof(line), stream), nullptr);
  unsigned rtde = 0, primary = 0, secondary = 0, dashboard = 0;
  ASSERT_EQ(std::sscanf(line, "ready rtde=%u primary=%u secondary=%u dashboard=%u", &rtde, &primary,
                        &secondary, &dashboard),
            4)
      << line;
  auto client =
      PrimaryClient::Connect("127.0.0.1", static_cast<std::uint16_t>(primary), milliseconds(2000));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  auto state = (*client)->ReadState(milliseconds(2000));
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  fclose(stream);
}

}  // namespace
}  // namespace graspd::ur
