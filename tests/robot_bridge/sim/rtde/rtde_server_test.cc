// RtdeClient ↔ RtdeServer over loopback, plus raw-socket requests for the
// replies the client never provokes (refused version, NOT_FOUND recipes,
// input recipes, a corrupt header).
#include "robot_bridge/sim/rtde/rtde_server.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot_bridge/ur/rtde/rtde_client.h"

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

struct Controller {
  SimulatedUrArm arm;
  std::unique_ptr<RtdeServer> server;
  Controller() {
    auto started = RtdeServer::Start(arm, "127.0.0.1", 0);
    EXPECT_TRUE(started.ok());
    server = std::move(*started);
  }
  RtdeClientConfig Config(double frequency_hz = 125) const {
    RtdeClientConfig config;
    config.port = server->port();
    config.frequency_hz = frequency_hz;
    config.timeout = milliseconds(2000);
    return config;
  }
};

// One request / reply over a raw stream.
rtde::Package Exchange(net::TcpStream& stream, rtde::PackageParser& parser, rtde::PackageType type,
                       const std::vector<std::uint8_t>& payload) {
  EXPECT_FALSE(stream.WriteAll(rtde::EncodePackage(type, payload)));
  std::uint8_t chunk[1024];
  for (;;) {
    auto next = parser.Next();
    EXPECT_TRUE(next.ok());
    if (next.ok() && next->has_value() && (*next)->type == type) return std::move(**next);
    if (next.ok() && next->has_value()) continue;  // a text message
    auto n = stream.ReadSome(chunk, sizeof(chunk), milliseconds(2000));
    if (!n.ok()) {
      ADD_FAILURE() << n.error().message;
      return {};
    }
    parser.Feed(std::span<const std::uint8_t>(chunk, *n));
  }
}

TEST(RtdeServerTest, NegotiatesVersionTwoOnlyAndReportsTheControllerVersion) {
  Controller controller;
  auto client = RtdeClient::Connect(controller.Config());
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  EXPECT_EQ((*client)->controller_version(), "5.11.1.108318");
  EXPECT_EQ((*client)->output_recipe_id(), 1);

  auto stream = net::TcpStream::Connect("127.0.0.1", controller.server->port(), milliseconds(2000));
  ASSERT_TRUE(stream.ok());
  rtde::PackageParser parser;
  auto v3 = Exchange(*stream, parser, rtde::PackageType::kRequestProtocolVersion,
                     rtde::EncodeProtocolVersionRequest(3));
  EXPECT_EQ(rtde::DecodeAccepted(v3.payload).value(), false);
  auto v2 = Exchange(*stream, parser, rtde::PackageType::kRequestProtocolVersion,
                     rtde::EncodeProtocolVersionRequest(2));
  EXPECT_EQ(rtde::DecodeAccepted(v2.payload).value(), true);
}

TEST(RtdeServerTest, UnknownOutputNameIsNotFoundAndTheRecipeIsRefused) {
  Controller controller;
  auto stream = net::TcpStream::Connect("127.0.0.1", controller.server->port(), milliseconds(2000));
  ASSERT_TRUE(stream.ok());
  rtde::PackageParser parser;
  Exchange(*stream, parser, rtde::PackageType::kRequestProtocolVersion,
           rtde::EncodeProtocolVersionRequest(2));
  auto reply_package = Exchange(*stream, parser, rtde::PackageType::kSetupOutputs,
                                rtde::EncodeOutputSetupRequest({125, {"timestamp", "actual_joy"}}));
  auto reply = rtde::DecodeSetupReply(reply_package.payload);
  ASSERT_TRUE(reply.ok());
  EXPECT_EQ(reply->recipe_id, 0);
  EXPECT_EQ(reply->types, (std::vector<std::string>{"DOUBLE", "NOT_FOUND"}));
  auto start = Exchange(*stream, parser, rtde::PackageType::kStart, {});
  EXPECT_EQ(rtde::DecodeAccepted(start.payload).value(), false);  // no recipe to stream

  auto inputs = rtde::DecodeSetupReply(
      Exchange(*stream, parser, rtde::PackageType::kSetupInputs,
               rtde::EncodeInputSetupRequest({"input_int_register_0", "speed_slider_fraction"}))
          .payload);
  ASSERT_TRUE(inputs.ok());
  EXPECT_EQ(inputs->recipe_id, 1);
  EXPECT_EQ(inputs->types, (std::vector<std::string>{"INT32", "DOUBLE"}));

  RtdeClientConfig config = controller.Config();
  config.output_names = {"timestamp", "actual_joy"};
  auto client = RtdeClient::Connect(config);
  ASSERT_FALSE(client.ok());
  EXPECT_EQ(client.error().code, ErrorCode::kNotFound);
  EXPECT_NE(client.error().message.find("actual_joy"), std::string::npos);
}

