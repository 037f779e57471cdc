// An Attach stream must announce its cell within robot.announce_timeout_ms.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "server/config/robot_config.h"
#include "tests/server/robot/fake_bridge_stream.h"

namespace graspd::server {
namespace {

using namespace std::chrono_literals;
using testing::Cell;
using testing::FakeBridgeStream;
using testing::TestConfig;
using testing::TestServer;

TEST(AttachAnnounceTest, AStreamThatNeverAnnouncesIsEndedAfterTheTimeout) {
  ServerConfig config = TestConfig();
  config.robot.announce_timeout_ms = 300;
  TestServer server(config);
  FakeBridgeStream silent(server);  // opens Attach, sends nothing (its own deadline is 30 s)
  const auto start = std::chrono::steady_clock::now();
  const grpc::Status status = silent.AwaitEnd();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_NE(status.error_message().find("robot.announce_timeout_ms"), std::string::npos)
      << status.error_message();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);  // the server's, not the client's

  // A bridge that announces in time stays attached past the timeout.
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse attached;
  ASSERT_TRUE(bridge.Read(&attached));
  ASSERT_TRUE(attached.has_attached());
  std::this_thread::sleep_for(600ms);  // twice the announce timeout, heartbeating
  auto stub = v1::RobotService::NewStub(server.channel());
  grpc::ClientContext context;
  v1::ListRobotsResponse list;
  ASSERT_TRUE(stub->ListRobots(&context, {}, &list).ok());
  EXPECT_EQ(list.robots_size(), 1);
  EXPECT_TRUE(bridge.Finish().ok());
}

TEST(AttachAnnounceTest, TheTimeoutIsValidated) {
  RobotServiceConfig config;
  EXPECT_FALSE(ValidateRobotServiceConfig(config).has_value());
  config.announce_timeout_ms = 0;
  const MaybeError e = ValidateRobotServiceConfig(config);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "robot.announce_timeout_ms");
  config.announce_timeout_ms = 5000;
  config.emergency_stop_ack_timeout_ms = 0;
  ASSERT_TRUE(ValidateRobotServiceConfig(config).has_value());
  EXPECT_EQ(ValidateRobotServiceConfig(config)->field, "robot.emergency_stop_ack_timeout_ms");
}

}  // namespace
}  // namespace graspd::server
