// DashboardClient ↔ DashboardServer over loopback, driving SimulatedUrArm.
#include "robot_bridge/sim/dashboard/dashboard_server.h"

#include <gtest/gtest.h>

#include "robot_bridge/ur/dashboard/dashboard_client.h"

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

struct Controller {
  SimulatedUrArm arm;
  std::unique_ptr<DashboardServer> server;
  Controller() {
    auto started = DashboardServer::Start(arm, "127.0.0.1", 0);
    EXPECT_TRUE(started.ok());
    server = std::move(*started);
  }
  std::unique_ptr<DashboardClient> Connect() {
    auto client = DashboardClient::Connect("127.0.0.1", server->port(), milliseconds(2000));
    EXPECT_TRUE(client.ok()) << client.error().ToString();
    return client.ok() ? std::move(*client) : nullptr;
  }
};

RobotMode ModeOf(DashboardClient& client) {
  auto mode = client.GetRobotMode();
  EXPECT_TRUE(mode.ok());
  return mode.ok() ? *mode : RobotMode::kNoController;
}

TEST(DashboardServerTest, PowerOnAndBrakeReleaseWalkTheModesToRunning) {
  Controller controller;
  auto client = controller.Connect();
  ASSERT_TRUE(client);
  EXPECT_EQ(ModeOf(*client), RobotMode::kPowerOff);
  auto early = client->Command("brake release", milliseconds(2000));
  ASSERT_TRUE(early.ok());
  EXPECT_NE(*early, "Brake releasing");
  EXPECT_TRUE(client->BrakeRelease());  // refused in POWER_OFF: an error
  EXPECT_EQ(client->Command("play", milliseconds(2000)).value(), "Failed to execute: play");

  EXPECT_FALSE(client->PowerOn());
  EXPECT_EQ(ModeOf(*client), RobotMode::kIdle);
  EXPECT_FALSE(client->BrakeRelease());
  EXPECT_EQ(ModeOf(*client), RobotMode::kRunning);
  EXPECT_EQ(controller.arm.Snapshot().robot_mode, RobotMode::kRunning);

  EXPECT_FALSE(client->Play());
  EXPECT_EQ(client->Command("programState", milliseconds(2000)).value(),
            "PLAYING external_control.urp");
  EXPECT_EQ(client->Command("running", milliseconds(2000)).value(), "Program running: true");
  const std::uint64_t stops = controller.arm.program_stops();
  EXPECT_FALSE(client->Stop());
  EXPECT_EQ(controller.arm.program_stops(), stops + 1);
  EXPECT_EQ(client->Command("programState", milliseconds(2000)).value(),
            "STOPPED external_control.urp");

  EXPECT_FALSE(client->PowerOff());
  EXPECT_EQ(ModeOf(*client), RobotMode::kPowerOff);
}

TEST(DashboardServerTest, ProtectiveStopIsReportedAndUnlocked) {
  Controller controller;
  auto client = controller.Connect();
  ASSERT_TRUE(client);
  ASSERT_FALSE(client->PowerOn());
  ASSERT_FALSE(client->BrakeRelease());
  EXPECT_EQ(client->Command("safetystatus", milliseconds(2000)).value(), "Safetystatus: NORMAL");
  controller.arm.TriggerProtectiveStop();
  EXPECT_EQ(client->Command("safetystatus", milliseconds(2000)).value(),
            "Safetystatus: PROTECTIVE_STOP");
  EXPECT_EQ(client->Command("safetymode", milliseconds(2000)).value(),
            "Safetymode: PROTECTIVE_STOP");
  auto safety = client->GetSafetyMode();
  ASSERT_TRUE(safety.ok());
  EXPECT_EQ(*safety, SafetyMode::kProtectiveStop);
  EXPECT_TRUE(client->Play());  // "Failed to execute: play" while stopped
  EXPECT_FALSE(client->CloseSafetyPopup());
  EXPECT_FALSE(client->UnlockProtectiveStop());
  EXPECT_EQ(client->GetSafetyMode().value(), SafetyMode::kNormal);
  EXPECT_EQ(controller.arm.Snapshot().safety_mode, SafetyMode::kNormal);
}

TEST(DashboardServerTest, UnknownCommandsCaseAndQuit) {
  Controller controller;
  auto client = controller.Connect();
  ASSERT_TRUE(client);
  EXPECT_EQ(client->Command("fly away", milliseconds(2000)).value(),
            "could not understand: 'fly away'");
  EXPECT_EQ(client->Command("RobotMode", milliseconds(2000)).value(), "Robotmode: POWER_OFF");
  EXPECT_EQ(client->Command("PolyscopeVersion", milliseconds(2000)).value(),
            "URSoftware 5.11.1.108318 (Mar 22 2022)");
  EXPECT_EQ(client->Command("load /programs/pick.urp", milliseconds(2000)).value(),
            "Loading program: /programs/pick.urp");
  EXPECT_EQ(client->Command("get loaded program", milliseconds(2000)).value(),
            "Loaded program: /programs/pick.urp");
  EXPECT_EQ(client->Command("load notes.txt", milliseconds(2000)).value(),
            "File not found: notes.txt");
  EXPECT_EQ(client->Command("quit", milliseconds(2000)).value(), "Disconnected");
  auto after = client->Command("robotmode", milliseconds(2000));
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.error().code, ErrorCode::kFailedPrecondition);
}

TEST(DashboardServerTest, DroppedConnectionsFailAndReconnect) {
  Controller controller;
  auto first = controller.Connect();
  auto second = controller.Connect();
  ASSERT_TRUE(first && second);
  controller.server->DropConnections();
  EXPECT_FALSE(first->GetRobotMode().ok());
  EXPECT_FALSE(second->GetRobotMode().ok());
  auto again = controller.Connect();
  ASSERT_TRUE(again);
  EXPECT_EQ(ModeOf(*again), RobotMode::kPowerOff);
}

}  // namespace
}  // namespace graspd::ur
