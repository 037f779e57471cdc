// UrArmController against the whole simulated controller (UrControllerSim:
// RTDE, Dashboard, primary/secondary interface and the external-control
// program) over loopback, every port ephemeral.
#include "robot_bridge/ur/arm/ur_arm_controller.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <thread>

#include "robot_bridge/sim/controller/ur_controller_sim.h"
#include "tests/support/wait_for.h"

namespace graspd::ur {
namespace {

using graspd::testing::WaitFor;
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
  // Readying that may power on and release the brakes (auto_enable: true).
  MaybeError Ready() {
    const std::atomic<bool> never{false};
    return arm->EnsureReady(ReadyOptions{kReady, /*power_on=*/true}, never);
  }
};

// From the current joints (the first waypoint, t = 0): joint 0 by `delta`
// rad over `seconds`.
JointTrajectory MoveJoint0(const UrState& from, double delta, double seconds) {
  JointTrajectoryPoint start;
  start.q = from.actual_q;
  JointTrajectoryPoint goal;
  goal.q = from.actual_q;
  goal.q[0] += delta;
  goal.time_from_start_s = seconds;
  return {start, goal};
}

// A TCP connection to 127.0.0.1:port from another loopback address (a peer
// that is not the robot); -1 when it cannot connect.
int ConnectFrom(const char* source, std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  ::inet_pton(AF_INET, source, &local.sin_addr);
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_port = htons(port);
  ::inet_pton(AF_INET, "127.0.0.1", &remote.sin_addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0 ||
      ::connect(fd, reinterpret_cast<sockaddr*>(&remote), sizeof(remote)) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// True when the peer closed `fd` within `timeout` (a read returns 0 or fails).
bool ClosedByPeer(int fd, milliseconds timeout) {
  timeval tv{static_cast<time_t>(timeout.count() / 1000),
             static_cast<suseconds_t>((timeout.count() % 1000) * 1000)};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  char byte = 0;
  for (;;) {
    const ssize_t n = ::recv(fd, &byte, 1, 0);
    if (n == 0) return true;
    if (n < 0) return errno != EAGAIN && errno != EWOULDBLOCK;
    // Bytes for the robot (keepalives) mean the link was handed to this peer.
  }
}

TEST(UrArmControllerTest, EnsureReadyPowersOnReleasesBrakesAndConnectsTheProgram) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  EXPECT_EQ(cell.arm->name(), "left");
  ASSERT_FALSE(cell.Ready());
  auto state = cell.arm->LatestUrState();
  ASSERT_TRUE(state.ok()) << state.error().ToString();
  EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
  EXPECT_TRUE(cell.sim->program_running());
  EXPECT_TRUE(cell.arm->external_control().robot_connected());
  EXPECT_EQ(cell.arm->controller_version(), "5.11.1.108318");
  const std::size_t scripts = cell.sim->scripts_received();
  EXPECT_FALSE(cell.Ready());  // already ready: nothing sent
  EXPECT_EQ(cell.sim->scripts_received(), scripts);
}

TEST(UrArmControllerTest, ExecuteFollowsAShortTrajectory) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  EXPECT_EQ(cell.arm->Execute(MoveJoint0({}, 0.1, 0.2), stop)->message,
            "robot program not connected");
  ASSERT_FALSE(cell.Ready());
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
  ASSERT_FALSE(cell.Ready());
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
  MaybeError blocked = cell.Ready();
  ASSERT_TRUE(blocked);
  EXPECT_EQ(blocked->message, "protective stop");

  MaybeError unlocked = cell.arm->UnlockProtectiveStop(kReady);
  ASSERT_FALSE(unlocked) << unlocked->ToString();
  EXPECT_EQ(cell.sim->arm().Snapshot().safety_mode, SafetyMode::kNormal);
  MaybeError ready = cell.Ready();
  ASSERT_FALSE(ready) << ready->ToString();
  const UrState now = cell.arm->LatestUrState().value();
  MaybeError moved = cell.arm->Execute(MoveJoint0(now, -0.1, 0.2), stop);
  EXPECT_FALSE(moved) << moved->ToString();
}

TEST(UrArmControllerTest, StopFlagStopsTheArmAndCancels) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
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
  ASSERT_FALSE(cell.Ready());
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

