// DashboardClient against a raw line peer: the greeting is checked, replies
// are matched against the controller's words, and anything else is an error
// quoting the reply.
#include "robot_bridge/ur/dashboard/dashboard_client.h"

#include <gtest/gtest.h>

#include <thread>

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;

// Accepts one client, sends `greeting`, then answers each command from `replies`.
std::thread ServeLines(net::TcpListener& listener, std::string greeting,
                       std::vector<std::pair<std::string, std::string>> replies) {
  return std::thread([&listener, greeting, replies] {
    auto peer = listener.Accept(milliseconds(2000));
    ASSERT_TRUE(peer.ok());
    ASSERT_FALSE(peer->WriteAll(greeting + "\n"));
    for (const auto& [command, reply] : replies) {
      auto line = peer->ReadLine(milliseconds(2000));
      ASSERT_TRUE(line.ok());
      EXPECT_EQ(*line, command);
      ASSERT_FALSE(peer->WriteAll(reply + "\r\n"));
    }
  });
}

TEST(DashboardClientTest, TypedCommandsCheckTheRepliesText) {
  auto listener = net::TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  std::thread peer = ServeLines(
      *listener, kDashboardGreeting,
      {{"power on", "Powering on"},
       {"brake release", "Brake releasing"},
       {"robotmode", "Robotmode: RUNNING"},
       {"safetystatus", "Safetystatus: PROTECTIVE_STOP"},
       {"unlock protective stop", "Cannot unlock protective stop until 5s after occurrence."},
       {"robotmode", "Robotmode: FLYING"}});
  auto client = DashboardClient::Connect("127.0.0.1", listener->port(), milliseconds(2000));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  EXPECT_FALSE((*client)->PowerOn());
  EXPECT_FALSE((*client)->BrakeRelease());
  auto mode = (*client)->GetRobotMode();
  ASSERT_TRUE(mode.ok());
  EXPECT_EQ(*mode, RobotMode::kRunning);
  auto safety = (*client)->GetSafetyMode();
  ASSERT_TRUE(safety.ok());
  EXPECT_EQ(*safety, SafetyMode::kProtectiveStop);
  MaybeError unlock = (*client)->UnlockProtectiveStop();
  ASSERT_TRUE(unlock);
  EXPECT_EQ(unlock->code, ErrorCode::kFailedPrecondition);
  EXPECT_NE(unlock->message.find("Cannot unlock"), std::string::npos);
  EXPECT_FALSE((*client)->GetRobotMode().ok());
  peer.join();
}

TEST(DashboardClientTest, WrongGreetingAndSilentPeerAreErrors) {
  auto listener = net::TcpListener::Bind("127.0.0.1", 0);
  ASSERT_TRUE(listener.ok());
  std::thread peer = ServeLines(*listener, "SSH-2.0-OpenSSH", {});
  auto client = DashboardClient::Connect("127.0.0.1", listener->port(), milliseconds(2000));
  peer.join();
  ASSERT_FALSE(client.ok());
  EXPECT_EQ(client.error().code, ErrorCode::kFailedPrecondition);

  std::thread quiet([&] {
    auto accepted = listener->Accept(milliseconds(2000));
    ASSERT_TRUE(accepted.ok());
    std::this_thread::sleep_for(milliseconds(200));
  });
  auto silent = DashboardClient::Connect("127.0.0.1", listener->port(), milliseconds(50));
  quiet.join();
  ASSERT_FALSE(silent.ok());
  EXPECT_EQ(silent.error().code, ErrorCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace graspd::ur
