// graspd-bridge attaches to a graspd that requires mutual TLS and tokens: with
// its bridge token it attaches; with a token that may not Attach it never does.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "core/common/check.h"
#include "graspd/v1/robot_service.grpc.pb.h"
#include "robot_bridge/bridge/bridge_arm.h"
#include "robot_bridge/bridge/bridge_session.h"
#include "robot_bridge/bridge/graspd_link.h"
#include "robot_bridge/sim/controller/ur_controller_sim.h"
#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"
#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"

namespace graspd::bridge {
namespace {

using namespace std::chrono_literals;
using graspd::testing::TestCertificates;
namespace st = server::testing;

class BridgeTlsTest : public ::testing::Test {
 protected:
  BridgeTlsTest() {
    server::ServerConfig config = st::TestConfig();
    config.robot.heartbeat_period_ms = 50;
    config.robot.heartbeat_timeout_ms = 500;
    config.tls.cert_file = certs_.server_cert();
    config.tls.key_file = certs_.server_key();
    config.tls.client_ca_file = certs_.ca_cert();
    config.auth.tokens_file = st::WriteTokenFile(certs_);
    server_ = std::make_unique<st::TestServer>(config);
    ur::UrControllerSimConfig sim;
    sim.rtde_port = sim.primary_port = sim.secondary_port = sim.dashboard_port = 0;
    auto ur = ur::UrControllerSim::Start(sim);
    GRASPD_CHECK_MSG(ur.ok(), "cannot start the UR simulator");
    ur_ = std::move(ur).value();
    OnRobotRgSimConfig rg;
    rg.port = 0;
    auto gripper = OnRobotRgSim::Start(rg);
    GRASPD_CHECK_MSG(gripper.ok(), "cannot start the gripper simulator");
    rg_ = std::move(gripper).value();
  }
  ~BridgeTlsTest() override {
    if (bridge_ != nullptr) {
      bridge_->Stop();
      bridge_thread_.join();
    }
  }

  CellConfig Cell(const std::string& token) const {
    CellConfig cell;
    cell.robot_name = "cell-1";
    cell.graspd_address = "localhost:" + std::to_string(server_->server().port());
    cell.heartbeat_period_ms = 50;
    cell.reconnect_backoff_ms = 100;
    cell.state_period_ms = 50;
    cell.graspd_tls = {certs_.ca_cert(), certs_.client_cert(), certs_.client_key(), ""};
    cell.graspd_token_file = certs_.WriteFile("bridge.token", token + "\n");
    ArmCellConfig arm;
    arm.name = "left";
    arm.rtde_port = ur_->rtde_port();
    arm.dashboard_port = ur_->dashboard_port();
    arm.script_port = ur_->secondary_port();
    arm.reverse_port = arm.trajectory_port = arm.script_command_port = 0;
    arm.watchdog_ms = 500;
    arm.gripper_port = rg_->port();
    cell.arms.push_back(arm);
    return cell;
  }
  void StartBridge(const CellConfig& cell) {
    Result<GraspdLink> link = LoadGraspdLink(cell);
    ASSERT_TRUE(link.ok()) << link.error().ToString();
    std::vector<std::unique_ptr<BridgeArm>> arms;
    auto arm = MakeUrBridgeArm(cell.arms[0], cell);
    ASSERT_TRUE(arm.ok()) << arm.error().ToString();
    arms.push_back(std::move(arm).value());
    bridge_ = std::make_unique<BridgeSession>(cell, std::move(arms), std::move(link).value());
    bridge_thread_ = std::thread([this] { bridge_->Run(); });
  }
  // Robots graspd lists to an operator over mutual TLS; -1 when the call fails.
  int ListedRobots() const {
    auto channel = grpc::CreateChannel(
        "localhost:" + std::to_string(server_->server().port()),
        st::TlsCredentials(certs_.ca_cert(), certs_.client_cert(), certs_.client_key()));
    auto stub = v1::RobotService::NewStub(channel);
    grpc::ClientContext context;
    st::SetShortDeadline(context);
    st::AddToken(context, st::kOperatorToken);
    v1::ListRobotsResponse list;
    return stub->ListRobots(&context, {}, &list).ok() ? list.robots_size() : -1;
  }

  TestCertificates certs_;
  std::unique_ptr<st::TestServer> server_;
  std::unique_ptr<ur::UrControllerSim> ur_;
  std::unique_ptr<OnRobotRgSim> rg_;
  std::unique_ptr<BridgeSession> bridge_;
  std::thread bridge_thread_;
};

TEST_F(BridgeTlsTest, AttachesOverMutualTlsWithItsBridgeToken) {
  StartBridge(Cell(st::kBridgeToken));
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (ListedRobots() != 1 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(ListedRobots(), 1);
  EXPECT_TRUE(bridge_->status().attached);
  EXPECT_EQ(server_->log_text().find(st::kBridgeToken), std::string::npos);
}

TEST_F(BridgeTlsTest, AnOperatorTokenCannotAttach) {
  StartBridge(Cell(st::kOperatorToken));
  std::this_thread::sleep_for(1500ms);  // several reconnect attempts (100 ms back-off)
  EXPECT_EQ(ListedRobots(), 0);
  EXPECT_EQ(bridge_->status().attach_count, 0);
}

}  // namespace
}  // namespace graspd::bridge