  MaybeError ready = cell.Ready();
  ASSERT_FALSE(ready) << ready->ToString();
  EXPECT_TRUE(cell.sim->program_running());
  const UrState now = cell.arm->LatestUrState().value();
  MaybeError again = cell.arm->Execute(MoveJoint0(now, 0.1, 0.2), stop);
  EXPECT_FALSE(again) << again->ToString();
}

TEST(UrArmControllerTest, StateGoesStaleWhenTheControllerDisappears) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  ASSERT_TRUE(cell.arm->State().ok());
  cell.sim.reset();
  std::this_thread::sleep_for(milliseconds(400));
  auto state = cell.arm->State();
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().code, ErrorCode::kFailedPrecondition);
}

// Finding 4: nothing moves from an unchecked start.
TEST(UrArmControllerTest, ATrajectoryThatDoesNotStartAtTheArmsJointsIsRefused) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  const UrState before = cell.arm->LatestUrState().value();
  JointTrajectory trajectory = MoveJoint0(before, 0.2, 0.5);
  trajectory.front().q[1] += 0.01;  // 10 mrad off the arm's joints
  std::atomic<bool> stop{false};
  MaybeError error = cell.arm->Execute(trajectory, stop);
  ASSERT_TRUE(error) << "a trajectory 0.01 rad off the arm's joints was executed";
  EXPECT_EQ(error->code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(error->field, "trajectory[0].q[1]");
  EXPECT_EQ(cell.sim->motion_commands_received(), 0u);
}

TEST(UrArmControllerTest, EveryPointGoesOutWithADuration) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 0.2, 0.3), stop);
  ASSERT_FALSE(error) << error->ToString();
  const JointTrajectory sent = cell.sim->last_trajectory();
  ASSERT_FALSE(sent.empty());
  // A point with no duration runs as a bare movej at the controller's default speed.
  EXPECT_GT(sent.front().time_from_start_s, 0.0) << "point 0 went out with t = 0";
  for (std::size_t i = 1; i < sent.size(); ++i) {
    EXPECT_GT(sent[i].time_from_start_s, sent[i - 1].time_from_start_s) << i;
  }
  EXPECT_NEAR(sent.back().q[0], before.actual_q[0] + 0.2, 1e-5);
}

TEST(UrArmControllerTest, ASegmentFasterThanTheCapsIsRefused) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  // 1 rad in 50 ms: 20 rad/s, far above the UR5's 3.14 rad/s.
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 0.05), stop);
  ASSERT_TRUE(error) << "a 20 rad/s segment was executed";
  EXPECT_EQ(error->code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(error->field, "trajectory[1].q[0]");
  EXPECT_EQ(cell.sim->motion_commands_received(), 0u);
}

// Finding 5: no arm powers on by itself.
TEST(UrArmControllerTest, EnsureReadyDoesNotPowerOnOrReleaseTheBrakesUnlessAllowed) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  MaybeError error = cell.arm->EnsureReady(kReady);
  ASSERT_TRUE(error) << "EnsureReady powered the arm on by itself";
  EXPECT_EQ(error->code, ErrorCode::kFailedPrecondition);
  EXPECT_NE(error->message.find("not RUNNING (robot mode POWER_OFF)"), std::string::npos)
      << error->ToString();
  EXPECT_EQ(cell.sim->arm().Snapshot().robot_mode, RobotMode::kPowerOff);
  EXPECT_EQ(cell.sim->scripts_received(), 0u);
}

