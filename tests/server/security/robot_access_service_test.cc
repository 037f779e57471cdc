// Robot identity on a real graspd with tokens: an entry's `robots` list limits
// the robots its bridge may announce and its operator may pick with or stop;
// an entry without the list may use every robot; every Attach, Pick and
// EmergencyStop decision leaves a robot_audit log line naming the client.
#include <gtest/gtest.h>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "tests/server/robot/fake_bridge_stream.h"  // Cell
#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::TestCertificates;

constexpr char kCell1BridgeToken[] = "cell-1-bridge-token-0123456789";
constexpr char kAnyBridgeToken[] = "any-bridge-token-0123456789";
constexpr char kCell1OperatorToken[] = "cell-1-operator-token-0123456789";
constexpr char kAnyOperatorToken[] = "any-operator-token-0123456789";

std::string RobotTokenFile(const TestCertificates& certs) {
  std::string yaml = "tokens:\n";
  yaml.append("  - {name: cell-1-bridge, token: \"").append(kCell1BridgeToken);
  yaml.append("\", roles: [bridge], robots: [cell-1]}\n");
  yaml.append("  - {name: any-bridge, token: \"").append(kAnyBridgeToken);
  yaml.append("\", roles: [bridge]}\n");
  yaml.append("  - {name: cell-1-operator, token: \"").append(kCell1OperatorToken);
  yaml.append("\", roles: [operator], robots: [cell-1]}\n");
  yaml.append("  - {name: any-operator, token: \"").append(kAnyOperatorToken);
  yaml.append("\", roles: [operator]}\n");
  return certs.WriteFile("robot_tokens.yaml", yaml);
}

// A bridge's Attach stream: announces `robot` with `token`; attached() says
// whether graspd answered "attached". The stream stays open until destroyed.
class Bridge {
 public:
  Bridge(const std::shared_ptr<grpc::Channel>& channel, const std::string& token,
         const std::string& robot)
      : stub_(v1::RobotService::NewStub(channel)) {
    SetShortDeadline(context_);
    AddToken(context_, token);
    stream_ = stub_->Attach(&context_);
    v1::AttachRequest announce;
    *announce.mutable_announce() = Cell(robot);
    stream_->Write(announce);
    v1::AttachResponse response;
    attached_ = stream_->Read(&response) && response.has_attached();
    if (!attached_) status_ = stream_->Finish();
  }
  ~Bridge() {
    if (attached_) {
      context_.TryCancel();
      stream_->Finish();
    }
  }
  bool attached() const { return attached_; }
  const grpc::Status& status() const { return status_; }

 private:
  std::unique_ptr<v1::RobotService::Stub> stub_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::AttachRequest, v1::AttachResponse>> stream_;
  bool attached_ = false;
  grpc::Status status_;
};

grpc::Status EmergencyStop(const std::shared_ptr<grpc::Channel>& channel, const std::string& token,
                           const std::string& robot) {
  auto stub = v1::RobotService::NewStub(channel);
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::EmergencyStopRequest request;
  request.set_robot(robot);
  v1::EmergencyStopResponse response;
  return stub->EmergencyStop(&context, request, &response);
}

grpc::Status Pick(const std::shared_ptr<grpc::Channel>& channel, const std::string& token,
                  const std::string& robot) {
  auto stub = v1::RobotService::NewStub(channel);
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::PickRequest request;
  request.set_robot(robot);
  auto reader = stub->Pick(&context, request);
  v1::PickResponse ignored;
  while (reader->Read(&ignored)) {
  }
  return reader->Finish();
}

class RobotAccessServiceTest : public ::testing::Test {
 protected:
  ServerConfig Config() const {
    ServerConfig config = TestConfig();
    config.auth.tokens_file = RobotTokenFile(certs_);
    return config;
  }
  TestCertificates certs_;
};

TEST_F(RobotAccessServiceTest, ABridgeMayAnnounceOnlyTheRobotsItsEntryLists) {
  TestServer server(Config());
  {
    const Bridge impostor(OwnConnection(server.address()), kCell1BridgeToken, "cell-2");
    EXPECT_FALSE(impostor.attached()) << "cell-1's bridge token attached robot cell-2";
    EXPECT_EQ(impostor.status().error_code(), grpc::StatusCode::PERMISSION_DENIED);
    EXPECT_EQ(impostor.status().error_message(),
              "robot: client 'cell-1-bridge' may not use robot 'cell-2' (not in the robots of "
              "its auth.tokens_file entry)");
  }
  const Bridge own(OwnConnection(server.address()), kCell1BridgeToken, "cell-1");
  EXPECT_TRUE(own.attached()) << own.status().error_message();
  const Bridge unlimited(OwnConnection(server.address()), kAnyBridgeToken, "cell-2");
  EXPECT_TRUE(unlimited.attached()) << unlimited.status().error_message();
}

TEST_F(RobotAccessServiceTest, ALimitedOperatorMayPickAndStopOnlyItsRobots) {
  TestServer server(Config());
  const Bridge cell2(OwnConnection(server.address()), kAnyBridgeToken, "cell-2");
  ASSERT_TRUE(cell2.attached()) << cell2.status().error_message();

  const grpc::Status stop =
      EmergencyStop(OwnConnection(server.address()), kCell1OperatorToken, "cell-2");
  EXPECT_EQ(stop.error_code(), grpc::StatusCode::PERMISSION_DENIED) << stop.error_message();
  EXPECT_NE(stop.error_message().find("client 'cell-1-operator' may not use robot 'cell-2'"),
            std::string::npos)
      << stop.error_message();
  EXPECT_EQ(Pick(OwnConnection(server.address()), kCell1OperatorToken, "cell-2").error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
  // Its own robot passes the check (cell-1 is not attached: NOT_FOUND from the handler).
  EXPECT_EQ(
      EmergencyStop(OwnConnection(server.address()), kCell1OperatorToken, "cell-1").error_code(),
      grpc::StatusCode::NOT_FOUND);
  // An entry without `robots` may stop any robot.
  const grpc::Status any =
      EmergencyStop(OwnConnection(server.address()), kAnyOperatorToken, "cell-2");
  EXPECT_NE(any.error_code(), grpc::StatusCode::PERMISSION_DENIED) << any.error_message();
  EXPECT_NE(any.error_code(), grpc::StatusCode::NOT_FOUND) << any.error_message();
}

TEST_F(RobotAccessServiceTest, AttachPickAndEmergencyStopAreAuditedWithTheClientName) {
  TestServer server(Config());
  {
    const Bridge cell1(OwnConnection(server.address()), kCell1BridgeToken, "cell-1");
    ASSERT_TRUE(cell1.attached());
    const Bridge impostor(OwnConnection(server.address()), kCell1BridgeToken, "cell-9");
    ASSERT_FALSE(impostor.attached());
    EmergencyStop(OwnConnection(server.address()), kCell1OperatorToken, "cell-9");
    Pick(OwnConnection(server.address()), kAnyOperatorToken, "cell-7");
  }
  const std::string log = server.log_text();
  for (const char* line : {"robot_audit action=attach client=cell-1-bridge",
                           "robot=cell-1 outcome=OK", "robot=cell-9 outcome=PERMISSION_DENIED",
                           "robot_audit action=emergency_stop "
                           "client=cell-1-operator",
                           "robot_audit action=pick client=any-operator"}) {
    EXPECT_NE(log.find(line), std::string::npos) << "no '" << line << "' in\n" << log;
  }
  // Tokens never reach the log.
  EXPECT_EQ(log.find("token-0123456789"), std::string::npos);
}

}  // namespace
}  // namespace graspd::server::testing
