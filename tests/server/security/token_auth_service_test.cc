// Per-client tokens on a real graspd (plaintext and TLS): no or unknown token ->
// UNAUTHENTICATED, a token without the role -> PERMISSION_DENIED, the right role
// works, health needs none, and a refused call never reaches a handler.
#include <atomic>

#include <gtest/gtest.h>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::TestCertificates;

class TokenAuthServiceTest : public ::testing::Test {
 protected:
  ServerConfig TokenConfig() const {
    ServerConfig config = TestConfig();
    config.auth.tokens_file = tokens_file_;
    return config;
  }
  ServiceHooks CountingHooks() {
    ServiceHooks hooks;
    hooks.before_plan = [this] { ++plans_reached_; };
    return hooks;
  }
  static grpc::Status Plan(TestServer& server, const std::string& token,
                           const v1::PlanGraspsRequest& request = {}) {
    grpc::ClientContext context;
    SetShortDeadline(context);
    AddToken(context, token);
    v1::PlanGraspsResponse response;
    return server.stub().PlanGrasps(&context, request, &response);
  }
  static grpc::Status Attach(const std::shared_ptr<grpc::Channel>& channel,
                             const std::string& token) {
    auto stub = v1::RobotService::NewStub(channel);
    grpc::ClientContext context;
    SetShortDeadline(context);
    AddToken(context, token);
    auto stream = stub->Attach(&context);
    stream->WritesDone();
    v1::AttachResponse ignored;
    while (stream->Read(&ignored)) {
    }
    return stream->Finish();
  }
  static grpc::Status Pick(const std::shared_ptr<grpc::Channel>& channel,
                           const std::string& token) {
    auto stub = v1::RobotService::NewStub(channel);
    grpc::ClientContext context;
    SetShortDeadline(context);
    AddToken(context, token);
    v1::PickRequest request;
    request.set_robot("no-such-cell");
    auto reader = stub->Pick(&context, request);
    v1::PickResponse ignored;
    while (reader->Read(&ignored)) {
    }
    return reader->Finish();
  }
  static grpc::Status EmergencyStop(const std::shared_ptr<grpc::Channel>& channel,
                                    const std::string& token) {
    auto stub = v1::RobotService::NewStub(channel);
    grpc::ClientContext context;
    SetShortDeadline(context);
    AddToken(context, token);
    v1::EmergencyStopRequest request;
    request.set_robot("no-such-cell");
    v1::EmergencyStopResponse response;
    return stub->EmergencyStop(&context, request, &response);
  }

  TestCertificates certs_;
  std::string tokens_file_ = WriteTokenFile(certs_);
  std::atomic<int> plans_reached_{0};
};

TEST_F(TokenAuthServiceTest, MissingOrUnknownTokenIsUnauthenticatedAndNeverReachesAHandler) {
  TestServer server(TokenConfig(), CountingHooks());
  const std::filesystem::path path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const v1::PlanGraspsRequest valid = CloudFileRequest(graspd::testing::ReadFileBytes(path));
  for (const std::string token : {"", "unknown-token-0123456789", "planner-token-012345678"}) {
    const grpc::Status status = Plan(server, token, valid);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED) << "token '" << token << "'";
  }
  // A header that is not "Bearer <token>" (the raw token) is refused too.
  {
    grpc::ClientContext context;
    SetShortDeadline(context);
    context.AddMetadata("authorization", kPlannerToken);
    v1::PlanGraspsResponse response;
    EXPECT_EQ(server.stub().PlanGrasps(&context, valid, &response).error_code(),
              grpc::StatusCode::UNAUTHENTICATED);
  }
  // No handler ran: no call log line, no plan started on a worker.
  EXPECT_EQ(server.log_text().find("PlanGrasps"), std::string::npos) << server.log_text();
  EXPECT_EQ(plans_reached_.load(), 0);
  EXPECT_EQ(server.server().counters().plans_started.load(), 0u);
  // The token never appears in the log.
  EXPECT_EQ(server.log_text().find("token-0123456789"), std::string::npos);

  // The planner's token plans (and the same server logged that call).
  const grpc::Status ok = Plan(server, kPlannerToken, valid);
  EXPECT_TRUE(ok.ok()) << ok.error_message();
  EXPECT_EQ(plans_reached_.load(), 1);
  EXPECT_NE(server.log_text().find("PlanGrasps"), std::string::npos);
  EXPECT_EQ(server.log_text().find(kPlannerToken), std::string::npos);
}