// Finding 11: the watcher stops on every safety mode but normal / reduced.
TEST(UrArmControllerTest, EmergencyAndSafeguardStopsDuringTheMotionStopTheArm) {
  for (const SafetyMode mode : {SafetyMode::kRobotEmergencyStop, SafetyMode::kSafeguardStop}) {
    SCOPED_TRACE(SafetyModeName(mode));
    Cell cell;
    ASSERT_TRUE(cell.ok());
    ASSERT_FALSE(cell.Ready());
    const UrState before = cell.arm->LatestUrState().value();
    std::atomic<bool> stop{false};
    std::thread fault([&] {
      // The simulated arm keeps moving: only the bridge's watcher can stop it.
      if (WaitFor([&] { return cell.sim->arm().Moving(); }, milliseconds(5000))) {
        cell.sim->ReportSafetyMode(mode);
      }
    });
    MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 3.0), stop);
    fault.join();
    ASSERT_TRUE(error) << "the motion ran to its end under " << SafetyModeName(mode);
    EXPECT_EQ(error->code, ErrorCode::kFailedPrecondition);
    EXPECT_EQ(error->message, std::string("safety mode ") + SafetyModeName(mode));
    EXPECT_TRUE(WaitFor([&] { return !cell.sim->arm().Moving(); }, milliseconds(2000)));
    EXPECT_LT(cell.sim->arm().Snapshot().actual_q[0], before.actual_q[0] + 0.9);
  }
}

TEST(UrArmControllerTest, ASilentStateStreamDuringTheMotionStopsTheArm) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  const UrState before = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  std::thread fault([&] {
    if (WaitFor([&] { return cell.sim->arm().Moving(); }, milliseconds(5000))) {
      cell.sim->PauseRtde(true);  // connected, but no sample arrives any more
    }
  });
  MaybeError error = cell.arm->Execute(MoveJoint0(before, 1.0, 3.0), stop);
  fault.join();
  ASSERT_TRUE(error) << "the motion ran to its end without state";
  EXPECT_EQ(error->code, ErrorCode::kFailedPrecondition);
  EXPECT_NE(error->message.find("RTDE state stale"), std::string::npos) << error->ToString();
  EXPECT_TRUE(WaitFor([&] { return !cell.sim->arm().Moving(); }, milliseconds(2000)));
  EXPECT_LT(cell.sim->arm().Snapshot().actual_q[0], before.actual_q[0] + 0.9);
}

// Finding 15c: only the robot may connect to the external-control ports.
TEST(UrArmControllerTest, APeerThatIsNotTheRobotCannotTakeOverTheExternalControlPorts) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  ASSERT_FALSE(cell.Ready());
  ExternalControl& control = cell.arm->external_control();
  for (const std::uint16_t port :
       {control.trajectory_port(), control.reverse_port(), control.script_command_port()}) {
    SCOPED_TRACE(port);
    const int rogue = ConnectFrom("127.0.0.2", port);
    ASSERT_GE(rogue, 0) << "cannot connect from 127.0.0.2";
    EXPECT_TRUE(ClosedByPeer(rogue, milliseconds(2000))) << "the rogue peer was kept";
    ::close(rogue);
    EXPECT_TRUE(control.robot_connected()) << "the rogue peer replaced the robot's link";
  }
  const UrState now = cell.arm->LatestUrState().value();
  std::atomic<bool> stop{false};
  MaybeError moved = cell.arm->Execute(MoveJoint0(now, 0.1, 0.2), stop);
  EXPECT_FALSE(moved) << moved->ToString();
}

TEST(UrArmControllerTest, AStopAfterPowerOnLeavesTheBrakesApplied) {
  Cell cell;
  ASSERT_TRUE(cell.ok());
  std::atomic<bool> stop{false};
  cell.sim->arm().SetModeChangeHook([&](RobotMode mode) {
    if (mode == RobotMode::kIdle) stop.store(true);  // an emergency stop just after power on
  });
  MaybeError error = cell.arm->EnsureReady(ReadyOptions{kReady, /*power_on=*/true}, stop);
  cell.sim->arm().SetModeChangeHook(nullptr);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kCancelled);
  EXPECT_EQ(cell.sim->arm().Snapshot().robot_mode, RobotMode::kIdle);  // brakes still applied
  EXPECT_EQ(cell.sim->scripts_received(), 0u);
}

}  // namespace
}  // namespace graspd::ur
