// TLS and mutual TLS on a real graspd: a TLS call works, a plaintext client
// cannot reach it, client certificates are required and checked against
// tls.client_ca_file, and bad PEM files fail Start() naming their key.
#include <sys/stat.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::TestCertificates;

class TlsServerTest : public ::testing::Test {
 protected:
  ServerConfig TlsConfig(bool mutual) const {
    ServerConfig config = TestConfig();
    config.tls.cert_file = certs_.server_cert();
    config.tls.key_file = certs_.server_key();
    if (mutual) config.tls.client_ca_file = certs_.ca_cert();
    return config;
  }
  static std::shared_ptr<grpc::Channel> Channel(const std::string& target,
                                                std::shared_ptr<grpc::ChannelCredentials> creds) {
    return grpc::CreateChannel(target, std::move(creds));
  }
  // The error Start() returns for `config`, "" when it started.
  static std::string StartError(ServerConfig config) {
    GraspdServer server(std::move(config));
    Result<int> port = server.Start();
    server.Shutdown();
    return port.ok() ? "" : port.error().ToString();
  }

  TestCertificates certs_;
};

TEST_F(TlsServerTest, TlsHealthAndPlanWorkWithTheCaAsRoots) {
  TestServer server(TlsConfig(/*mutual=*/false));
  const std::string target = "127.0.0.1:" + std::to_string(server.server().port());
  auto channel = Channel(target, TlsCredentials(certs_.ca_cert()));
  EXPECT_EQ(CheckHealth(channel, ""), 1);
  // The certificate's DNS name works too.
  EXPECT_EQ(CheckHealth(Channel("localhost:" + std::to_string(server.server().port()),
                                TlsCredentials(certs_.ca_cert())),
                        ""),
            1);
  // A handler runs behind TLS: an empty request reaches validation.
  auto stub = v1::GraspPlanningService::NewStub(channel);
  grpc::ClientContext context;
  SetShortDeadline(context);
  v1::PlanGraspsResponse response;
  EXPECT_EQ(stub->PlanGrasps(&context, v1::PlanGraspsRequest(), &response).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
}

TEST_F(TlsServerTest, PlaintextClientCannotReachTlsServer) {
  TestServer server(TlsConfig(/*mutual=*/false));
  // TestServer's own channel is plaintext.
  EXPECT_EQ(CheckHealth(server.channel(), ""), -1);
  grpc::ClientContext context;
  SetShortDeadline(context);
  v1::PlanGraspsResponse response;
  const grpc::Status status =
      server.stub().PlanGrasps(&context, v1::PlanGraspsRequest(), &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAVAILABLE) << status.error_message();
  EXPECT_EQ(server.log_text().find("PlanGrasps"), std::string::npos);
}

TEST_F(TlsServerTest, ServerCertificateFromAnotherCaIsRefusedByTheClient) {
  TestServer server(TlsConfig(/*mutual=*/false));
  auto channel = Channel("127.0.0.1:" + std::to_string(server.server().port()),
                         TlsCredentials(certs_.rogue_ca_cert()));
  EXPECT_EQ(CheckHealth(channel, ""), -1);
}

TEST_F(TlsServerTest, MutualTlsRequiresAClientCertificateFromTheClientCa) {
  TestServer server(TlsConfig(/*mutual=*/true));
  const std::string target = "127.0.0.1:" + std::to_string(server.server().port());
  EXPECT_EQ(CheckHealth(Channel(target, TlsCredentials(certs_.ca_cert())), ""), -1)
      << "no client certificate";
  EXPECT_EQ(CheckHealth(Channel(target, TlsCredentials(certs_.ca_cert(), certs_.rogue_client_cert(),
                                                       certs_.rogue_client_key())),
                        ""),
            -1)
      << "client certificate from a rogue CA";
  EXPECT_EQ(CheckHealth(Channel(target, TlsCredentials(certs_.ca_cert(), certs_.client_cert(),
                                                       certs_.client_key())),
                        ""),
            1);
}

TEST_F(TlsServerTest, BadPemFailsStartNamingTheKey) {
  const std::string garbage = certs_.WriteFile("garbage.pem", "not a certificate\n");
  ServerConfig config = TlsConfig(false);
  config.tls.cert_file = garbage;
  EXPECT_NE(StartError(config).find("tls.cert_file"), std::string::npos);
  config = TlsConfig(false);
  config.tls.key_file = garbage;
  EXPECT_NE(StartError(config).find("tls.key_file"), std::string::npos);
  config = TlsConfig(false);
  config.tls.key_file = certs_.client_key();  // a key, but not the server certificate's
  EXPECT_NE(StartError(config).find("tls.key_file: "), std::string::npos);
  config = TlsConfig(false);
  config.tls.key_file = certs_.dir() + "/missing.key";
  EXPECT_NE(StartError(config).find("tls.key_file: cannot read"), std::string::npos);
  config = TlsConfig(true);
  config.tls.client_ca_file = garbage;
  EXPECT_NE(StartError(config).find("tls.client_ca_file"), std::string::npos);
  config = TlsConfig(false);
  config.tls.cert_file.clear();
  EXPECT_NE(StartError(config).find("tls.cert_file"), std::string::npos);
  EXPECT_EQ(StartError(TlsConfig(true)), "");
}

TEST_F(TlsServerTest, BadTokenFileFailsStartNamingTheKey) {
  ServerConfig config = TestConfig();
  config.auth.tokens_file = certs_.dir() + "/missing.yaml";
  EXPECT_NE(StartError(config).find("auth.tokens_file: cannot read"), std::string::npos);
  config.auth.tokens_file = certs_.WriteFile(
      "bad_tokens.yaml", "tokens:\n  - {name: a, token: short, roles: [planner]}\n");
  EXPECT_NE(StartError(config).find("auth.tokens_file: tokens[0].token"), std::string::npos);
}

TEST_F(TlsServerTest, KeyFileOpenToOtherUsersFailsStartNamingTheKeyAndMode) {
  const std::string key = certs_.server_key();
  ASSERT_EQ(::chmod(key.c_str(), 0644), 0);
  EXPECT_EQ(StartError(TlsConfig(/*mutual=*/false)),
            "tls.key_file: '" + key + "' is open to group or others (mode 0644); chmod 600 it");
  ASSERT_EQ(::chmod(key.c_str(), 0600), 0);
  EXPECT_EQ(StartError(TlsConfig(/*mutual=*/false)), "");
}

// openssl s_client against the server: whether a handshake with `version`
// ("-tls1", "-tls1_1", "-tls1_2") agreed on a cipher. s_client's exit code
// cannot tell (graspd closes a connection that sends no HTTP/2). SECLEVEL=0 lets
// the client offer TLS 1.0/1.1 at all (Debian's OpenSSL refuses them by
// default), so a refusal is the server's.
bool Handshakes(int port, const std::string& version, const std::string& ca,
                const std::string& out_path) {
  const std::string command = "openssl s_client -connect 127.0.0.1:" + std::to_string(port) + " " +
                              version + " -cipher DEFAULT@SECLEVEL=0 -CAfile " + ca +
                              " </dev/null >" + out_path + " 2>&1";
  EXPECT_NE(std::system(command.c_str()), -1);
  const std::string out = graspd::testing::ReadTextFile(out_path);
  EXPECT_NE(out.find("CONNECTED"), std::string::npos) << out;
  return out.find("Cipher is ") != std::string::npos &&
         out.find("Cipher is (NONE)") == std::string::npos;
}

TEST_F(TlsServerTest, TlsBelow12IsRefused) {
  TestServer server(TlsConfig(/*mutual=*/false));
  const int port = server.server().port();
  const std::string out = certs_.dir() + "/s_client.out";
  EXPECT_TRUE(Handshakes(port, "-tls1_2", certs_.ca_cert(), out));
  EXPECT_TRUE(Handshakes(port, "-tls1_3", certs_.ca_cert(), out));
  EXPECT_FALSE(Handshakes(port, "-tls1_1", certs_.ca_cert(), out)) << "TLS 1.1 was accepted";
  EXPECT_FALSE(Handshakes(port, "-tls1", certs_.ca_cert(), out)) << "TLS 1.0 was accepted";
}

}  // namespace
}  // namespace graspd::server::testing
