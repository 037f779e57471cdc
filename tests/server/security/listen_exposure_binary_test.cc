// The graspd executable on an address the network can reach (0.0.0.0, port 0:
// the refusal comes before binding): robot control needs TLS + tokens, or
// robot.enabled: false, or an explicit insecure_robot_control that is logged;
// tokens are never checked in plaintext there. Loopback keeps working as before.
#include <sys/wait.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "tests/server/graspd_process.h"
#include "tests/server/security/security_test_support.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::GraspdProcess;
using graspd::testing::TestCertificates;

std::string LogPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("listen_exposure_" + name + ".log")).string();
}

// Port from "graspd listening on port N", or nullopt when graspd exited instead.
std::optional<int> ListeningPort(GraspdProcess& graspd) {
  const std::optional<std::string> line = graspd.ReadLine();
  if (!line || line->rfind("graspd listening on port ", 0) != 0) return std::nullopt;
  return std::stoi(line->substr(25));
}

struct Refusal {
  bool started = false;
  int exit_code = -1;
  std::string err;
};

Refusal RunToExit(const std::vector<std::string>& args, const std::string& name) {
  const std::string log = LogPath(name);
  GraspdProcess graspd(GRASPD_BINARY, args, log);
  Refusal r;
  r.started = ListeningPort(graspd).has_value();
  const int status = graspd.Terminate();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = graspd::testing::ReadFileBytes(log);
  return r;
}

TEST(ListenExposureBinaryTest, RobotControlOnANetworkAddressWithoutCredentialsIsRefused) {
  const Refusal r = RunToExit({"--listen-address", "0.0.0.0:0"}, "plain");
  EXPECT_FALSE(r.started) << "graspd offered robot control to the network without credentials";
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("listen_address: robot control on the non-loopback address '0.0.0.0:0' "
                       "needs tls.cert_file + tls.key_file and auth.tokens_file"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("robot.enabled: false"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("insecure_robot_control"), std::string::npos) << r.err;
}

TEST(ListenExposureBinaryTest, TokensInPlaintextOnANetworkAddressAreRefused) {
  TestCertificates certs;
  const std::string tokens = WriteTokenFile(certs);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--robot-enabled", "false"},
        std::vector<std::string>{"--insecure-robot-control", "true"}}) {
    std::vector<std::string> args = {"--listen-address", "0.0.0.0:0", "--auth-tokens-file", tokens};
    args.insert(args.end(), extra.begin(), extra.end());
    const Refusal r = RunToExit(args, "tokens");
    EXPECT_FALSE(r.started) << "tokens were accepted in plaintext on 0.0.0.0";
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("auth.tokens_file: bearer tokens would cross the network in plaintext "
                         "on listen_address '0.0.0.0:0': set tls.cert_file and tls.key_file"),
              std::string::npos)
        << r.err;
  }
}

// RobotService/<method> on 127.0.0.1:port (0.0.0.0 includes loopback).
grpc::Status EmergencyStopOn(int port, std::shared_ptr<grpc::ChannelCredentials> credentials,
                             const std::string& token = "") {
  auto channel = grpc::CreateChannel("127.0.0.1:" + std::to_string(port), credentials);
  auto stub = v1::RobotService::NewStub(channel);
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::EmergencyStopRequest request;
  request.set_robot("cell-1");
  v1::EmergencyStopResponse response;
  return stub->EmergencyStop(&context, request, &response);
}

TEST(ListenExposureBinaryTest, PlanningOnlyStartsAndRefusesEveryRobotCall) {
  GraspdProcess graspd(GRASPD_BINARY, {"--listen-address", "0.0.0.0:0", "--robot-enabled", "false"},
                       LogPath("planning_only"));
  const std::optional<int> port = ListeningPort(graspd);
  ASSERT_TRUE(port.has_value()) << graspd::testing::ReadFileBytes(LogPath("planning_only"));
  const grpc::Status stop = EmergencyStopOn(*port, grpc::InsecureChannelCredentials());
  EXPECT_EQ(stop.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(stop.error_message(), "robot control is off on this graspd (robot.enabled: false)");

  auto stub = v1::RobotService::NewStub(grpc::CreateChannel("127.0.0.1:" + std::to_string(*port),
                                                            grpc::InsecureChannelCredentials()));
  {
    grpc::ClientContext context;
    SetShortDeadline(context);
    auto stream = stub->Attach(&context);
    v1::AttachRequest announce;
    announce.mutable_announce()->set_robot_name("cell-1");
    stream->Write(announce);
    v1::AttachResponse ignored;
    EXPECT_FALSE(stream->Read(&ignored));
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  }
  {
    grpc::ClientContext context;
    SetShortDeadline(context);
    v1::PickRequest request;
    request.set_robot("cell-1");
    auto reader = stub->Pick(&context, request);
    v1::PickResponse ignored;
    EXPECT_FALSE(reader->Read(&ignored));
    EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  }
  EXPECT_EQ(WEXITSTATUS(graspd.Terminate()), 0);
}

TEST(ListenExposureBinaryTest, InsecureRobotControlStartsAndSaysSoOnEveryStart) {
  for (int start = 0; start < 2; ++start) {
    const std::string log = LogPath("insecure");
    GraspdProcess graspd(
        GRASPD_BINARY, {"--listen-address", "0.0.0.0:0", "--insecure-robot-control", "true"}, log);
    const std::optional<int> port = ListeningPort(graspd);
    ASSERT_TRUE(port.has_value()) << graspd::testing::ReadFileBytes(log);
    EXPECT_EQ(EmergencyStopOn(*port, grpc::InsecureChannelCredentials()).error_code(),
              grpc::StatusCode::NOT_FOUND);  // robot control is on: no such robot attached
    graspd.Terminate();
    const std::string err = graspd::testing::ReadFileBytes(log);
    EXPECT_NE(err.find("insecure_robot_control"), std::string::npos) << err;
    EXPECT_NE(err.find("anyone who can reach this port"), std::string::npos) << err;
  }
}

TEST(ListenExposureBinaryTest, TlsAndTokensAllowRobotControlOnANetworkAddress) {
  TestCertificates certs;
  const std::string log = LogPath("tls_tokens");
  GraspdProcess graspd(
      GRASPD_BINARY,
      {"--listen-address", "0.0.0.0:0", "--tls-cert-file", certs.server_cert(), "--tls-key-file",
       certs.server_key(), "--auth-tokens-file", WriteTokenFile(certs)},
      log);
  const std::optional<int> port = ListeningPort(graspd);
  ASSERT_TRUE(port.has_value()) << graspd::testing::ReadFileBytes(log);
  EXPECT_EQ(EmergencyStopOn(*port, TlsCredentials(certs.ca_cert()), kOperatorToken).error_code(),
            grpc::StatusCode::NOT_FOUND);
  graspd.Terminate();
  EXPECT_EQ(graspd::testing::ReadFileBytes(log).find("insecure_robot_control"), std::string::npos);
}

TEST(ListenExposureBinaryTest, LoopbackNeedsNoCredentials) {
  const std::string log = LogPath("loopback");
  GraspdProcess graspd(GRASPD_BINARY, {"--listen-address", "127.0.0.1:0"}, log);
  const std::optional<int> port = ListeningPort(graspd);
  ASSERT_TRUE(port.has_value()) << graspd::testing::ReadFileBytes(log);
  EXPECT_EQ(EmergencyStopOn(*port, grpc::InsecureChannelCredentials()).error_code(),
            grpc::StatusCode::NOT_FOUND);
}

}  // namespace
}  // namespace graspd::server::testing
