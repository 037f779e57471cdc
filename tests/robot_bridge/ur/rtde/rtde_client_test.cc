// RtdeClient against a raw TCP peer that plays the controller's side of the
// protocol byte for byte, so framing edge cases can be forced: replies and
// data packages written one byte at a time, several packages in one write, a
// peer that closes in the middle of a package.
#include "robot_bridge/ur/rtde/rtde_client.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

enum class Writes { kWhole, kByteByByte };

class RawController {
 public:
  RawController() {
    auto listener = net::TcpListener::Bind("127.0.0.1", 0);
    EXPECT_TRUE(listener.ok());
    listener_ = std::move(*listener);
  }
  std::uint16_t port() const { return listener_.port(); }

  bool Accept() {
    auto peer = listener_.Accept(milliseconds(2000));
    if (!peer.ok()) return false;
    peer_ = std::move(*peer);
    return true;
  }

  std::optional<rtde::Package> ReadRequest() {
    std::uint8_t chunk[512];
    for (;;) {
      auto next = parser_.Next();
      if (!next.ok()) return std::nullopt;
      if (next->has_value()) return std::move(**next);
      auto n = peer_.ReadSome(chunk, sizeof(chunk), milliseconds(2000));
      if (!n.ok()) return std::nullopt;
      parser_.Feed(std::span<const std::uint8_t>(chunk, *n));
    }
  }

