// EmergencyStop answers delivered = true only once the bridge acknowledged the
// stop; a bridge that does not acknowledge, or leaves first, gives
// delivered = false with the reason.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/server/robot/fake_bridge_stream.h"

namespace graspd::server {
namespace {

using namespace std::chrono_literals;
using testing::Cell;
using testing::FakeBridgeStream;
using testing::TestConfig;
using testing::TestServer;

ServerConfig ShortAckTimeout() {
  ServerConfig config = TestConfig();
  config.robot.emergency_stop_ack_timeout_ms = 300;
  return config;
}

struct StopOutcome {
  grpc::Status status;
  v1::EmergencyStopResponse response;
};

// Calls EmergencyStop on its own thread (it waits for the bridge).
class StopCall {
 public:
  StopCall(TestServer& server, const std::string& robot) {
    thread_ = std::thread([this, &server, robot] {
      auto stub = v1::RobotService::NewStub(server.channel());
      grpc::ClientContext context;
      context.set_deadline(std::chrono::system_clock::now() + 30s);
      v1::EmergencyStopRequest request;
      request.set_robot(robot);
      request.set_reason("operator");
      outcome_.status = stub->EmergencyStop(&context, request, &outcome_.response);
    });
  }
  const StopOutcome& Wait() {
    thread_.join();
    return outcome_;
  }

 private:
  StopOutcome outcome_;
  std::thread thread_;
};

TEST(EmergencyStopTest, DeliveredOnlyOnceTheBridgeAcknowledges) {
  TestServer server(ShortAckTimeout());
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge.Read(&message));
  StopCall call(server, "cell-1");
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_emergency_stop());
  EXPECT_NE(message.emergency_stop().stop_id(), 0u);
  ASSERT_TRUE(bridge.Acknowledge(message.emergency_stop()));
  const StopOutcome& outcome = call.Wait();
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  EXPECT_TRUE(outcome.response.delivered()) << outcome.response.reason();
  EXPECT_TRUE(outcome.response.reason().empty());
}

TEST(EmergencyStopTest, AStopTheBridgeNeverAcknowledgesIsNotDelivered) {
  TestServer server(ShortAckTimeout());
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge.Read(&message));
  StopCall call(server, "cell-1");
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_emergency_stop());  // received, but no ack
  const StopOutcome& outcome = call.Wait();
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  EXPECT_FALSE(outcome.response.delivered());
  EXPECT_NE(outcome.response.reason().find("robot.emergency_stop_ack_timeout_ms"),
            std::string::npos)
      << outcome.response.reason();
}

TEST(EmergencyStopTest, AStopToABridgeThatLeavesBeforeAcknowledgingIsNotDelivered) {
  TestServer server(ShortAckTimeout());
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge.Read(&message));
  StopCall call(server, "cell-1");
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_emergency_stop());
  bridge.Cancel();
  const StopOutcome& outcome = call.Wait();
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  EXPECT_FALSE(outcome.response.delivered());
  EXPECT_NE(outcome.response.reason().find("detached"), std::string::npos)
      << outcome.response.reason();
}

TEST(EmergencyStopTest, ARobotNotAttachedHereIsNotFound) {
  TestServer server(ShortAckTimeout());
  auto stub = v1::RobotService::NewStub(server.channel());
  grpc::ClientContext context;
  v1::EmergencyStopRequest request;
  request.set_robot("elsewhere");
  v1::EmergencyStopResponse response;
  const grpc::Status status = stub->EmergencyStop(&context, request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_FALSE(response.delivered());
}

}  // namespace
}  // namespace graspd::server