TEST(RtdeServerTest, DataPackagesFollowTheSimulatedArm) {
  Controller controller;
  ASSERT_TRUE(controller.arm.PowerOn(nullptr));
  ASSERT_TRUE(controller.arm.BrakeRelease(nullptr));
  auto client = RtdeClient::Connect(controller.Config());
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  auto first = (*client)->Receive(milliseconds(2000));
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->robot_mode, RobotMode::kRunning);
  EXPECT_EQ(first->safety_mode, SafetyMode::kNormal);
  const JointVector start = first->actual_q;
  EXPECT_NEAR(start[1], -1.5708, 1e-9);

  JointTrajectoryPoint goal;
  goal.q = start;
  goal.q[0] += 0.3;
  goal.time_from_start_s = 0.3;
  std::string why;
  ASSERT_TRUE(controller.arm.FollowTrajectory({goal}, &why)) << why;
  bool saw_between = false, saw_speed = false;
  double last_q0 = start[0];
  for (int i = 0; i < 250; ++i) {  // 2 s at 125 Hz
    auto state = (*client)->Receive(milliseconds(2000));
    ASSERT_TRUE(state.ok()) << state.error().ToString();
    EXPECT_GE(state->actual_q[0], last_q0 - 1e-12);  // moves one way only
    last_q0 = state->actual_q[0];
    saw_between |= last_q0 > start[0] + 0.01 && last_q0 < goal.q[0] - 0.01;
    saw_speed |= state->actual_qd[0] > 0.1;
    if (std::abs(last_q0 - goal.q[0]) < 1e-9) break;
  }
  EXPECT_TRUE(saw_between);
  EXPECT_TRUE(saw_speed);
  EXPECT_NEAR(last_q0, goal.q[0], 1e-9);

  controller.arm.TriggerProtectiveStop();
  auto stopped = (*client)->Receive(milliseconds(2000));
  ASSERT_TRUE(stopped.ok());
  // Packages already sampled (several when the reader is slow: a loaded or sanitized host) may
  // precede the stop; one within the next 2 s shows it.
  const auto stop_deadline = std::chrono::steady_clock::now() + milliseconds(2000);
  while (stopped->safety_mode != SafetyMode::kProtectiveStop &&
         std::chrono::steady_clock::now() < stop_deadline) {
    stopped = (*client)->Receive(milliseconds(2000));
    ASSERT_TRUE(stopped.ok());
  }
  EXPECT_EQ(stopped->safety_mode, SafetyMode::kProtectiveStop);
}

TEST(RtdeServerTest, FiveHundredHertzForOneSecondLosesNoPackage) {
  Controller controller;
  auto client = RtdeClient::Connect(controller.Config(500));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  auto previous = (*client)->Receive(milliseconds(2000));
  ASSERT_TRUE(previous.ok());
  int gaps = 0;
  for (int i = 0; i < 500; ++i) {
    auto state = (*client)->Receive(milliseconds(2000));
    ASSERT_TRUE(state.ok()) << state.error().ToString();
    const double step = state->timestamp_s - previous->timestamp_s;
    if (std::abs(step - 0.002) > 1e-6) ++gaps;
    previous = state;
  }
  EXPECT_EQ(gaps, 0);
  EXPECT_EQ((*client)->packages_received(), 501u);
}

TEST(RtdeServerTest, PauseStopsTheStreamAndStartResumesIt) {
  Controller controller;
  auto client = RtdeClient::Connect(controller.Config(250));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  ASSERT_TRUE((*client)->Receive(milliseconds(2000)).ok());
  ASSERT_FALSE((*client)->Pause());
  auto paused = (*client)->Receive(milliseconds(100));
  ASSERT_FALSE(paused.ok());
  EXPECT_EQ(paused.error().code, ErrorCode::kDeadlineExceeded);
  ASSERT_FALSE((*client)->Start());
  EXPECT_TRUE((*client)->Receive(milliseconds(2000)).ok());
}

TEST(RtdeServerTest, DroppedConnectionsFailCleanlyAndClientsReconnect) {
  Controller controller;
  auto a = RtdeClient::Connect(controller.Config());
  auto b = RtdeClient::Connect(controller.Config(500));
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE((*a)->Receive(milliseconds(2000)).ok());
  ASSERT_TRUE((*b)->Receive(milliseconds(2000)).ok());
  controller.server->DropConnections();
  for (auto* client : {a->get(), b->get()}) {
    Result<UrState> state = UrState{};
    for (int i = 0; i < 1000 && state.ok(); ++i) state = client->Receive(milliseconds(2000));
    ASSERT_FALSE(state.ok());
    EXPECT_EQ(state.error().code, ErrorCode::kFailedPrecondition);
    EXPECT_EQ(state.error().message, "connection closed");
  }
  auto again = RtdeClient::Connect(controller.Config());
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  EXPECT_TRUE((*again)->Receive(milliseconds(2000)).ok());
}

TEST(RtdeServerTest, CorruptHeaderClosesOnlyThatConnection) {
  Controller controller;
  auto stream = net::TcpStream::Connect("127.0.0.1", controller.server->port(), milliseconds(2000));
  ASSERT_TRUE(stream.ok());
  const std::uint8_t corrupt[] = {0x00, 0x01, 'V'};
  ASSERT_FALSE(stream->WriteAll(corrupt));
  std::uint8_t byte;
  MaybeError closed = stream->ReadExact(&byte, 1, milliseconds(2000));
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->message, "connection closed");
  auto client = RtdeClient::Connect(controller.Config());
  EXPECT_TRUE(client.ok());
}

}  // namespace
}  // namespace graspd::ur