TEST_F(TokenAuthServiceTest, RolesDecideWhichRobotCallsAreAllowed) {
  TestServer server(TokenConfig());
  const auto channel = [&server] { return OwnConnection(server.address()); };
  const grpc::Status operator_attach = Attach(channel(), kOperatorToken);
  EXPECT_EQ(operator_attach.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_NE(operator_attach.error_message().find("operator-1"), std::string::npos);
  EXPECT_EQ(Pick(channel(), kBridgeToken).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(Pick(channel(), kPlannerToken).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(Attach(channel(), "").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(server.log_text().find("RobotService"), std::string::npos) << server.log_text();
  // The operator's Pick reaches the handler (which refuses the empty request).
  const grpc::Status operator_pick = Pick(channel(), kOperatorToken);
  EXPECT_NE(operator_pick.error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_NE(operator_pick.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_NE(server.log_text().find("RobotService/Pick"), std::string::npos);
  // Every valid token may stop a robot; no token may not.
  for (const char* token : {kPlannerToken, kOperatorToken, kBridgeToken}) {
    EXPECT_EQ(EmergencyStop(channel(), token).error_code(), grpc::StatusCode::NOT_FOUND) << token;
  }
  EXPECT_EQ(EmergencyStop(channel(), "").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  // The bridge token passes the check (the stream then ends without a hello).
  EXPECT_NE(Attach(channel(), kBridgeToken).error_code(), grpc::StatusCode::PERMISSION_DENIED);
}

TEST_F(TokenAuthServiceTest, AConnectionServesTheClientOfItsFirstToken) {
  TestServer server(TokenConfig());
  auto channel = OwnConnection(server.address());
  EXPECT_EQ(EmergencyStop(channel, kPlannerToken).error_code(), grpc::StatusCode::NOT_FOUND);
  // Another client's token on the same connection would act as planner-1.
  const grpc::Status other = EmergencyStop(channel, kOperatorToken);
  EXPECT_EQ(other.error_code(), grpc::StatusCode::UNAUTHENTICATED) << other.error_message();
  EXPECT_EQ(other.error_message(),
            "this connection already carries another client's token: use one connection per "
            "token");
  EXPECT_EQ(EmergencyStop(channel, kPlannerToken).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(CheckHealth(channel, ""), 1);  // health needs no token
  EXPECT_EQ(EmergencyStop(OwnConnection(server.address()), kOperatorToken).error_code(),
            grpc::StatusCode::NOT_FOUND);
}

TEST_F(TokenAuthServiceTest, HealthNeedsNoTokenEvenWithAWrongOne) {
  TestServer server(TokenConfig());
  EXPECT_EQ(CheckHealth(server.channel(), ""), 1);
  EXPECT_EQ(CheckHealth(server.channel(), kPlanningServiceName), 1);
}

TEST_F(TokenAuthServiceTest, TokensOverMutualTls) {
  ServerConfig config = TokenConfig();
  config.tls.cert_file = certs_.server_cert();
  config.tls.key_file = certs_.server_key();
  config.tls.client_ca_file = certs_.ca_cert();
  TestServer server(config);
  const auto channel = [&server, this] {
    return OwnConnection(
        "localhost:" + std::to_string(server.server().port()),
        TlsCredentials(certs_.ca_cert(), certs_.client_cert(), certs_.client_key()));
  };
  EXPECT_EQ(CheckHealth(channel(), ""), 1);
  EXPECT_EQ(Pick(channel(), kBridgeToken).error_code(), grpc::StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(EmergencyStop(channel(), kPlannerToken).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(EmergencyStop(channel(), "").error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

}  // namespace
}  // namespace graspd::server::testing