  void Write(const std::vector<std::uint8_t>& bytes, Writes mode) {
    if (mode == Writes::kWhole) {
      EXPECT_FALSE(peer_.WriteAll(bytes));
      return;
    }
    for (std::uint8_t byte : bytes) {
      EXPECT_FALSE(peer_.WriteAll(std::span<const std::uint8_t>(&byte, 1)));
      // Give the client time to read each byte on its own.
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  // Answers V, v, O and S as the controller does; `types` is the reply to O.
  void AnswerHandshake(Writes mode, std::vector<std::string> types, bool accept_version = true) {
    for (int i = 0; i < 4; ++i) {
      auto request = ReadRequest();
      ASSERT_TRUE(request);
      std::vector<std::uint8_t> reply;
      switch (request->type) {
        case rtde::PackageType::kRequestProtocolVersion:
          reply = rtde::EncodeAccepted(accept_version);
          break;
        case rtde::PackageType::kGetUrControlVersion:
          reply = rtde::EncodeControllerVersion({5, 11, 1, 108318});
          break;
        case rtde::PackageType::kSetupOutputs:
          reply = rtde::EncodeSetupReply({1, types});
          break;
        default:
          reply = rtde::EncodeAccepted(true);
          break;
      }
      Write(rtde::EncodePackage(request->type, reply), mode);
      if (!accept_version) return;
      const bool refused = std::find(types.begin(), types.end(), "NOT_FOUND") != types.end();
      if (request->type == rtde::PackageType::kSetupOutputs && refused) return;
    }
  }

  net::TcpStream& peer() { return peer_; }

 private:
  net::TcpListener listener_;
  net::TcpStream peer_;
  rtde::PackageParser parser_;
};

const std::vector<std::string> kTypes = {"DOUBLE", "VECTOR6D", "VECTOR6D", "VECTOR6D", "VECTOR6D",
                                         "INT32",  "INT32",    "DOUBLE",   "UINT32"};

std::vector<std::uint8_t> DataPackage(double timestamp, double q0) {
  UrState state;
  state.timestamp_s = timestamp;
  state.actual_q[0] = q0;
  state.robot_mode = RobotMode::kRunning;
  std::vector<rtde::Value> values;
  for (const std::string& name : rtde::StateRecipe()) {
    values.push_back(rtde::OutputValueFromState(name, state));
  }
  return rtde::EncodePackage(rtde::PackageType::kDataPackage, rtde::EncodeDataPackage(1, values));
}

RtdeClientConfig ConfigFor(const RawController& controller) {
  RtdeClientConfig config;
  config.port = controller.port();
  config.timeout = milliseconds(2000);
  return config;
}

TEST(RtdeClientTest, HandshakeAndDataWrittenOneByteAtATime) {
  RawController controller;
  std::thread peer([&] {
    ASSERT_TRUE(controller.Accept());
    controller.AnswerHandshake(Writes::kByteByByte, kTypes);
    for (int i = 0; i < 3; ++i)
      controller.Write(DataPackage(0.008 * i, 0.1 * i), Writes::kByteByByte);
  });
  auto client = RtdeClient::Connect(ConfigFor(controller));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  EXPECT_EQ((*client)->controller_version(), "5.11.1.108318");
  for (int i = 0; i < 3; ++i) {
    auto state = (*client)->Receive(milliseconds(2000));
    ASSERT_TRUE(state.ok()) << state.error().ToString();
    EXPECT_DOUBLE_EQ(state->timestamp_s, 0.008 * i);
    EXPECT_DOUBLE_EQ(state->actual_q[0], 0.1 * i);
    EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
  }
  EXPECT_EQ((*client)->packages_received(), 3u);
  peer.join();
}

TEST(RtdeClientTest, SeveralPackagesMergedInOneWriteComeOutInOrder) {
  RawController controller;
  std::thread peer([&] {
    ASSERT_TRUE(controller.Accept());
    controller.AnswerHandshake(Writes::kWhole, kTypes);
    std::vector<std::uint8_t> merged =
        rtde::EncodePackage(rtde::PackageType::kTextMessage,
                            rtde::EncodeTextMessage({"hi", "test", rtde::TextLevel::kInfo}));
    for (int i = 0; i < 20; ++i) {
      auto package = DataPackage(0.002 * i, i);
      merged.insert(merged.end(), package.begin(), package.end());
    }
    controller.Write(merged, Writes::kWhole);
  });
  auto client = RtdeClient::Connect(ConfigFor(controller));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  for (int i = 0; i < 20; ++i) {
    auto state = (*client)->Receive(milliseconds(2000));
    ASSERT_TRUE(state.ok()) << state.error().ToString();
    EXPECT_DOUBLE_EQ(state->actual_q[0], i);
  }
  EXPECT_EQ((*client)->last_text_message().message, "hi");
  peer.join();
}

TEST(RtdeClientTest, PeerClosingMidPackageIsAConnectionClosedError) {
  RawController controller;
  std::thread peer([&] {
    ASSERT_TRUE(controller.Accept());
    controller.AnswerHandshake(Writes::kWhole, kTypes);
    auto package = DataPackage(0, 0);
    package.resize(package.size() / 2);
    controller.Write(package, Writes::kWhole);
    controller.peer().Close();
  });
  auto client = RtdeClient::Connect(ConfigFor(controller));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  peer.join();
  auto state = (*client)->Receive(milliseconds(5000));
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(state.error().message, "connection closed");
}

TEST(RtdeClientTest, RefusedProtocolVersionAndNotFoundVariableFailConnect) {
  {
    RawController controller;
    std::thread peer([&] {
      ASSERT_TRUE(controller.Accept());
      controller.AnswerHandshake(Writes::kWhole, kTypes, /*accept_version=*/false);
    });
    auto client = RtdeClient::Connect(ConfigFor(controller));
    peer.join();
    ASSERT_FALSE(client.ok());
    EXPECT_EQ(client.error().code, ErrorCode::kFailedPrecondition);
  }
  {
    RawController controller;
    std::vector<std::string> types = kTypes;
    types[3] = "NOT_FOUND";
    std::thread peer([&] {
      ASSERT_TRUE(controller.Accept());
      controller.AnswerHandshake(Writes::kWhole, types);
    });
    auto client = RtdeClient::Connect(ConfigFor(controller));
    peer.join();
    ASSERT_FALSE(client.ok());
    EXPECT_EQ(client.error().code, ErrorCode::kNotFound);
    EXPECT_NE(client.error().message.find("target_q"), std::string::npos);
  }
}

TEST(RtdeClientTest, ShutdownWakesABlockedReceiveAndTimeoutsAreTyped) {
  RawController controller;
  std::thread peer([&] {
    ASSERT_TRUE(controller.Accept());
    controller.AnswerHandshake(Writes::kWhole, kTypes);
  });
  auto client = RtdeClient::Connect(ConfigFor(controller));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  peer.join();
  auto quiet = (*client)->Receive(milliseconds(30));
  ASSERT_FALSE(quiet.ok());
  EXPECT_EQ(quiet.error().code, ErrorCode::kDeadlineExceeded);
  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(50));
    (*client)->Shutdown();
  });
  auto woken = (*client)->Receive(milliseconds(10000));
  stopper.join();
  ASSERT_FALSE(woken.ok());
  EXPECT_EQ(woken.error().code, ErrorCode::kFailedPrecondition);
}

TEST(RtdeClientTest, FrequencyOutsideTheControlLoopIsRejectedBeforeConnecting) {
  RtdeClientConfig config;
  config.port = 1;
  config.frequency_hz = 501;
  auto client = RtdeClient::Connect(config);
  ASSERT_FALSE(client.ok());
  EXPECT_EQ(client.error().field, "frequency_hz");
}

}  // namespace
}  // namespace graspd::ur
