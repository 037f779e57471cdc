#include "robot_bridge/sim/controller/primary_interface_server.h"

#include <gtest/gtest.h>

#include <thread>

#include "robot_bridge/ur/primary/primary_client.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

TEST(UrScriptCollector, ProgramsAndLinesWhateverTheSplit) {
  const std::string text =
      "stopj(2)\r\ndef prog():\n  if True:\n    textmsg(\"x\")\n  end\nend\nsec s():\nend\n";
  for (std::size_t chunk : {std::size_t{1}, std::size_t{5}, text.size()}) {
    UrScriptCollector collector;
    std::vector<std::string> scripts;
    for (std::size_t at = 0; at < text.size(); at += chunk) {
      auto done = collector.Append(std::string_view(text).substr(at, chunk));
      ASSERT_TRUE(done.ok());
      scripts.insert(scripts.end(), done->begin(), done->end());
    }
    ASSERT_EQ(scripts.size(), 3u);
    EXPECT_EQ(scripts[0], "stopj(2)\n");
    EXPECT_EQ(scripts[1], "def prog():\n  if True:\n    textmsg(\"x\")\n  end\nend\n");
    EXPECT_EQ(scripts[2], "sec s():\nend\n");
  }
}

TEST(UrScriptCollector, UnendingProgramIsBounded) {
  UrScriptCollector collector;
  ASSERT_TRUE(collector.Append("def forever():\n").ok());
  const std::string chunk(64 * 1024, 'x');
  bool refused = false;
  for (int i = 0; i < 20 && !refused; ++i) {
    auto done = collector.Append(chunk + "\n");
    refused = !done.ok();
    if (refused) {
      EXPECT_EQ(done.error().code, ErrorCode::kResourceExhausted);
    }
  }
  EXPECT_TRUE(refused);
}

class PrimaryServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SimulatedUrArmConfig config;
    config.initial_mode = RobotMode::kRunning;
    config.initial_q = {0.1, -1.2, 1.3, -1.4, -1.5, 0.6};
    arm_ = std::make_unique<SimulatedUrArm>(config);
    PrimaryVersion version;
    version.minor = 11;
    version.bugfix = 1;
    version.build = 108318;
    auto server = PrimaryInterfaceServer::Start(*arm_, "127.0.0.1", 0, version,
                                                [this](const std::string& script) {
                                                  std::lock_guard<std::mutex> lock(mu_);
                                                  scripts_.push_back(script);
                                                });
    ASSERT_TRUE(server.ok()) << server.error().ToString();
    server_ = std::move(server).value();
  }
  std::size_t ScriptCount() {
    std::lock_guard<std::mutex> lock(mu_);
    return scripts_.size();
  }

  std::unique_ptr<SimulatedUrArm> arm_;
  std::unique_ptr<PrimaryInterfaceServer> server_;
  std::mutex mu_;
  std::vector<std::string> scripts_;
};

TEST_F(PrimaryServerTest, VersionOnConnectThenStateOfTheArm) {
  auto client = PrimaryClient::Connect("127.0.0.1", server_->port(), milliseconds(2000));
  ASSERT_TRUE(client.ok()) << client.error().ToString();
  EXPECT_EQ((*client)->controller_version(), "5.11.1.108318");
  auto state = (*client)->ReadState(milliseconds(2000));
  ASSERT_TRUE(state.ok()) << state.error().ToString();
  EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
  EXPECT_TRUE(state->power_on);
  EXPECT_FALSE(state->protective_stopped);
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_DOUBLE_EQ(state->q_actual[j], arm_->Snapshot().actual_q[j]);
  arm_->TriggerProtectiveStop();
  // The next packages show it (within a couple of 100 ms periods).
  bool seen = false;
  for (int i = 0; i < 5 && !seen; ++i) {
    auto next = (*client)->ReadState(milliseconds(2000));
    ASSERT_TRUE(next.ok());
    seen = next->protective_stopped;
  }
  EXPECT_TRUE(seen);
}

TEST_F(PrimaryServerTest, ScriptsReachTheHandler) {
  auto client = PrimaryClient::Connect("127.0.0.1", server_->port(), milliseconds(2000));
  ASSERT_TRUE(client.ok());
  ASSERT_FALSE((*client)->SendScript("def p():\n  stopj(2)\nend"));
  ASSERT_FALSE((*client)->SendScript("stopj(1)\n"));
  const auto deadline = Clock::now() + milliseconds(3000);
  while (ScriptCount() < 2 && Clock::now() < deadline) std::this_thread::sleep_for(milliseconds(5));
  std::lock_guard<std::mutex> lock(mu_);
  ASSERT_EQ(scripts_.size(), 2u);
  EXPECT_EQ(scripts_[0], "def p():\n  stopj(2)\nend\n");
  EXPECT_EQ(scripts_[1], "stopj(1)\n");
}

TEST_F(PrimaryServerTest, DroppedClientsSeeClosedAndCanReconnect) {
  auto client = PrimaryClient::Connect("127.0.0.1", server_->port(), milliseconds(2000));
  ASSERT_TRUE(client.ok());
  ASSERT_TRUE((*client)->ReadState(milliseconds(2000)).ok());
  server_->DropConnections();
  Result<PrimaryRobotState> state = PrimaryRobotState{};
  for (int i = 0; i < 10 && state.ok(); ++i) state = (*client)->ReadState(milliseconds(2000));
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().message, "connection closed");
  auto again = PrimaryClient::Connect("127.0.0.1", server_->port(), milliseconds(2000));
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  EXPECT_TRUE((*again)->ReadState(milliseconds(2000)).ok());
}

}  // namespace
}  // namespace graspd::ur
